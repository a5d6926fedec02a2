// The backbones, the SSD head, the relation training data and the full VMRN module.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include <torch/torch.h>

#include "vmrn/net/backbone.hpp"
#include "vmrn/net/box_coding.hpp"
#include "vmrn/net/class_head.hpp"
#include "vmrn/net/default_boxes.hpp"
#include "vmrn/net/multibox_loss.hpp"
#include "vmrn/net/op2l.hpp"
#include "vmrn/net/relation_data.hpp"
#include "vmrn/net/roi_align.hpp"
#include "vmrn/net/vmrn_model.hpp"

namespace vmrn {

namespace nn = torch::nn;

namespace {

// Appends layers to a stage and follows the channels and the map size through them.
struct StageBuilder {
  bool norm;
  int channels;
  int size;
  nn::Sequential stage;
  bool group_norm = false;  // the SSD extra layers: maps too small for batch statistics

  void conv(int out, int kernel, int stride = 1, int padding = -1, int dilation = 1) {
    if (padding < 0) padding = kernel / 2 * dilation;
    stage->push_back(nn::Conv2d(nn::Conv2dOptions(channels, out, kernel)
                                    .stride(stride)
                                    .padding(padding)
                                    .dilation(dilation)
                                    .bias(!norm)));
    if (norm && group_norm)
      stage->push_back(nn::GroupNorm(nn::GroupNormOptions(std::min(32, out), out)));
    else if (norm)
      stage->push_back(nn::BatchNorm2d(out));
    stage->push_back(nn::ReLU(nn::ReLUOptions(true)));
    channels = out;
    size = (size + 2 * padding - dilation * (kernel - 1) - 1) / stride + 1;
  }
  void pool(int kernel, int stride, int padding = 0, bool ceil = false) {
    stage->push_back(nn::MaxPool2d(
        nn::MaxPool2dOptions(kernel).stride(stride).padding(padding).ceil_mode(ceil)));
    const int span = size + 2 * padding - kernel;
    int out = (ceil ? (span + stride - 1) / stride : span / stride) + 1;
    // As in PyTorch: the last window must start inside the input (or its left padding).
    if (ceil && (out - 1) * stride >= size + padding) --out;
    size = out;
  }
  nn::Sequential take() {
    nn::Sequential s = stage;
    stage = nn::Sequential();
    return s;
  }
};

void check_sizes(const std::vector<int>& sizes, const NetConfig& config) {
  for (int s : sizes)
    if (s < 1)
      throw std::invalid_argument(config.name + ": images of " + std::to_string(config.image_size) +
                                  " pixels are too small for the source maps");
}

}  // namespace

// ---- backbone ----

BackboneImpl::BackboneImpl(const NetConfig& config) {
  StageBuilder b{config.batch_norm, 3, config.image_size, nn::Sequential()};
  std::vector<nn::Sequential> stages;
  const auto finish = [&] {
    channels_.push_back(b.channels);
    sizes_.push_back(b.size);
    stages.push_back(b.take());
  };
  if (config.name == "vgg16") {
    if (config.stride4_convs != 0 || config.stride8_convs != 0 || config.stride16_convs != 0 ||
        config.patch_stem || config.stride8_channels != 0)
      throw std::invalid_argument(
          "vgg16 has VGG-16's layers: patch_stem, stride4_convs, stride8_convs, "
          "stride8_channels and stride16_convs are compact's (off and 0 here)");
    for (int c : {64, 64}) b.conv(c, 3);
    b.pool(2, 2);
    for (int c : {128, 128}) b.conv(c, 3);
    b.pool(2, 2);
    for (int c : {256, 256, 256}) b.conv(c, 3);
    b.pool(2, 2, 0, true);  // 75 -> 38 at 300 pixels, as in SSD300
    for (int c : {512, 512, 512}) b.conv(c, 3);
    finish();  // conv4_3: stride 8, the shared map
    b.pool(2, 2);
    for (int c : {512, 512, 512}) b.conv(c, 3);
    b.pool(3, 1, 1);
    b.conv(1024, 3, 1, 6, 6);  // conv6, dilated
    b.conv(1024, 1);           // conv7
    finish();
    b.group_norm = true;
    b.conv(256, 1), b.conv(512, 3, 2, 1), finish();  // conv8
    b.conv(128, 1), b.conv(256, 3, 2, 1), finish();  // conv9
    b.conv(128, 1), b.conv(256, 3, 1, 0), finish();  // conv10
    b.conv(128, 1), b.conv(256, 3, 1, 0), finish();  // conv11
  } else if (config.name == "compact") {
    for (const auto& [key, value] : {std::pair{"stride4_convs", config.stride4_convs},
                                     {"stride8_convs", config.stride8_convs},
                                     {"stride16_convs", config.stride16_convs}})
      if (value < 0)
        throw std::invalid_argument(std::string("compact: ") + key + " is 0 or more, not " +
                                    std::to_string(value));
    if (config.stride8_channels < 1)
      throw std::invalid_argument("compact: stride8_channels is 1 or more, not " +
                                  std::to_string(config.stride8_channels));
    if (config.patch_stem) {
      b.conv(32, 4, 4, 0);  // each cell from its own 4 x 4 patch
    } else {
      b.conv(16, 3, 2);
      b.conv(32, 3, 2);
    }
    for (int k = 0; k < config.stride4_convs; ++k) b.conv(32, 3);
    b.conv(config.stride8_channels, 3, 2);
    for (int k = 0; k < config.stride8_convs; ++k) b.conv(config.stride8_channels, 3);
    finish();  // stride 8, the shared map
    b.group_norm = true;
    for (int k = 0; k < 5; ++k) {
      if (b.size == 3)
        b.conv(128, 3, 1, 0);  // 3 -> 1, as SSD300's last layers
      else
        b.conv(128, 3, 2, 1);
      if (k == 0)  // stride 16: the second source map, and the top-down path's input
        for (int j = 0; j < config.stride16_convs; ++j) b.conv(128, 3);
      finish();
    }
  } else {
    throw std::invalid_argument("unknown network config '" + config.name + "'");
  }
  check_sizes(sizes_, config);
  for (std::size_t k = 0; k < stages.size(); ++k)
    stages_.push_back(register_module("stage" + std::to_string(k), stages[k]));
  if (config.top_down)
    lateral_ =
        register_module("lateral", nn::Conv2d(nn::Conv2dOptions(channels_[1], channels_[0], 1)));
}

std::vector<at::Tensor> BackboneImpl::forward(const at::Tensor& images) {
  std::vector<at::Tensor> maps;
  at::Tensor x = images;
  for (auto& stage : stages_) {
    x = stage->forward(x);
    maps.push_back(x);
  }
  if (lateral_)
    maps[0] = maps[0] + at::upsample_nearest2d(lateral_->forward(maps[1]),
                                               {maps[0].size(2), maps[0].size(3)});
  return maps;
}

// ---- relation data ----

at::Tensor assign_detections(const at::Tensor& detections, const at::Tensor& gt_boxes,
                             double min_iou) {
  const std::int64_t m = detections.size(0);
  const auto long_options = detections.options().dtype(at::kLong);
  if (gt_boxes.size(0) == 0 || m == 0) return at::full({m}, -1, long_options);
  const at::Tensor iou = box_iou(detections.to(gt_boxes.scalar_type()), gt_boxes);  // [m, n]
  const auto [best, index] = iou.max(1);  // first maximum on ties
  return at::where(best >= min_iou, index, at::full({m}, -1, long_options));
}

RelationSamples offline_relation_samples(const at::Tensor& gt_boxes, const at::Tensor& relations) {
  RelationSamples s;
  const std::int64_t n = gt_boxes.size(0);
  s.boxes = gt_boxes;
  s.pairs = all_ordered_pairs(n).to(gt_boxes.device());
  s.targets = relation_targets(relations, s.pairs);
  s.gt = at::arange(n, gt_boxes.options().dtype(at::kLong));
  return s;
}

RelationSamples online_relation_samples(const at::Tensor& detections, const at::Tensor& gt_boxes,
                                        const at::Tensor& relations, double min_iou) {
  const at::Tensor assigned = assign_detections(detections, gt_boxes, min_iou);
  const at::Tensor kept = (assigned >= 0).nonzero().squeeze(1);
  RelationSamples s;
  s.boxes = detections.index_select(0, kept);
  s.gt = assigned.index_select(0, kept);
  const at::Tensor gt_cpu = s.gt.to(at::kCPU).contiguous();
  const auto* g = gt_cpu.data_ptr<std::int64_t>();
  std::vector<std::int64_t> pairs;
  const std::int64_t m = gt_cpu.size(0);
  for (std::int64_t i = 0; i < m; ++i)
    for (std::int64_t j = 0; j < m; ++j)
      if (i != j && g[i] != g[j]) {
        pairs.push_back(i);
        pairs.push_back(j);
      }
  s.pairs = at::tensor(pairs, at::kLong).view({-1, 2}).to(detections.device());
  if (s.pairs.size(0) == 0) {
    s.targets = at::zeros({0}, s.pairs.options());
    return s;
  }
  const at::Tensor gt_pairs = at::stack(
      {s.gt.index_select(0, s.pairs.select(1, 0)), s.gt.index_select(0, s.pairs.select(1, 1))}, 1);
  s.targets = relation_targets(relations, gt_pairs);
  return s;
}

// ---- VMRN ----

VmrnImpl::VmrnImpl(NetConfig config) : config_(std::move(config)) {
  backbone_ = register_module("backbone", Backbone(config_));
  const auto& channels = backbone_->channels();
  loc_heads_ = register_module("loc", nn::ModuleList());
  conf_heads_ = register_module("conf", nn::ModuleList());
  for (std::size_t k = 0; k < channels.size(); ++k) {
    const int a = config_.boxes_per_cell(k);
    loc_heads_->push_back(nn::Conv2d(nn::Conv2dOptions(channels[k], a * 4, 3).padding(1)));
    conf_heads_->push_back(
        nn::Conv2d(nn::Conv2dOptions(channels[k], a * (config_.num_classes + 1), 3).padding(1)));
  }
  relation_ = register_module(
      "relation", RelationHead(channels[0], config_.relation_branch_channels, config_.relation_fc,
                               config_.roi_size, config_.batch_norm, config_.relation_masks,
                               config_.relation_geometry, config_.relation_context));
  if (config_.class_head) {
    const auto maps = static_cast<std::size_t>(config_.class_head_maps);
    if (config_.class_head_maps < 1 || maps > channels.size())
      throw std::invalid_argument("class_head_maps is in [1, " + std::to_string(channels.size()) +
                                  "], not " + std::to_string(config_.class_head_maps));
    const int in = std::accumulate(channels.begin(), channels.begin() + config_.class_head_maps, 0);
    class_head_ = register_module("class_head", ClassHead(in, config_.roi_size, config_.num_classes,
                                                          config_.class_head_convs));
  }
  priors_ = register_buffer("priors", default_boxes(config_, backbone_->map_sizes()));
  mirror_ = mirror_permutation(priors_);
}

VmrnOutput VmrnImpl::forward(const at::Tensor& images) {
  return heads(features(images));
}

std::vector<at::Tensor> VmrnImpl::features(const at::Tensor& images) {
  return backbone_->forward(images);
}

VmrnOutput VmrnImpl::heads(std::vector<at::Tensor> maps) {
  VmrnOutput out;
  out.maps = std::move(maps);
  const std::int64_t batch = out.maps.front().size(0);
  std::vector<at::Tensor> loc, conf;
  for (std::size_t k = 0; k < out.maps.size(); ++k) {
    // [B, A * 4, H, W] -> [B, H, W, A * 4] -> [B, H * W * A, 4]: the default boxes' order.
    loc.push_back(loc_heads_[k]
                      ->as<nn::Conv2d>()
                      ->forward(out.maps[k])
                      .permute({0, 2, 3, 1})
                      .reshape({batch, -1, 4}));
    conf.push_back(conf_heads_[k]
                       ->as<nn::Conv2d>()
                       ->forward(out.maps[k])
                       .permute({0, 2, 3, 1})
                       .reshape({batch, -1, config_.num_classes + 1}));
  }
  out.loc = at::cat(loc, 1);
  out.conf = at::cat(conf, 1);
  return out;
}

at::Tensor VmrnImpl::relation_logits(const at::Tensor& shared, const std::vector<at::Tensor>& boxes,
                                     const std::vector<at::Tensor>& pairs) {
  return relation_->forward(op2l(shared, boxes, pairs, config_.roi_size, config_.roi_sampling));
}

std::vector<at::Tensor> VmrnImpl::relation_scores(const at::Tensor& shared,
                                                  const std::vector<at::Tensor>& boxes) {
  std::vector<at::Tensor> pairs;
  for (const at::Tensor& b : boxes) pairs.push_back(all_ordered_pairs(b.size(0)));
  const at::Tensor logits = relation_logits(shared, boxes, pairs);
  std::vector<at::Tensor> out;
  std::int64_t offset = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const std::int64_t p = pairs[b].size(0);
    out.push_back(unordered_pair_scores(logits.narrow(0, offset, p), boxes[b].size(0)));
    offset += p;
  }
  return out;
}

std::vector<Detections> VmrnImpl::detect(const VmrnOutput& out) const {
  if (config_.detection_scores == "objectness")
    return select_objects(decode_output(out.loc, out.conf, priors_, config_), config_,
                          config_.score_threshold, config_.max_detections);
  return vmrn::detect(out.loc, out.conf, priors_, config_);
}

void VmrnImpl::set_detection_scores(const std::string& mode) {
  if (mode != "class" && mode != "objectness")
    throw std::invalid_argument("detection scores are class or objectness, not '" + mode + "'");
  config_.detection_scores = mode;
}

at::Tensor VmrnImpl::class_logits(const std::vector<at::Tensor>& maps,
                                  const std::vector<at::Tensor>& boxes) {
  if (!class_head_)
    throw std::logic_error("class_logits: the network has no class head (config class_head off)");
  const auto used = static_cast<std::size_t>(config_.class_head_maps);
  if (maps.size() < used)
    throw std::invalid_argument("class_logits: the class head pools from " + std::to_string(used) +
                                " maps, " + std::to_string(maps.size()) + " given");
  const auto options = maps.front().options();
  std::vector<at::Tensor> rows;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const at::Tensor bx = boxes[b].detach().to(options.device(), options.dtype().toScalarType());
    rows.push_back(at::cat({at::full({bx.size(0), 1}, static_cast<double>(b), options), bx}, 1));
  }
  const at::Tensor rois = rows.empty() ? at::zeros({0, 5}, options) : at::cat(rows);
  if (rois.size(0) == 0) return at::zeros({0, config_.num_classes + 1}, options);
  std::vector<at::Tensor> pooled;
  for (std::size_t k = 0; k < used; ++k)
    pooled.push_back(roi_align(maps[k], rois, config_.roi_size, config_.roi_sampling));
  return class_head_->forward(used == 1 ? pooled.front() : at::cat(pooled, 1));
}

std::vector<Detections> VmrnImpl::rescore(const std::vector<at::Tensor>& maps,
                                          const std::vector<at::Tensor>& flipped_maps,
                                          std::vector<Detections> detections) {
  const bool objectness = config_.detection_scores == "objectness";
  if (objectness && !class_head_) {
    for (Detections& d : detections)
      d = score_objects(d, d.class_probs, config_.classes_per_box, config_.score_threshold,
                        config_.max_detections);
    return detections;
  }
  if (!class_head_) return detections;
  at::NoGradGuard no_grad;
  std::vector<at::Tensor> boxes;
  for (const Detections& d : detections) boxes.push_back(d.boxes);
  at::Tensor q = at::softmax(class_logits(maps, boxes), 1);
  if (!flipped_maps.empty()) {
    std::vector<at::Tensor> mirrored;
    for (const at::Tensor& b : boxes) mirrored.push_back(mirror_boxes(b));
    q = (q + at::softmax(class_logits(flipped_maps, mirrored), 1)) / 2;
  }
  q = q.to(at::kCPU, at::kFloat).contiguous();
  std::int64_t offset = 0;
  if (objectness) {  // P(class | object): the class head's classes over their sum
    for (Detections& d : detections) {
      const std::int64_t k = d.scores.size(0);
      const at::Tensor classes = q.narrow(0, offset, k).narrow(1, 1, config_.num_classes);
      d = score_objects(d, classes / classes.sum(1, true).clamp_min(1e-12), config_.classes_per_box,
                        config_.score_threshold, config_.max_detections);
      offset += k;
    }
    return detections;
  }
  for (Detections& d : detections) {
    const std::int64_t k = d.scores.size(0);
    const at::Tensor labels = d.labels.to(at::kCPU, at::kLong);
    const at::Tensor mine = q.narrow(0, offset, k).gather(1, (labels + 1).unsqueeze(1)).squeeze(1);
    const at::Tensor scores = at::sqrt(d.scores.to(at::kCPU, at::kFloat) * mine).contiguous();
    const float* sp = scores.data_ptr<float>();
    std::vector<std::int64_t> order(static_cast<std::size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::int64_t a, std::int64_t b) { return sp[a] > sp[b]; });
    const at::Tensor index = at::tensor(order, at::kLong);
    d.scores = scores.index_select(0, index).to(d.scores.device());
    d.labels = d.labels.index_select(0, index.to(d.labels.device()));
    d.boxes = d.boxes.index_select(0, index.to(d.boxes.device()));
    offset += k;
  }
  return detections;
}

std::vector<Detections> VmrnImpl::detect(const VmrnOutput& out, const VmrnOutput& flipped) const {
  if (config_.detection_scores == "objectness")
    return select_objects(
        average_mirrored(decode_output(out.loc, out.conf, priors_, config_),
                         decode_output(flipped.loc, flipped.conf, priors_, config_), mirror_),
        config_, config_.score_threshold, config_.max_detections);
  return select_detections(
      average_mirrored(decode_output(out.loc, out.conf, priors_, config_),
                       decode_output(flipped.loc, flipped.conf, priors_, config_), mirror_),
      config_, config_.score_threshold, config_.max_detections);
}

std::vector<at::Tensor> VmrnImpl::relation_scores(const at::Tensor& shared,
                                                  const at::Tensor& flipped_shared,
                                                  const std::vector<at::Tensor>& boxes) {
  std::vector<at::Tensor> mirrored;
  for (const at::Tensor& b : boxes) mirrored.push_back(mirror_boxes(b));
  std::vector<at::Tensor> out = relation_scores(shared, boxes);
  const std::vector<at::Tensor> other = relation_scores(flipped_shared, mirrored);
  for (std::size_t b = 0; b < out.size(); ++b) out[b] = (out[b] + other[b]) / 2;
  return out;
}

namespace {

// Mean cross entropy of the relation data of a batch, and the number of pairs.
std::pair<at::Tensor, std::int64_t> relation_loss(VmrnImpl& net, const at::Tensor& shared,
                                                  const std::vector<RelationSamples>& samples) {
  std::vector<at::Tensor> boxes, pairs, targets;
  std::int64_t count = 0;
  for (const RelationSamples& s : samples) {
    boxes.push_back(s.boxes);
    pairs.push_back(s.pairs);
    targets.push_back(s.targets);
    count += s.pairs.size(0);
  }
  if (count == 0) return {at::zeros({}, shared.options()), 0};
  const at::Tensor logits = net.relation_logits(shared, boxes, pairs);
  return {at::cross_entropy_loss(logits, at::cat(targets).to(logits.device())), count};
}

// Mean cross entropy of the class head over the ground-truth boxes and the detections `dets` of
// a batch, and the number of boxes.
std::pair<at::Tensor, std::int64_t> class_loss(VmrnImpl& net, const std::vector<at::Tensor>& maps,
                                               const Batch& batch,
                                               const std::vector<Detections>& dets) {
  std::vector<at::Tensor> boxes, targets;
  std::int64_t count = 0;
  for (std::size_t b = 0; b < batch.size(); ++b) {
    const at::Tensor& gt = batch.boxes[b];
    const at::Tensor classes = batch.classes[b].to(at::kLong) + 1;  // 0 is the background
    const at::Tensor det = dets[b].boxes.to(gt.device(), gt.scalar_type());
    const at::Tensor assigned = assign_detections(det, gt, net.config().online_min_iou);
    const at::Tensor det_targets =
        gt.size(0) == 0 ? at::zeros({det.size(0)}, classes.options())
                        : at::where(assigned >= 0, classes.index_select(0, assigned.clamp_min(0)),
                                    at::zeros_like(assigned));
    boxes.push_back(at::cat({gt, det}));
    targets.push_back(at::cat({classes, det_targets}));
    count += gt.size(0) + det.size(0);
  }
  if (count == 0) return {at::zeros({}, maps.front().options()), 0};
  const at::Tensor logits = net.class_logits(maps, boxes);
  return {at::cross_entropy_loss(logits, at::cat(targets).to(logits.device())), count};
}

}  // namespace

double relation_lambda(const NetConfig& config, std::int64_t online_pairs,
                       std::int64_t offline_pairs) {
  if (!config.online) return 0.0;
  if (!config.offline) return 1.0;
  if (!config.lambda_by_pairs) return config.lambda;
  const std::int64_t pairs = online_pairs + offline_pairs;
  return pairs == 0 ? 0.0 : static_cast<double>(online_pairs) / static_cast<double>(pairs);
}

VmrnLoss VmrnImpl::loss(const Batch& batch, bool relations) {
  const VmrnOutput out = forward(batch.images);
  const MultiboxLoss mb = multibox_loss(out.loc, out.conf, batch.boxes, batch.classes, priors_,
                                        config_, backbone_->map_sizes());
  VmrnLoss l;
  l.loc = mb.loc;
  l.conf = mb.conf;
  l.detection = mb.loc + mb.conf;
  l.positives = mb.positives;
  l.online = at::zeros({}, l.detection.options());
  l.offline = at::zeros({}, l.detection.options());
  l.cls = at::zeros({}, l.detection.options());
  // The online detections (the online relation data's) and the class head's. Where the class
  // head's thresholds take in every online detection (the defaults), one pass gives both: the
  // online ones are the best of the class head's (keep_best).
  const bool online = relations && config_.online;
  std::vector<Detections> dets;
  bool have_dets = false;
  if (config_.class_head) {
    const std::vector<Detections> class_dets = vmrn::detect(
        out.loc, out.conf, priors_, config_, config_.class_score, config_.class_max_detections);
    if (online && config_.class_score <= config_.online_score &&
        config_.class_max_detections >= config_.online_max_detections) {
      dets = keep_best(class_dets, config_.online_score, config_.online_max_detections);
      have_dets = true;
    }
    std::tie(l.cls, l.class_boxes) = class_loss(*this, out.maps, batch, class_dets);
  }
  if (online && !have_dets)
    dets = vmrn::detect(out.loc, out.conf, priors_, config_, config_.online_score,
                        config_.online_max_detections);
  const at::Tensor detector = config_.class_head ? l.detection + l.cls : l.detection;
  if (!relations || (!config_.online && !config_.offline)) {
    l.total = detector;
    return l;
  }
  const at::Tensor shared = config_.relation_grad ? out.shared() : out.shared().detach();
  if (config_.offline) {
    std::vector<RelationSamples> samples;
    for (std::size_t b = 0; b < batch.size(); ++b)
      samples.push_back(offline_relation_samples(batch.boxes[b], batch.relations[b]));
    std::tie(l.offline, l.offline_pairs) = relation_loss(*this, shared, samples);
  }
  if (online) {
    std::vector<RelationSamples> samples;
    for (std::size_t b = 0; b < batch.size(); ++b)
      samples.push_back(online_relation_samples(dets[b].boxes.to(batch.boxes[b].device()),
                                                batch.boxes[b], batch.relations[b],
                                                config_.online_min_iou));
    std::tie(l.online, l.online_pairs) = relation_loss(*this, shared, samples);
  }
  const double lambda = relation_lambda(config_, l.online_pairs, l.offline_pairs);
  l.total =
      config_.mu * detector + (1 - config_.mu) * (lambda * l.online + (1 - lambda) * l.offline);
  return l;
}

}  // namespace vmrn

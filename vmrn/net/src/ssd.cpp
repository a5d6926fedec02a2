// The SSD parts that are plain tensor arithmetic: default boxes, box coding and matching, the
// multibox loss and the detection output. They share one translation unit because every file
// that includes libtorch costs tens of seconds to compile.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

#include <ATen/ATen.h>

#include "vmrn/net/box_coding.hpp"
#include "vmrn/net/default_boxes.hpp"
#include "vmrn/net/detection_output.hpp"
#include "vmrn/net/multibox_loss.hpp"

namespace vmrn {

// ---- default boxes ----

std::int64_t default_box_count(const NetConfig& config, const std::vector<int>& map_sizes) {
  std::int64_t count = 0;
  for (std::size_t k = 0; k < map_sizes.size(); ++k)
    count += std::int64_t{map_sizes[k]} * map_sizes[k] * config.boxes_per_cell(k);
  return count;
}

at::Tensor default_boxes(const NetConfig& config, const std::vector<int>& map_sizes) {
  if (map_sizes.size() != config.min_sizes.size() || map_sizes.size() != config.max_sizes.size() ||
      map_sizes.size() != config.aspect_ratios.size())
    throw std::invalid_argument("default_boxes: one map size per source map is needed");
  std::vector<float> values;
  values.reserve(static_cast<std::size_t>(default_box_count(config, map_sizes)) * 4);
  const auto push = [&](double cx, double cy, double w, double h) {
    for (double v : {cx, cy, w, h}) values.push_back(static_cast<float>(std::clamp(v, 0.0, 1.0)));
  };
  for (std::size_t k = 0; k < map_sizes.size(); ++k) {
    const int f = map_sizes[k];
    const double s = config.min_sizes[k];
    const double s_prime = std::sqrt(s * config.max_sizes[k]);
    for (int i = 0; i < f; ++i) {
      for (int j = 0; j < f; ++j) {
        const double cx = (j + 0.5) / f, cy = (i + 0.5) / f;
        push(cx, cy, s, s);
        push(cx, cy, s_prime, s_prime);
        for (int r : config.aspect_ratios[k]) {
          const double q = std::sqrt(static_cast<double>(r));
          push(cx, cy, s * q, s / q);
          push(cx, cy, s / q, s * q);
        }
      }
    }
  }
  const auto n = static_cast<std::int64_t>(values.size() / 4);
  return at::from_blob(values.data(), {n, 4}, at::kFloat).clone();
}

// ---- box coding ----

at::Tensor to_corners(const at::Tensor& c) {
  const at::Tensor half = c.narrow(-1, 2, 2) / 2;
  return at::cat({c.narrow(-1, 0, 2) - half, c.narrow(-1, 0, 2) + half}, -1);
}

at::Tensor to_center(const at::Tensor& b) {
  return at::cat(
      {(b.narrow(-1, 0, 2) + b.narrow(-1, 2, 2)) / 2, b.narrow(-1, 2, 2) - b.narrow(-1, 0, 2)}, -1);
}

at::Tensor box_iou(const at::Tensor& a, const at::Tensor& b) {
  const at::Tensor lt = at::max(a.narrow(1, 0, 2).unsqueeze(1), b.narrow(1, 0, 2).unsqueeze(0));
  const at::Tensor rb = at::min(a.narrow(1, 2, 2).unsqueeze(1), b.narrow(1, 2, 2).unsqueeze(0));
  const at::Tensor wh = (rb - lt).clamp_min(0);
  const at::Tensor inter = wh.select(2, 0) * wh.select(2, 1);
  const auto area = [](const at::Tensor& x) {
    return (x.select(1, 2) - x.select(1, 0)).clamp_min(0) *
           (x.select(1, 3) - x.select(1, 1)).clamp_min(0);
  };
  const at::Tensor uni = area(a).unsqueeze(1) + area(b).unsqueeze(0) - inter;
  // An empty union (two empty boxes) gives 0, not NaN.
  return at::where(uni > 0, inter / uni.clamp_min(1e-12), at::zeros_like(inter));
}

at::Tensor encode_boxes(const at::Tensor& matched, const at::Tensor& priors, double v0, double v1) {
  const at::Tensor g = to_center(matched);
  const at::Tensor p_c = priors.narrow(-1, 0, 2), p_wh = priors.narrow(-1, 2, 2);
  const at::Tensor t_c = (g.narrow(-1, 0, 2) - p_c) / (p_wh * v0);
  // A degenerate ground truth would give log(0); 1e-6 of the image keeps the loss finite.
  const at::Tensor t_wh = at::log(g.narrow(-1, 2, 2).clamp_min(1e-6) / p_wh) / v1;
  return at::cat({t_c, t_wh}, -1);
}

at::Tensor decode_boxes(const at::Tensor& loc, const at::Tensor& priors, double v0, double v1) {
  const at::Tensor p_c = priors.narrow(-1, 0, 2), p_wh = priors.narrow(-1, 2, 2);
  const at::Tensor c = p_c + loc.narrow(-1, 0, 2) * v0 * p_wh;
  const at::Tensor wh = p_wh * at::exp(loc.narrow(-1, 2, 2) * v1);
  return to_corners(at::cat({c, wh}, -1));
}

namespace {

// Every default box background: the match of an image without ground truth.
MatchResult empty_match(const at::Tensor& priors) {
  const std::int64_t p = priors.size(0);
  MatchResult r;
  r.loc = at::zeros({p, 4}, priors.options());
  r.labels = at::zeros({p}, priors.options().dtype(at::kLong));
  r.gt = at::full({p}, -1, priors.options().dtype(at::kLong));
  r.neutral = at::zeros({p}, priors.options().dtype(at::kBool));
  return r;
}

// Gives each ground truth its own best default box (`best_prior` [n]) in ground-truth order, so
// a later ground truth wins a default box that two of them prefer: marks it positive in
// `positive` and sets `best_gt`.
void force_best_priors(const at::Tensor& best_prior, at::Tensor& positive, at::Tensor& best_gt) {
  positive.index_fill_(0, best_prior, true);
  const at::Tensor best_prior_cpu = best_prior.cpu();
  const auto* bp = best_prior_cpu.data_ptr<std::int64_t>();
  for (std::int64_t j = 0; j < best_prior.size(0); ++j) best_gt[bp[j]] = j;
}

// The match from the positives and each default box's ground truth.
MatchResult finish_match(const at::Tensor& gt_boxes, const at::Tensor& gt_classes,
                         const at::Tensor& priors, const at::Tensor& positive,
                         const at::Tensor& best_gt, const at::Tensor& neutral, double v0,
                         double v1) {
  const auto long_options = priors.options().dtype(at::kLong);
  const std::int64_t p = priors.size(0);
  MatchResult r;
  const at::Tensor matched = gt_boxes.index_select(0, best_gt);
  r.labels =
      at::where(positive, gt_classes.index_select(0, best_gt) + 1, at::zeros({p}, long_options));
  r.loc = encode_boxes(matched, priors, v0, v1) * positive.unsqueeze(1).to(priors.scalar_type());
  r.gt = at::where(positive, best_gt, at::full({p}, -1, long_options));
  r.neutral = neutral;
  return r;
}

}  // namespace

MatchResult match_default_boxes(const at::Tensor& gt_boxes, const at::Tensor& gt_classes,
                                const at::Tensor& priors, double threshold, double v0, double v1,
                                std::optional<double> negative_threshold) {
  if (gt_boxes.size(0) == 0) return empty_match(priors);
  const at::Tensor overlaps = box_iou(gt_boxes, to_corners(priors));  // [n, P]
  auto [best_overlap, best_gt] = overlaps.max(0);                     // [P]
  best_gt = best_gt.clone();
  at::Tensor positive = best_overlap >= threshold;
  force_best_priors(overlaps.argmax(1), positive, best_gt);
  const at::Tensor neutral =
      positive.logical_not() & (best_overlap >= negative_threshold.value_or(threshold));
  return finish_match(gt_boxes, gt_classes, priors, positive, best_gt, neutral, v0, v1);
}

MatchResult match_atss(const at::Tensor& gt_boxes, const at::Tensor& gt_classes,
                       const at::Tensor& priors, const std::vector<std::int64_t>& level_counts,
                       const std::vector<int>& boxes_per_cell, int top_k, double negative_threshold,
                       double v0, double v1) {
  const std::int64_t p = priors.size(0);
  if (boxes_per_cell.size() != level_counts.size())
    throw std::invalid_argument("match_atss: one boxes-per-cell count per source map is needed");
  if (std::accumulate(level_counts.begin(), level_counts.end(), std::int64_t{0}) != p)
    throw std::invalid_argument(
        "match_atss: the source maps hold " +
        std::to_string(std::accumulate(level_counts.begin(), level_counts.end(), std::int64_t{0})) +
        " default boxes, not " + std::to_string(p));
  if (top_k < 1) throw std::invalid_argument("match_atss: top_k below 1");
  if (gt_boxes.size(0) == 0) return empty_match(priors);
  const std::int64_t n = gt_boxes.size(0);
  const at::Tensor overlaps = box_iou(gt_boxes, to_corners(priors));  // [n, P]
  const at::Tensor gt_centres = to_center(gt_boxes).narrow(1, 0, 2);  // [n, 2]
  const at::Tensor prior_centres = priors.narrow(1, 0, 2);            // [P, 2]
  const at::Tensor distance =
      (gt_centres.unsqueeze(1) - prior_centres.unsqueeze(0)).pow(2).sum(2);  // [n, P]
  // The candidates of every map: the top_k nearest cells' default boxes (a cell's boxes share
  // its centre and are contiguous, so a stable sort keeps them together).
  std::vector<at::Tensor> candidates;
  std::int64_t start = 0;
  for (std::size_t k = 0; k < level_counts.size(); ++k) {
    const std::int64_t count = level_counts[k];
    if (count == 0) continue;
    const at::Tensor d = distance.narrow(1, start, count);
    const std::int64_t take =
        std::min<std::int64_t>(count, std::int64_t{top_k} * boxes_per_cell[k]);
    const at::Tensor order = std::get<1>(at::sort(d, /*stable=*/true, 1, /*descending=*/false));
    candidates.push_back(order.narrow(1, 0, take) + start);
    start += count;
  }
  const at::Tensor candidate = at::cat(candidates, 1);             // [n, K]
  const at::Tensor candidate_iou = overlaps.gather(1, candidate);  // [n, K]
  const at::Tensor threshold =
      candidate_iou.mean(1, true) + (candidate.size(1) > 1
                                         ? candidate_iou.std(1, /*unbiased=*/true, true)
                                         : at::zeros({n, 1}, candidate_iou.options()));
  const at::Tensor centres =
      prior_centres.index_select(0, candidate.reshape({-1})).view({n, -1, 2});
  const at::Tensor inside = (centres.select(2, 0) > gt_boxes.narrow(1, 0, 1)) &
                            (centres.select(2, 0) < gt_boxes.narrow(1, 2, 1)) &
                            (centres.select(2, 1) > gt_boxes.narrow(1, 1, 1)) &
                            (centres.select(2, 1) < gt_boxes.narrow(1, 3, 1));
  const at::Tensor chosen = (candidate_iou >= threshold) & inside;  // [n, K]
  // [n, P]: the IoU of each chosen (ground truth, default box), -1 elsewhere.
  const at::Tensor assigned =
      at::full({n, p}, -1.0, overlaps.options())
          .scatter(1, candidate,
                   at::where(chosen, candidate_iou, at::full_like(candidate_iou, -1)));
  auto [assigned_iou, best_gt] = assigned.max(0);  // [P]: first of equal maxima
  best_gt = best_gt.clone();
  at::Tensor positive = assigned_iou >= 0;
  // A ground truth left without a positive takes its best default box where no other holds it.
  const at::Tensor held = at::zeros({n}, best_gt.options())
                              .index_add_(0, best_gt.masked_select(positive),
                                          at::ones_like(best_gt.masked_select(positive)))
                              .cpu();
  const at::Tensor best_prior = overlaps.argmax(1).cpu();
  for (std::int64_t j = 0; j < n; ++j) {
    if (held[j].item<std::int64_t>() > 0) continue;
    const std::int64_t i = best_prior[j].item<std::int64_t>();
    if (positive[i].item<bool>()) continue;
    positive[i] = true;
    best_gt[i] = j;
  }
  const at::Tensor neutral =
      positive.logical_not() & (std::get<0>(overlaps.max(0)) >= negative_threshold);
  return finish_match(gt_boxes, gt_classes, priors, positive, best_gt, neutral, v0, v1);
}

// ---- multibox loss ----

at::Tensor hard_negative_mask(const at::Tensor& conf_loss, const at::Tensor& positive, int ratio,
                              const at::Tensor& neutral) {
  const at::Tensor excluded = neutral.defined() ? positive | neutral : positive;
  const at::Tensor loss =
      conf_loss.detach().masked_fill(excluded, -std::numeric_limits<double>::infinity());
  // Stable descending sort: among equal losses the earlier default box ranks first.
  const at::Tensor order = std::get<1>(at::sort(loss, /*stable=*/true, 1, /*descending=*/true));
  const at::Tensor rank = order.argsort(std::int64_t{1}, false);
  const at::Tensor num_pos = positive.sum(1, /*keepdim=*/true);
  const at::Tensor candidates = positive.size(1) - excluded.sum(1, /*keepdim=*/true);
  const at::Tensor num_neg = at::min(num_pos * ratio, candidates);
  return rank < num_neg;
}

MultiboxLoss multibox_loss(const at::Tensor& loc, const at::Tensor& conf,
                           const std::vector<at::Tensor>& gt_boxes,
                           const std::vector<at::Tensor>& gt_classes, const at::Tensor& priors,
                           const NetConfig& config, const std::vector<int>& map_sizes) {
  const std::int64_t batch = loc.size(0), classes = conf.size(2);
  const bool atss = config.assignment == "atss";
  std::vector<std::int64_t> level_counts;
  std::vector<int> per_cell;
  if (atss) {
    if (map_sizes.size() != config.aspect_ratios.size())
      throw std::invalid_argument("multibox_loss: ATSS needs one size per source map");
    for (std::size_t k = 0; k < map_sizes.size(); ++k) {
      per_cell.push_back(config.boxes_per_cell(k));
      level_counts.push_back(std::int64_t{map_sizes[k]} * map_sizes[k] * per_cell.back());
    }
  }
  std::vector<at::Tensor> loc_targets, label_targets, neutral_targets;
  for (std::int64_t b = 0; b < batch; ++b) {
    MatchResult m = atss ? match_atss(gt_boxes[b], gt_classes[b], priors, level_counts, per_cell,
                                      config.atss_top_k, config.negative_iou,
                                      config.variance_center, config.variance_size)
                         : match_default_boxes(gt_boxes[b], gt_classes[b], priors, config.match_iou,
                                               config.variance_center, config.variance_size,
                                               config.negative_iou);
    loc_targets.push_back(m.loc);
    label_targets.push_back(m.labels);
    neutral_targets.push_back(m.neutral);
  }
  const at::Tensor loc_t = at::stack(loc_targets);     // [B, P, 4]
  const at::Tensor labels = at::stack(label_targets);  // [B, P]
  const bool any_neutral = atss || config.negative_iou < config.match_iou;
  const at::Tensor positive = labels > 0;
  MultiboxLoss out;
  out.positives = positive.sum().item<std::int64_t>();
  const double n = static_cast<double>(std::max<std::int64_t>(out.positives, 1));

  const at::Tensor pos_index = positive.reshape({-1}).nonzero().squeeze(1);
  out.loc =
      at::smooth_l1_loss(loc.reshape({-1, 4}).index_select(0, pos_index),
                         loc_t.reshape({-1, 4}).index_select(0, pos_index), at::Reduction::Sum) /
      n;

  // Mining ranks the default boxes by their cross entropy against their own target (the
  // background for negatives), without gradient.
  at::Tensor per_box;
  {
    at::NoGradGuard no_grad;
    per_box = -at::log_softmax(conf.detach(), 2).gather(2, labels.unsqueeze(2)).squeeze(2);
  }
  const at::Tensor negative =
      hard_negative_mask(per_box, positive, config.negatives_per_positive,
                         any_neutral ? at::stack(neutral_targets) : at::Tensor());
  out.negatives = negative.sum().item<std::int64_t>();
  const at::Tensor selected = (positive | negative).reshape({-1}).nonzero().squeeze(1);
  out.conf = at::cross_entropy_loss(conf.reshape({-1, classes}).index_select(0, selected),
                                    labels.reshape({-1}).index_select(0, selected), {},
                                    at::Reduction::Sum) /
             n;
  return out;
}

// ---- detection output ----

namespace {

// Greedy NMS over `order` (positions into `boxes`, corner form, 4 floats each), already sorted
// best first: the positions kept, in that order, at most `max_keep` >= 1 (the first ones: whether
// a box is kept depends only on the boxes before it).
std::vector<std::int64_t> greedy_nms(
    const float* boxes, const std::vector<std::int64_t>& order, double iou,
    std::size_t max_keep = std::numeric_limits<std::size_t>::max()) {
  const auto area = [&](std::int64_t i) {
    return std::max(0.0f, boxes[4 * i + 2] - boxes[4 * i]) *
           std::max(0.0f, boxes[4 * i + 3] - boxes[4 * i + 1]);
  };
  std::vector<char> suppressed(order.size(), 0);
  std::vector<std::int64_t> keep;
  for (std::size_t a = 0; a < order.size(); ++a) {
    if (suppressed[a]) continue;
    const std::int64_t i = order[a];
    keep.push_back(i);
    if (keep.size() == max_keep) break;
    const float area_i = area(i);
    for (std::size_t c = a + 1; c < order.size(); ++c) {
      if (suppressed[c]) continue;
      const std::int64_t j = order[c];
      const float w =
          std::min(boxes[4 * i + 2], boxes[4 * j + 2]) - std::max(boxes[4 * i], boxes[4 * j]);
      const float h = std::min(boxes[4 * i + 3], boxes[4 * j + 3]) -
                      std::max(boxes[4 * i + 1], boxes[4 * j + 1]);
      if (w <= 0 || h <= 0) continue;
      const float inter = w * h;
      const float uni = area_i + area(j) - inter;
      if (uni > 0 && inter / uni > iou) suppressed[c] = 1;
    }
  }
  return keep;
}

}  // namespace

std::vector<std::int64_t> nms(const at::Tensor& boxes, const at::Tensor& scores, double iou) {
  const at::Tensor b = boxes.detach().to(at::kCPU, at::kFloat).contiguous();
  const at::Tensor s = scores.detach().to(at::kCPU, at::kFloat).contiguous();
  const std::int64_t k = s.size(0);
  const float* sp = s.data_ptr<float>();
  std::vector<std::int64_t> order(static_cast<std::size_t>(k));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int64_t x, std::int64_t y) { return sp[x] > sp[y]; });
  return greedy_nms(b.data_ptr<float>(), order, iou);
}

std::vector<Detections> detect(const at::Tensor& loc, const at::Tensor& conf,
                               const at::Tensor& priors, const NetConfig& config) {
  return detect(loc, conf, priors, config, config.score_threshold, config.max_detections);
}

DecodedOutput decode_output(const at::Tensor& loc, const at::Tensor& conf, const at::Tensor& priors,
                            const NetConfig& config) {
  at::NoGradGuard no_grad;
  DecodedOutput d;
  d.probs = at::softmax(conf.detach(), 2).to(at::kCPU, at::kFloat).contiguous();
  d.boxes = decode_boxes(loc.detach().to(at::kCPU, at::kFloat), priors.to(at::kCPU, at::kFloat),
                         config.variance_center, config.variance_size)
                .clamp(0, 1)
                .contiguous();
  return d;
}

at::Tensor mirror_permutation(const at::Tensor& priors) {
  if (priors.dim() != 2 || priors.size(1) != 4)
    throw std::invalid_argument("mirror_permutation: default boxes must be [P, 4]");
  const at::Tensor pr = priors.detach().to(at::kCPU, at::kFloat).contiguous();
  const float* v = pr.data_ptr<float>();
  const std::int64_t p = pr.size(0);
  // Boxes that mirror each other share cy, w and h bit for bit (the same row and shape); among
  // the boxes of one (cy, w, h), sorted by cx, the k-th from the left mirrors the k-th from the
  // right.
  std::vector<std::int64_t> order(static_cast<std::size_t>(p));
  std::iota(order.begin(), order.end(), 0);
  const auto key = [&](std::int64_t i) {
    return std::make_tuple(v[4 * i + 1], v[4 * i + 2], v[4 * i + 3], v[4 * i]);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int64_t a, std::int64_t b) { return key(a) < key(b); });
  std::vector<std::int64_t> mirror(static_cast<std::size_t>(p));
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first;
    const auto same = [&](std::int64_t a, std::int64_t b) {
      return v[4 * a + 1] == v[4 * b + 1] && v[4 * a + 2] == v[4 * b + 2] &&
             v[4 * a + 3] == v[4 * b + 3];
    };
    while (last < order.size() && same(order[first], order[last])) ++last;
    for (std::size_t k = first; k < last; ++k) {
      const std::int64_t i = order[k], j = order[first + last - 1 - k];
      if (std::abs(v[4 * i] + v[4 * j] - 1.0f) > 1e-4f)
        throw std::invalid_argument("mirror_permutation: default box " + std::to_string(i) +
                                    " (cx " + std::to_string(v[4 * i]) +
                                    ") has no mirror image among the default boxes");
      mirror[static_cast<std::size_t>(i)] = j;
    }
    first = last;
  }
  return at::tensor(mirror, at::kLong);
}

DecodedOutput average_mirrored(const DecodedOutput& output, const DecodedOutput& flipped,
                               const at::Tensor& mirror) {
  at::NoGradGuard no_grad;
  const at::Tensor index = mirror.to(at::kCPU, at::kLong);
  DecodedOutput d;
  d.probs = ((output.probs + flipped.probs.index_select(1, index)) / 2).contiguous();
  d.boxes = ((output.boxes + mirror_boxes(flipped.boxes.index_select(1, index))) / 2).contiguous();
  return d;
}

at::Tensor mirror_boxes(const at::Tensor& boxes) {
  return at::stack(
      {1 - boxes.select(-1, 2), boxes.select(-1, 1), 1 - boxes.select(-1, 0), boxes.select(-1, 3)},
      -1);
}

std::vector<Detections> detect(const at::Tensor& loc, const at::Tensor& conf,
                               const at::Tensor& priors, const NetConfig& config,
                               double score_threshold, int max_detections) {
  return select_detections(decode_output(loc, conf, priors, config), config, score_threshold,
                           max_detections);
}

std::vector<Detections> select_detections(const DecodedOutput& output, const NetConfig& config,
                                          double score_threshold, int max_detections) {
  // The selection runs over plain arrays: per class a few comparisons per default box, where a
  // chain of small tensor operations per class would cost more than the network's head.
  const at::Tensor probs_all = output.probs.to(at::kCPU, at::kFloat).contiguous();
  const at::Tensor boxes_all = output.boxes.to(at::kCPU, at::kFloat).contiguous();
  const std::int64_t batch = probs_all.size(0), p = probs_all.size(1), width = probs_all.size(2);
  const auto threshold = static_cast<float>(score_threshold);  // compared in float32, as before
  const auto top_k = static_cast<std::size_t>(std::max(0, config.top_k_per_class));
  const auto cap = static_cast<std::size_t>(std::max(0, max_detections));
  std::vector<Detections> out;
  std::vector<std::vector<std::int64_t>> candidates(static_cast<std::size_t>(width));
  struct Kept {
    float score;
    std::int64_t prior, label;
  };
  std::vector<Kept> kept;
  for (std::int64_t b = 0; b < batch; ++b) {
    const float* probs = probs_all.data_ptr<float>() + b * p * width;
    const float* boxes = boxes_all.data_ptr<float>() + b * p * 4;
    // Every class's candidates in one pass over the default boxes, in default-box order.
    for (auto& c : candidates) c.clear();
    if (cap > 0)
      for (std::int64_t i = 0; i < p; ++i) {
        const float* row = probs + i * width;
        for (std::int64_t c = 1; c < width; ++c)
          if (row[c] >= threshold) candidates[static_cast<std::size_t>(c)].push_back(i);
      }
    // `kept`: the best `cap` so far over the classes done, best first, equal scores in class
    // order, then NMS order. A detection below the cap-th can never come back, so every class
    // only needs the boxes that beat the cap-th best so far (an equal score loses to the earlier
    // class), and at most `cap` of them. Whether NMS keeps a box depends only on the better
    // boxes, so cutting the worse ones off changes nothing.
    kept.clear();
    for (std::int64_t c = 1; c < width; ++c) {
      std::vector<std::int64_t>& list = candidates[static_cast<std::size_t>(c)];
      if (list.empty()) continue;
      // Best first; equal scores in default-box order.
      const auto better = [&](std::int64_t x, std::int64_t y) {
        const float sx = probs[x * width + c], sy = probs[y * width + c];
        return sx > sy || (sx == sy && x < y);
      };
      if (kept.size() == cap) {
        const float bar = kept.back().score;
        list.erase(std::remove_if(list.begin(), list.end(),
                                  [&](std::int64_t i) { return probs[i * width + c] <= bar; }),
                   list.end());
        if (list.empty()) continue;
      }
      if (list.size() > top_k) {
        std::partial_sort(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(top_k),
                          list.end(), better);
        list.resize(top_k);
      } else {
        std::sort(list.begin(), list.end(), better);
      }
      const std::size_t before = kept.size();
      for (std::int64_t i : greedy_nms(boxes, list, config.nms_iou, cap))
        kept.push_back({probs[i * width + c], i, c - 1});
      // Both halves are best first; on equal scores the earlier classes stay first.
      std::inplace_merge(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(before),
                         kept.end(),
                         [](const Kept& x, const Kept& y) { return x.score > y.score; });
      if (kept.size() > cap) kept.resize(cap);
    }
    const auto k = static_cast<std::int64_t>(kept.size());
    Detections d;
    d.boxes = at::empty({k, 4}, at::kFloat);
    d.scores = at::empty({k}, at::kFloat);
    d.labels = at::empty({k}, at::kLong);
    float* db = d.boxes.data_ptr<float>();
    float* ds = d.scores.data_ptr<float>();
    std::int64_t* dl = d.labels.data_ptr<std::int64_t>();
    for (std::int64_t j = 0; j < k; ++j) {
      const Kept& e = kept[static_cast<std::size_t>(j)];
      std::copy(boxes + 4 * e.prior, boxes + 4 * e.prior + 4, db + 4 * j);
      ds[j] = e.score;
      dl[j] = e.label;
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<Detections> select_objects(const DecodedOutput& output, const NetConfig& config,
                                       double score_threshold, int max_detections) {
  const at::Tensor probs_all = output.probs.to(at::kCPU, at::kFloat).contiguous();
  const at::Tensor boxes_all = output.boxes.to(at::kCPU, at::kFloat).contiguous();
  const std::int64_t batch = probs_all.size(0), p = probs_all.size(1), width = probs_all.size(2);
  const auto threshold = static_cast<float>(score_threshold);
  const auto top_k = static_cast<std::size_t>(std::max(0, config.top_k_per_class));
  const auto cap = static_cast<std::size_t>(std::max(0, max_detections));
  std::vector<Detections> out;
  std::vector<float> objectness(static_cast<std::size_t>(p));
  for (std::int64_t b = 0; b < batch; ++b) {
    const float* probs = probs_all.data_ptr<float>() + b * p * width;
    const float* boxes = boxes_all.data_ptr<float>() + b * p * 4;
    std::vector<std::int64_t> list;
    for (std::int64_t i = 0; i < p; ++i) {
      objectness[static_cast<std::size_t>(i)] = 1.0f - probs[i * width];
      if (cap > 0 && objectness[static_cast<std::size_t>(i)] >= threshold) list.push_back(i);
    }
    const auto better = [&](std::int64_t x, std::int64_t y) {
      const float sx = objectness[static_cast<std::size_t>(x)],
                  sy = objectness[static_cast<std::size_t>(y)];
      return sx > sy || (sx == sy && x < y);
    };
    if (list.size() > top_k) {
      std::partial_sort(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(top_k), list.end(),
                        better);
      list.resize(top_k);
    } else {
      std::sort(list.begin(), list.end(), better);
    }
    const std::vector<std::int64_t> kept = greedy_nms(boxes, list, config.nms_iou, cap);
    const auto k = static_cast<std::int64_t>(kept.size());
    const std::int64_t classes = width - 1;
    Detections d;
    d.boxes = at::empty({k, 4}, at::kFloat);
    d.scores = at::empty({k}, at::kFloat);
    d.labels = at::empty({k}, at::kLong);
    d.class_probs = at::empty({k, classes}, at::kFloat);
    float* db = d.boxes.data_ptr<float>();
    float* ds = d.scores.data_ptr<float>();
    float* dc = d.class_probs.data_ptr<float>();
    std::int64_t* dl = d.labels.data_ptr<std::int64_t>();
    for (std::int64_t j = 0; j < k; ++j) {
      const std::int64_t i = kept[static_cast<std::size_t>(j)];
      std::copy(boxes + 4 * i, boxes + 4 * i + 4, db + 4 * j);
      const float o = objectness[static_cast<std::size_t>(i)];
      ds[j] = o;
      std::int64_t best = 0;
      for (std::int64_t c = 0; c < classes; ++c) {
        dc[j * classes + c] = o > 0 ? probs[i * width + 1 + c] / o : 0.0f;  // threshold 0
        if (probs[i * width + 1 + c] > probs[i * width + 1 + best]) best = c;
      }
      dl[j] = best;
    }
    out.push_back(std::move(d));
  }
  return out;
}

Detections score_objects(const Detections& objects, const at::Tensor& class_probs,
                         int classes_per_box, double score_threshold, int max_detections) {
  const at::Tensor o_t = objects.scores.to(at::kCPU, at::kFloat).contiguous();
  const at::Tensor q_t = class_probs.to(at::kCPU, at::kFloat).contiguous();
  const at::Tensor b_t = objects.boxes.to(at::kCPU, at::kFloat).contiguous();
  const std::int64_t k = o_t.size(0), classes = k > 0 ? q_t.size(1) : 0;
  const float* o = o_t.data_ptr<float>();
  const float* q = q_t.data_ptr<float>();
  const auto threshold = static_cast<float>(score_threshold);
  struct Entry {
    float score;
    std::int64_t box, label;
  };
  std::vector<Entry> entries;
  std::vector<std::int64_t> order(static_cast<std::size_t>(classes));
  for (std::int64_t j = 0; j < k; ++j) {
    std::iota(order.begin(), order.end(), 0);
    const float* row = q + j * classes;
    const auto take = std::min<std::int64_t>(classes, std::max(0, classes_per_box));
    std::partial_sort(order.begin(), order.begin() + take, order.end(),
                      [&](std::int64_t a, std::int64_t b) {
                        return row[a] > row[b] || (row[a] == row[b] && a < b);
                      });
    for (std::int64_t m = 0; m < take; ++m) {
      const float score = o[j] * row[order[static_cast<std::size_t>(m)]];
      if (score >= threshold) entries.push_back({score, j, order[static_cast<std::size_t>(m)]});
    }
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.score > b.score; });
  if (entries.size() > static_cast<std::size_t>(std::max(0, max_detections)))
    entries.resize(static_cast<std::size_t>(std::max(0, max_detections)));
  const auto n = static_cast<std::int64_t>(entries.size());
  Detections d;
  d.boxes = at::empty({n, 4}, at::kFloat);
  d.scores = at::empty({n}, at::kFloat);
  d.labels = at::empty({n}, at::kLong);
  const float* bb = b_t.data_ptr<float>();
  float* db = d.boxes.data_ptr<float>();
  float* ds = d.scores.data_ptr<float>();
  std::int64_t* dl = d.labels.data_ptr<std::int64_t>();
  for (std::int64_t j = 0; j < n; ++j) {
    const Entry& e = entries[static_cast<std::size_t>(j)];
    std::copy(bb + 4 * e.box, bb + 4 * e.box + 4, db + 4 * j);
    ds[j] = e.score;
    dl[j] = e.label;
  }
  const auto device = objects.boxes.device();
  d.boxes = d.boxes.to(device);
  d.scores = d.scores.to(device);
  d.labels = d.labels.to(device);
  return d;
}

std::vector<Detections> keep_best(const std::vector<Detections>& detections, double score_threshold,
                                  int max_detections) {
  const auto threshold = static_cast<float>(score_threshold);  // as select_detections compares
  std::vector<Detections> out;
  out.reserve(detections.size());
  for (const Detections& d : detections) {
    const at::Tensor scores = d.scores.to(at::kCPU, at::kFloat).contiguous();
    const float* s = scores.data_ptr<float>();
    std::int64_t k = 0;
    const std::int64_t n = std::min<std::int64_t>(scores.size(0), std::max(0, max_detections));
    while (k < n && s[k] >= threshold) ++k;
    out.push_back({d.boxes.narrow(0, 0, k), d.scores.narrow(0, 0, k), d.labels.narrow(0, 0, k),
                   d.class_probs.defined() ? d.class_probs.narrow(0, 0, k) : at::Tensor()});
  }
  return out;
}

}  // namespace vmrn

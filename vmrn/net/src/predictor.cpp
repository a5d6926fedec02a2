#include "vmrn/net/predictor.hpp"

#include <algorithm>
#include <stdexcept>

#include <torch/torch.h>

#include "vmrn/net/data_loader.hpp"

namespace vmrn {

vmrd::Box to_pixel_box(const std::array<float, 4>& b, int width, int height) {
  vmrd::Box box;
  box.xmin = double{b[0]} * width + 1;
  box.ymin = double{b[1]} * height + 1;
  box.xmax = std::max(double{b[2]} * width, box.xmin);
  box.ymax = std::max(double{b[3]} * height, box.ymin);
  return box;
}

namespace {

// Unordered-pair scores of `boxes` [n, 4] on image `b` of `shared` as PairPredictions, subject and
// object named by `names` (positions or <index> values). With `flipped` (the shared map of the
// images flipped left to right) defined, the scores are the mean of both passes', the boxes
// mirrored for the second.
std::vector<PairPrediction> pairs_of(VmrnImpl& net, const at::Tensor& shared,
                                     const at::Tensor& flipped, std::int64_t b,
                                     const at::Tensor& boxes, const std::vector<int>& names) {
  std::vector<PairPrediction> out;
  const auto n = static_cast<std::int64_t>(names.size());
  if (n < 2) return out;
  const at::Tensor scores =
      (flipped.defined()
           ? net.relation_scores(shared.narrow(0, b, 1), flipped.narrow(0, b, 1), {boxes})
           : net.relation_scores(shared.narrow(0, b, 1), {boxes}))[0]
          .to(at::kCPU, at::kDouble)
          .contiguous();
  const double* s = scores.data_ptr<double>();
  std::int64_t row = 0;
  for (std::int64_t i = 0; i < n; ++i)
    for (std::int64_t j = i + 1; j < n; ++j, ++row)
      out.push_back({names[static_cast<std::size_t>(i)], names[static_cast<std::size_t>(j)],
                     RelationScores{s[3 * row], s[3 * row + 1], s[3 * row + 2]}});
  return out;
}

}  // namespace

Predictions predict(VmrnImpl& net, const vmrd::TensorFile& file, const PredictOptions& options) {
  if (static_cast<int>(file.classes().size()) != net.config().num_classes)
    throw std::invalid_argument("predict: the tensor file has " +
                                std::to_string(file.classes().size()) + " classes, the network " +
                                std::to_string(net.config().num_classes));
  if (options.batch_size == 0) throw std::invalid_argument("predict: batch size 0");
  const bool was_training = net.is_training();
  net.eval();
  torch::NoGradGuard no_grad;
  const auto device = net.priors().device();
  Predictions predictions;
  predictions.relation_score_threshold = options.relation_threshold;
  for (std::size_t first = 0; first < file.size(); first += options.batch_size) {
    const vmrd::TensorBatch batch =
        file.batch(first, std::min(options.batch_size, file.size() - first));
    const at::Tensor images = make_batch(batch.samples).images.to(device);
    const VmrnOutput out = net.forward(images);
    const VmrnOutput flipped = options.flip ? net.forward(images.flip({3})) : VmrnOutput{};
    const at::Tensor flipped_shared = options.flip ? flipped.shared() : at::Tensor();
    const std::vector<Detections> detections = net.rescore(
        out.shared(), flipped_shared, options.flip ? net.detect(out, flipped) : net.detect(out));
    for (std::size_t k = 0; k < batch.samples.size(); ++k) {
      const vmrd::TensorSample& s = batch.samples[k];
      const auto b = static_cast<std::int64_t>(k);
      ImagePredictions image;
      image.id = s.id;
      const Detections& d = detections[k];
      const at::Tensor boxes = d.boxes.to(at::kCPU, at::kFloat).contiguous();
      const float* bp = boxes.data_ptr<float>();
      std::vector<int> kept;
      for (std::int64_t i = 0; i < d.scores.size(0); ++i) {
        Detection det;
        det.label = file.classes()[static_cast<std::size_t>(d.labels[i].item<std::int64_t>())];
        det.score = d.scores[i].item<double>();
        det.box = to_pixel_box({bp[4 * i], bp[4 * i + 1], bp[4 * i + 2], bp[4 * i + 3]}, s.width,
                               s.height);
        if (det.score >= options.relation_threshold) kept.push_back(static_cast<int>(i));
        image.detections.push_back(std::move(det));
      }
      const at::Tensor kept_boxes =
          d.boxes
              .index_select(
                  0, at::tensor(std::vector<std::int64_t>(kept.begin(), kept.end()), at::kLong))
              .to(device);
      image.relations = pairs_of(net, out.shared(), flipped_shared, b, kept_boxes, kept);

      std::vector<float> gt;
      for (const auto& box : s.boxes) gt.insert(gt.end(), box.begin(), box.end());
      const at::Tensor gt_boxes =
          at::tensor(gt, at::kFloat).view({static_cast<std::int64_t>(s.objects()), 4}).to(device);
      image.gt_relations = pairs_of(net, out.shared(), flipped_shared, b, gt_boxes, s.indices);
      predictions.images.push_back(std::move(image));
    }
    if (options.progress) options.progress(first + batch.samples.size(), file.size());
  }
  if (was_training) net.train();
  return predictions;
}

vmrd::Dataset ground_truth_of(const vmrd::TensorFile& file) {
  vmrd::Dataset ds;
  ds.classes = file.classes();
  ds.has_class_file = true;
  for (std::size_t first = 0; first < file.size(); first += 64) {
    const vmrd::TensorBatch batch =
        file.batch(first, std::min<std::size_t>(64, file.size() - first));
    for (const vmrd::TensorSample& s : batch.samples) {
      vmrd::Annotation a;
      a.filename = s.id + ".jpg";
      a.size = {s.width, s.height, 3};
      const std::size_t n = s.objects();
      for (std::size_t i = 0; i < n; ++i) {
        if (s.classes[i] < 0) continue;
        vmrd::Object o;
        o.name = ds.classes[static_cast<std::size_t>(s.classes[i])];
        o.index = s.indices[i];
        o.difficult = s.difficult[i] != 0;
        o.box = to_pixel_box(s.boxes[i], s.width, s.height);
        for (std::size_t j = 0; j < n; ++j) {
          if (j == i || s.classes[j] < 0) continue;
          // Entry (i, j): 1 when i is j's parent (j in i's <children>), 2 when i rests on j.
          if (s.relation(i, j) == 1) o.children.push_back(s.indices[j]);
          if (s.relation(i, j) == 2) o.parents.push_back(s.indices[j]);
        }
        a.objects.push_back(std::move(o));
      }
      ds.ids.push_back(s.id);
      ds.annotations.push_back(std::move(a));
    }
  }
  return ds;
}

Metrics evaluate_on(VmrnImpl& net, const vmrd::TensorFile& file, const PredictOptions& options) {
  const vmrd::Dataset truth = ground_truth_of(file);
  Predictions predictions = predict(net, file, options);
  for (std::size_t k = 0; k < predictions.images.size(); ++k) {
    const vmrd::Annotation& a = truth.annotations[k];
    if (!predictions.images[k].gt_relations) continue;
    auto& pairs = *predictions.images[k].gt_relations;
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                               [&](const PairPrediction& p) {
                                 return a.find(p.subject) == nullptr || a.find(p.object) == nullptr;
                               }),
                pairs.end());
  }
  EvalOptions eval;
  eval.source = "validation predictions";
  return evaluate(truth, predictions, eval);
}

}  // namespace vmrn

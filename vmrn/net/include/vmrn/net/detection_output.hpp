// SSD inference: decode the offsets, per-class non-maximum suppression, the best detections of
// each image.
#pragma once

#include <cstdint>
#include <vector>

#include <ATen/core/Tensor.h>

#include "vmrn/net/net_config.hpp"

namespace vmrn {

// The detections of one image, best first.
struct Detections {
  at::Tensor boxes;   // [k, 4] float32 corner form, normalised, clamped to [0, 1]
  at::Tensor scores;  // [k] float32 softmax probability of the class (select_objects: objectness)
  at::Tensor labels;  // [k] int64 class id in 0..C-1
  // select_objects only: [k, C] float32, P(class | object) of the SSD head (its class
  // probabilities over the objectness); undefined otherwise.
  at::Tensor class_probs;
};

// Greedy NMS: the indices of the boxes kept (`boxes` [k, 4] corner form, `scores` [k]), by
// descending score (ties: the earlier box); a box is suppressed by a kept one of IoU > iou.
std::vector<std::int64_t> nms(const at::Tensor& boxes, const at::Tensor& scores, double iou);

// Per image of `loc` [B, P, 4] and `conf` [B, P, C + 1] (logits): for each class, the boxes of
// probability >= score_threshold, the top_k_per_class best, NMS at nms_iou; then the
// `max_detections` best over all classes. Thresholds from `config` unless given.
std::vector<Detections> detect(const at::Tensor& loc, const at::Tensor& conf,
                               const at::Tensor& priors, const NetConfig& config);
std::vector<Detections> detect(const at::Tensor& loc, const at::Tensor& conf,
                               const at::Tensor& priors, const NetConfig& config,
                               double score_threshold, int max_detections);

// detect() in two halves, so that two passes can be combined between them.
struct DecodedOutput {
  at::Tensor probs;  // [B, P, C + 1] float32 softmax probabilities, background first, on the CPU
  at::Tensor boxes;  // [B, P, 4] float32 corner form, normalised, clamped to [0, 1], on the CPU
};
DecodedOutput decode_output(const at::Tensor& loc, const at::Tensor& conf, const at::Tensor& priors,
                            const NetConfig& config);
std::vector<Detections> select_detections(const DecodedOutput& output, const NetConfig& config,
                                          double score_threshold, int max_detections);

// The class-agnostic half of NetConfig::detection_scores "objectness": per image, the default
// boxes of objectness 1 - p(background) >= score_threshold, the top_k_per_class best (ties: the
// earlier box), greedy NMS at nms_iou among them all, at most max_detections, best first; each
// labelled with its most probable class, scored by its objectness, with its class_probs.
std::vector<Detections> select_objects(const DecodedOutput& output, const NetConfig& config,
                                       double score_threshold, int max_detections);

// The other half: each box of `objects` (select_objects) becomes a detection of each of its
// `classes_per_box` most probable classes (by `class_probs` [k, C] rows, P(class | object); ties:
// the lower class), scored objectness x P(class | object), those >= score_threshold, best first
// (ties: box order, then class order), at most max_detections.
Detections score_objects(const Detections& objects, const at::Tensor& class_probs,
                         int classes_per_box, double score_threshold, int max_detections);

// The detections of each image of `detections` (best first, as detect() gives them) of score >=
// score_threshold, at most max_detections. For the output of detect() at a threshold no higher and
// a cap no lower, this is exactly what detect() gives at score_threshold and max_detections:
// whether NMS keeps a box depends only on the better boxes.
std::vector<Detections> keep_best(const std::vector<Detections>& detections, double score_threshold,
                                  int max_detections);

// Horizontal-flip test-time augmentation.
// mirror_permutation: [P] int64, priors[m[i]] is priors[i] (centre form) mirrored left to right,
// cx -> 1 - cx with the same cy, w and h; throws std::invalid_argument naming a default box that
// has no mirror image (SSD's grids and shapes are symmetric, so every one has).
at::Tensor mirror_permutation(const at::Tensor& priors);
// The mean of `output` (of the images) and `flipped` (of the images flipped left to right), per
// default box: the flipped pass's box m[i] is mirrored back and paired with box i; probabilities
// and corner coordinates are averaged.
DecodedOutput average_mirrored(const DecodedOutput& output, const DecodedOutput& flipped,
                               const at::Tensor& mirror);
// Normalised corner-form boxes [..., 4] mirrored left to right: (1 - x1, y0, 1 - x0, y1).
at::Tensor mirror_boxes(const at::Tensor& boxes);

}  // namespace vmrn

// SSD inference: decode the offsets, per-class non-maximum suppression, the best detections of
// each image.
#pragma once

#include <cstdint>
#include <vector>

#include <ATen/core/Tensor.h>

#include "vmrn/net_config.hpp"

namespace vmrn {

// The detections of one image, best first.
struct Detections {
  at::Tensor boxes;   // [k, 4] float32 corner form, normalised, clamped to [0, 1]
  at::Tensor scores;  // [k] float32 softmax probability of the class
  at::Tensor labels;  // [k] int64 class id in 0..C-1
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

}  // namespace vmrn

// The SSD multibox loss: smooth L1 (beta 1) on the offsets of positive default boxes plus cross
// entropy on positives and hard negatives, both summed and divided by the number of positives
// in the batch (at least 1). Matching at config.match_iou, or by ATSS (config.assignment "atss",
// which needs the source maps' sizes, `map_sizes`); negatives mined below config.negative_iou.
#pragma once

#include <cstdint>
#include <vector>

#include <ATen/core/Tensor.h>

#include "vmrn/net/net_config.hpp"

namespace vmrn {

// Hard negative mining. `conf_loss` [B, P] is each default box's background cross entropy,
// `positive` [B, P] bool, `neutral` [B, P] bool (or undefined: none) the default boxes that are
// neither. Per image, the candidates (neither positive nor neutral) of largest loss are kept, as
// many as min(ratio * positives, candidates) of that image (ties: the earlier default box).
// Returns [B, P] bool, true for kept negatives only.
at::Tensor hard_negative_mask(const at::Tensor& conf_loss, const at::Tensor& positive, int ratio,
                              const at::Tensor& neutral = {});

struct MultiboxLoss {
  at::Tensor loc;   // scalar
  at::Tensor conf;  // scalar
  std::int64_t positives = 0;
  std::int64_t negatives = 0;  // hard negatives kept
};

// `loc` [B, P, 4] predicted offsets, `conf` [B, P, C + 1] class logits (0 background);
// gt_boxes[b] [n_b, 4] corner form, gt_classes[b] [n_b] int64 in 0..C-1; `priors` [P, 4]
// centre form.
MultiboxLoss multibox_loss(const at::Tensor& loc, const at::Tensor& conf,
                           const std::vector<at::Tensor>& gt_boxes,
                           const std::vector<at::Tensor>& gt_classes, const at::Tensor& priors,
                           const NetConfig& config, const std::vector<int>& map_sizes = {});

}  // namespace vmrn

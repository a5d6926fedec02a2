// Box geometry, SSD box encoding and the matching of default boxes to ground truth.
//
// Corner form is (x0, y0, x1, y1), centre form (cx, cy, w, h), both in normalised image
// coordinates (continuous edges, so a box's width is x1 - x0: no +1 pixel convention inside the
// network). Encoding with variances (v0, v1) = (0.1, 0.2) by default:
//   t_cx = (g_cx - p_cx) / (v0 * p_w), t_cy likewise, t_w = log(g_w / p_w) / v1, t_h likewise.
#pragma once

#include <optional>

#include <ATen/core/Tensor.h>

namespace vmrn {

at::Tensor to_corners(const at::Tensor& center);  // [..., 4] centre form -> corner form
at::Tensor to_center(const at::Tensor& corners);  // [..., 4] corner form -> centre form

// IoU of every box of a [n, 4] with every box of b [m, 4] (corner form): [n, m]. Empty boxes
// have IoU 0 with everything.
at::Tensor box_iou(const at::Tensor& a, const at::Tensor& b);

// Encodes ground-truth boxes `matched` [P, 4] (corner form) against default boxes `priors`
// [P, 4] (centre form): [P, 4] offsets.
at::Tensor encode_boxes(const at::Tensor& matched, const at::Tensor& priors, double v0 = 0.1,
                        double v1 = 0.2);
// The inverse: offsets `loc` [..., P, 4] to corner-form boxes [..., P, 4].
at::Tensor decode_boxes(const at::Tensor& loc, const at::Tensor& priors, double v0 = 0.1,
                        double v1 = 0.2);

struct MatchResult {
  at::Tensor loc;      // [P, 4] encoded offsets to the matched ground truth (0 for background)
  at::Tensor labels;   // [P] int64: 0 background, else the ground truth's class + 1
  at::Tensor gt;       // [P] int64: the ground truth matched (its row), -1 for background
  at::Tensor neutral;  // [P] bool: labelled background but not a negative (the neutral zone)
};

// SSD matching: every default box takes the ground truth of largest IoU and is positive when
// that IoU >= threshold; then each ground truth takes its own best default box whatever the
// IoU (later ground truths win a default box that two of them prefer). `gt_boxes` [n, 4] corner
// form, `gt_classes` [n] int64 class ids in 0..C-1, `priors` [P, 4] centre form. With n = 0
// every default box is background. A default box that is not positive and whose largest IoU is
// at least `negative_threshold` (<= threshold) is neutral; negative_threshold == threshold (the
// default when left out): none is.
MatchResult match_default_boxes(const at::Tensor& gt_boxes, const at::Tensor& gt_classes,
                                const at::Tensor& priors, double threshold = 0.5, double v0 = 0.1,
                                double v1 = 0.2,
                                std::optional<double> negative_threshold = std::nullopt);

}  // namespace vmrn

// Box geometry, SSD box encoding and the matching of default boxes to ground truth.
//
// Corner form is (x0, y0, x1, y1), centre form (cx, cy, w, h), both in normalised image
// coordinates (continuous edges, so a box's width is x1 - x0: no +1 pixel convention inside the
// network). Encoding with variances (v0, v1) = (0.1, 0.2) by default:
//   t_cx = (g_cx - p_cx) / (v0 * p_w), t_cy likewise, t_w = log(g_w / p_w) / v1, t_h likewise.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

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

// ATSS matching (NetConfig::assignment "atss"): for each ground truth, on each source map the
// default boxes of the `top_k` cells whose centres are nearest the box's centre are candidates
// (the map's first top_k x boxes_per_cell[k] boxes by centre distance, ties to the earlier box, a
// cell's boxes being contiguous; all of them on a map of fewer cells); the candidates whose IoU is
// at least the mean plus the standard deviation (unbiased) of the candidates' IoUs and whose centre
// lies strictly inside the box are positive. A default box positive for several ground truths takes
// the one of largest IoU (ties: the earlier). A ground truth left without a positive then takes its
// own best default box whatever the IoU, where that box is not another's positive (never taking one
// away, unlike SSD's forced matches). `level_counts` holds the default boxes of each source map, in
// the priors' order (their sum is P), boxes_per_cell how many each of its cells has. Neutral: not
// positive and largest IoU at least `negative_threshold`. Throws std::invalid_argument when
// level_counts does not add up to P, the two lists differ in length, or top_k < 1.
MatchResult match_atss(const at::Tensor& gt_boxes, const at::Tensor& gt_classes,
                       const at::Tensor& priors, const std::vector<std::int64_t>& level_counts,
                       const std::vector<int>& boxes_per_cell, int top_k, double negative_threshold,
                       double v0 = 0.1, double v1 = 0.2);

}  // namespace vmrn

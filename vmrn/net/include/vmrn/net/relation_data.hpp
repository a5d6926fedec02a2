// Relation training data for one image: which boxes go through OP2L, which pairs of them, and
// each pair's target class (0 parent, 1 child, 2 none; op2l.hpp).
//
// - Offline data: the ground-truth boxes, all n(n - 1) ordered pairs, targets from the relation
//   matrix.
// - Online data: the detector's current detections. Each takes the ground truth it overlaps most
//   (largest IoU; ties: the earlier ground truth), if that IoU is at least min_iou; the others
//   are dropped. Pairs of the kept detections in all_ordered_pairs order, except pairs whose two
//   detections took the same ground truth; a pair's target is the relation of the two ground
//   truths. Classes play no part.
#pragma once

#include <ATen/core/Tensor.h>

namespace vmrn {

struct RelationSamples {
  at::Tensor boxes;    // [m, 4] corner form, normalised
  at::Tensor pairs;    // [p, 2] int64 positions in boxes
  at::Tensor targets;  // [p] int64 in {0, 1, 2}
  at::Tensor gt;       // [m] int64 ground truth of each box (itself for offline data)
};

// The ground truth each detection overlaps most: [m] int64, -1 where the largest IoU is below
// min_iou or there is no ground truth. `detections` [m, 4], `gt_boxes` [n, 4] corner form.
at::Tensor assign_detections(const at::Tensor& detections, const at::Tensor& gt_boxes,
                             double min_iou);

RelationSamples offline_relation_samples(const at::Tensor& gt_boxes, const at::Tensor& relations);
RelationSamples online_relation_samples(const at::Tensor& detections, const at::Tensor& gt_boxes,
                                        const at::Tensor& relations, double min_iou);

}  // namespace vmrn

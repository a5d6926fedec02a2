// The Object Pairing Pooling Layer (OP2L): for the boxes of each image of a batch, the pairs to
// classify and their ROI-aligned features, in one forward pass for the whole batch.
//
// Pair order (all ordered pairs of n boxes, n(n - 1) of them): subject-major, object-minor,
// skipping i == j: (0, 1), (0, 2), ..., (0, n-1), (1, 0), (1, 2), ..., (n-1, n-2). The pair
// (i, j) is at row i * (n - 1) + (j < i ? j : j - 1). Images follow each other in batch order.
// The label of pair (i, j) is the relation matrix entry (i, j) minus 1 (relation_targets): 0
// parent (i is j's parent: j rests on i), 1 child, 2 none.
#pragma once

#include <cstdint>
#include <vector>

#include <ATen/core/Tensor.h>

namespace vmrn {

// [n(n - 1), 2] int64 (subject, object) in the order above; [0, 2] for n < 2.
at::Tensor all_ordered_pairs(std::int64_t n);

// The smallest box holding both boxes of each pair: `boxes` [n, 4] corner form, `pairs` [p, 2];
// returns [p, 4].
at::Tensor union_boxes(const at::Tensor& boxes, const at::Tensor& pairs);

// Spatial masks of the pairs: for each pair, two s x s maps over its union box's bins (the bins
// roi_align pools), channel 0 the subject's box and channel 1 the object's, each bin holding the
// fraction of its area that the box covers (in [0, 1]; a union of no width or height is covered
// by both). `boxes` [n, 4] corner form, `pairs` [p, 2]; returns [p, 2, s, s]. They tell the
// relation head where each object lies in the union and how the two overlap, which the union's
// features alone do not (they are the same for (i, j) and (j, i)).
at::Tensor pair_masks(const at::Tensor& boxes, const at::Tensor& pairs, int roi_size);

// The geometry of the pairs as numbers, [p, kPairGeometry]: the subject's box and the object's
// (corner form, fractions of the image), their difference (subject minus object), the log of
// the subject's area over the object's (areas at least 1e-6, the log clamped to [-4, 4]), and
// the intersection over the subject's area, over the object's and over the union (IoU).
constexpr int kPairGeometry = 16;
at::Tensor pair_geometry(const at::Tensor& boxes, const at::Tensor& pairs);

// Relation class targets of `pairs` [p, 2] from an n x n relation matrix (int, 1 parent, 2 child,
// 3 none, as in the tensor file): [p] int64 in {0, 1, 2}.
at::Tensor relation_targets(const at::Tensor& relations, const at::Tensor& pairs);

struct PairFeatures {
  // ROI features of every box of the batch (images in order, boxes in order), [N, C, s, s].
  // Subject and object features of pair q are rows subject[q] and object[q] of it: the relation
  // head runs its subject and object branches once per box, which equals running them per pair.
  at::Tensor box_features;
  at::Tensor union_features;         // [P, C, s, s], one per pair
  at::Tensor union_masks;            // [P, 2, s, s] pair_masks, one per pair
  at::Tensor geometry;               // [P, kPairGeometry] pair_geometry, one per pair
  at::Tensor subject;                // [P] int64 rows of box_features
  at::Tensor object;                 // [P] int64 rows of box_features
  at::Tensor image;                  // [P] int64 image of each pair
  at::Tensor boxes;                  // [N, 4] the boxes of box_features, normalised corner form
  std::vector<std::int64_t> counts;  // boxes per image, in batch order (their sum is N)
  std::int64_t pairs() const { return subject.size(0); }
};

// `features` [B, C, H, W] (the shared stride-8 map), boxes[b] [n_b, 4] normalised corner form,
// pairs[b] [p_b, 2] positions in boxes[b] (all_ordered_pairs(n_b) for all pairs). One roi_align
// call for the boxes and union boxes of all images.
PairFeatures op2l(const at::Tensor& features, const std::vector<at::Tensor>& boxes,
                  const std::vector<at::Tensor>& pairs, int roi_size = 7, int sampling = 2);

// Relation probabilities per unordered pair from the logits [n(n - 1), 3] of all ordered pairs
// of n boxes (all_ordered_pairs order): for a < b, the mean of softmax(a, b) and softmax(b, a)
// with parent and child swapped. Returns [n(n - 1) / 2, 3] with rows (0, 1), (0, 2), ...,
// (0, n-1), (1, 2), ..., (n-2, n-1); columns parent, child, none of a with respect to b.
at::Tensor unordered_pair_scores(const at::Tensor& logits, std::int64_t n);

}  // namespace vmrn

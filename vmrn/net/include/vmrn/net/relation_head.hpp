// The relation classifier on OP2L features: three convolutional branches (subject, object,
// union), each two 3x3 convolutions (padding 1) of `branch_channels` with group normalisation
// (8 groups, or none when `norm` is off) and ReLU; the three outputs concatenated
// ([P, 3 * branch_channels, s, s]) and flattened; two fully connected layers of `fc` units with
// ReLU; a linear 3-way classifier (parent, child, none; see op2l.hpp). With `masks` on, the
// union branch also takes the pair's two spatial masks (pair_masks in op2l.hpp) as two more input
// channels. With `geometry` on, the pair's geometry (pair_geometry) goes through a fully
// connected layer of kGeometryUnits with ReLU and joins the flattened branches before the two
// fully connected layers. With both off, the head is the paper's. With `context` layers (> 0),
// each pair also gets its subject's and its object's encoding by RelationContext (below), each
// through a linear map into the first fully connected layer: the pair is judged knowing the
// other objects of its image.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/linear.h>

#include "vmrn/net/op2l.hpp"

namespace vmrn {

// Self-attention over the boxes of each image (relations judged per image, not per pair): each
// box a token of kUnits, the sum of a linear map of its ROI features (flattened) and one of its
// box (x1, y1, x2, y2, width, height as fractions of the image), through `layers` transformer
// encoder layers (kHeads heads, a feed-forward of kFeedForward, no dropout), the tokens of one
// image attending to each other only. Box order is kept; an image without boxes adds none.
class RelationContextImpl : public torch::nn::Module {
 public:
  static constexpr int kUnits = 64, kHeads = 4, kFeedForward = 128;
  RelationContextImpl(int in_channels, int roi_size, int layers);
  // `box_features` [N, in_channels, s, s], `boxes` [N, 4], `counts` the boxes of each image (in
  // order, sum N) -> [N, kUnits].
  at::Tensor forward(const at::Tensor& box_features, const at::Tensor& boxes,
                     const std::vector<std::int64_t>& counts);

 private:
  torch::nn::Linear appearance_{nullptr}, place_{nullptr};
  torch::nn::ModuleList layers_{nullptr};
};
TORCH_MODULE(RelationContext);

class RelationHeadImpl : public torch::nn::Module {
 public:
  static constexpr int kGeometryUnits = 64;
  RelationHeadImpl(int in_channels, int branch_channels, int fc, int roi_size, bool norm,
                   bool masks, bool geometry, int context = 0);
  // [P, 3] logits, one row per pair of `pairs`.
  at::Tensor forward(const PairFeatures& pairs);

 private:
  // The subject and the object branch on the boxes' features, [n, c, s, s] each.
  std::pair<at::Tensor, at::Tensor> box_branches(const at::Tensor& boxes);
  bool masks_, geometry_;
  torch::nn::Sequential geometry_net_{nullptr};
  torch::nn::Sequential subject_{nullptr}, object_{nullptr}, union_{nullptr}, fc_{nullptr};
  RelationContext context_{nullptr};
  torch::nn::Linear context_subject_{nullptr}, context_object_{nullptr};
};
TORCH_MODULE(RelationHead);

}  // namespace vmrn

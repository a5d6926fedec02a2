// The relation classifier on OP2L features: three convolutional branches (subject, object,
// union), each two 3x3 convolutions (padding 1) of `branch_channels` with group normalisation
// (8 groups, or none when `norm` is off) and ReLU; the three outputs concatenated
// ([P, 3 * branch_channels, s, s]) and flattened; two fully connected layers of `fc` units with
// ReLU; a linear 3-way classifier (parent, child, none; see op2l.hpp). With `masks` on, the
// union branch also takes the pair's two spatial masks (pair_masks in op2l.hpp) as two more input
// channels. With `geometry` on, the pair's geometry (pair_geometry) goes through a fully
// connected layer of kGeometryUnits with ReLU and joins the flattened branches before the two
// fully connected layers. With both off, the head is the paper's.
#pragma once

#include <utility>

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/linear.h>

#include "vmrn/net/op2l.hpp"

namespace vmrn {

class RelationHeadImpl : public torch::nn::Module {
 public:
  static constexpr int kGeometryUnits = 64;
  RelationHeadImpl(int in_channels, int branch_channels, int fc, int roi_size, bool norm,
                   bool masks, bool geometry);
  // [P, 3] logits, one row per pair of `pairs`.
  at::Tensor forward(const PairFeatures& pairs);

 private:
  // The subject and the object branch on the boxes' features, [n, c, s, s] each.
  std::pair<at::Tensor, at::Tensor> box_branches(const at::Tensor& boxes);
  bool masks_, geometry_;
  torch::nn::Sequential geometry_net_{nullptr};
  torch::nn::Sequential subject_{nullptr}, object_{nullptr}, union_{nullptr}, fc_{nullptr};
};
TORCH_MODULE(RelationHead);

}  // namespace vmrn

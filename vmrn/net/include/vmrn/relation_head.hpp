// The relation classifier on OP2L features: three convolutional branches (subject, object,
// union), each two 3x3 convolutions (padding 1) of `branch_channels` with group normalisation
// (8 groups, or none when `norm` is off) and ReLU; the three outputs concatenated
// ([P, 3 * branch_channels, s, s]) and flattened; two fully connected layers of `fc` units with
// ReLU; a linear 3-way classifier (parent, child, none; see op2l.hpp).
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/linear.h>

#include "vmrn/op2l.hpp"

namespace vmrn {

class RelationHeadImpl : public torch::nn::Module {
 public:
  RelationHeadImpl(int in_channels, int branch_channels, int fc, int roi_size, bool norm);
  // [P, 3] logits, one row per pair of `pairs`.
  at::Tensor forward(const PairFeatures& pairs);

 private:
  torch::nn::Sequential subject_{nullptr}, object_{nullptr}, union_{nullptr}, fc_{nullptr};
};
TORCH_MODULE(RelationHead);

}  // namespace vmrn

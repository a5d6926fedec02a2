// A second look at the class of each detection: the box's ROI-aligned features (roi_size x
// roi_size, as OP2L pools them) from the shared stride-8 map, or from the first source maps
// stacked (NetConfig::class_head_maps; VmrnImpl::class_logits pools them), through `convs` 3x3
// convolutions of kChannels (padding 1, group normalisation of 8 groups, ReLU), flattened,
// through two fully connected layers of kUnits with ReLU and a linear classifier over the
// classes and the background. The SSD head classifies each default box from a 3 x 3 window of
// its source map; this head sees the whole box. VmrnImpl::rescore combines the two
// (vmrn_model.hpp).
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>

namespace vmrn {

class ClassHeadImpl : public torch::nn::Module {
 public:
  static constexpr int kUnits = 256;
  static constexpr int kChannels = 128;
  ClassHeadImpl(int in_channels, int roi_size, int num_classes, int convs = 0);
  // `box_features` [N, in_channels, roi_size, roi_size] -> [N, num_classes + 1] logits,
  // background first (as the SSD head's).
  at::Tensor forward(const at::Tensor& box_features);

 private:
  torch::nn::Sequential fc_{nullptr};
};
TORCH_MODULE(ClassHead);

}  // namespace vmrn

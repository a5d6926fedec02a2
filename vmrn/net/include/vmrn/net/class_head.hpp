// A second look at the class of each detection: the box's ROI-aligned features from the shared
// stride-8 map (as OP2L pools them, roi_size x roi_size), flattened, through two fully connected
// layers of kUnits with ReLU and a linear classifier over the classes and the background. The
// SSD head classifies each default box from a 3 x 3 window of its source map; this head sees the
// whole box. VmrnImpl::rescore combines the two (vmrn_model.hpp).
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>

namespace vmrn {

class ClassHeadImpl : public torch::nn::Module {
 public:
  static constexpr int kUnits = 256;
  ClassHeadImpl(int in_channels, int roi_size, int num_classes);
  // `box_features` [N, in_channels, roi_size, roi_size] -> [N, num_classes + 1] logits,
  // background first (as the SSD head's).
  at::Tensor forward(const at::Tensor& box_features);

 private:
  torch::nn::Sequential fc_{nullptr};
};
TORCH_MODULE(ClassHead);

}  // namespace vmrn

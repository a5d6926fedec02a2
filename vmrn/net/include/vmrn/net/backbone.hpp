// The shared feature extractor and SSD source maps of a config (net_config.hpp describes the
// layers of "compact" and "vgg16").
#pragma once

#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/conv.h>

#include "vmrn/net/net_config.hpp"

namespace vmrn {

class BackboneImpl : public torch::nn::Module {
 public:
  explicit BackboneImpl(const NetConfig& config);
  // `images` [B, 3, S, S] -> six source maps [B, channels()[k], map_sizes()[k], map_sizes()[k]];
  // maps[0] is the shared stride-8 map that OP2L pools from; with config.top_down it is the
  // last stride-8 layer's output plus the 1x1-convolved maps[1] upsampled to its size
  // (nearest), while maps[1] and the rest are computed from that layer's output alone.
  std::vector<at::Tensor> forward(const at::Tensor& images);
  const std::vector<int>& channels() const { return channels_; }
  // Cells per side of each source map at config.image_size, computed from the layers'
  // arithmetic (no dry run).
  const std::vector<int>& map_sizes() const { return sizes_; }

 private:
  std::vector<torch::nn::Sequential> stages_;
  std::vector<int> channels_, sizes_;
  torch::nn::Conv2d lateral_{nullptr};  // the top-down path's 1x1 convolution, when on
};
TORCH_MODULE(Backbone);

}  // namespace vmrn

// A batch of training or evaluation data as tensors: what DataLoader produces and Vmrn consumes.
#pragma once

#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

namespace vmrn {

struct Batch {
  // [B, 3, S, S] float32 RGB, each channel normalised as (value / 255 - mean) / std with the
  // ImageNet statistics (kImageMean, kImageStd).
  at::Tensor images;
  std::vector<at::Tensor> boxes;      // per image [n, 4] float32 corner form, normalised
  std::vector<at::Tensor> classes;    // per image [n] int64 class ids 0..C-1
  std::vector<at::Tensor> relations;  // per image [n, n] int64: 0 diagonal, 1 parent, 2 child,
                                      // 3 none (entry (i, j) as in the tensor file)
  std::vector<std::string> ids;       // image ids
  std::vector<std::size_t> indices;   // positions of the images in the tensor file
  std::size_t size() const { return boxes.size(); }
};

inline constexpr float kImageMean[3] = {0.485f, 0.456f, 0.406f};
inline constexpr float kImageStd[3] = {0.229f, 0.224f, 0.225f};

}  // namespace vmrn

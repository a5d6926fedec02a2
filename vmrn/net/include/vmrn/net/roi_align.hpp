// ROI align, which libtorch lacks: computed directly on the CPU, or from differentiable libtorch
// ops (grid_sample) anywhere.
//
// Coordinates: a feature map of H x W cells covers the whole image, so a normalised image point
// (x, y) in [0, 1] lies at feature coordinates (x * W - 0.5, y * H - 0.5) in cell-centre units
// (cell (r, c) has its centre at (c, r)); this is "aligned" ROI align (no half-pixel shift
// error), and exactly grid_sample's convention with align_corners = false.
// Each box is split into output_size x output_size bins; each bin averages sampling x sampling
// bilinear samples at the centres of a regular sub-grid. A sample outside the map takes the
// value at the nearest point of the map (grid_sample's "border" padding: the coordinate is
// clamped to [0, W - 1] and [0, H - 1]).
// Gradients flow to the features (not to the boxes).
#pragma once

#include <ATen/core/Tensor.h>

namespace vmrn {

// `features` [B, C, H, W]; `rois` [R, 5] rows (image index in 0..B-1, x0, y0, x1, y1) with the
// corners normalised. Returns [R, C, output_size, output_size]. On the CPU in float, the bins are
// summed straight from the map and, when the features need a gradient, it goes back to the map
// by the adjoint sums (an autograd function); elsewhere roi_align_sampled computes them. Throws
// std::out_of_range for a box naming no image of the batch.
at::Tensor roi_align(const at::Tensor& features, const at::Tensor& rois, int output_size = 7,
                     int sampling = 2);

// The same from differentiable libtorch ops, for any device and type: one grid_sample call for
// the whole batch, each image's boxes laid out side by side, padded to the image with most.
at::Tensor roi_align_sampled(const at::Tensor& features, const at::Tensor& rois,
                             int output_size = 7, int sampling = 2);

}  // namespace vmrn

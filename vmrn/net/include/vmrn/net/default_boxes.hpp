// SSD default boxes (priors) over the source maps.
//
// Boxes are in normalised image coordinates: x and y in [0, 1] from the image's left and top
// edges (the tensor file's convention, docs/tensors.md), as (cx, cy, w, h). On source map k of
// f x f cells, cell (i, j) (row i, column j) has its centre at ((j + 0.5) / f, (i + 0.5) / f),
// and carries, in this order: a square of side min_sizes[k], a square of side
// sqrt(min_sizes[k] * max_sizes[k]), then for each aspect ratio r a box of w = min * sqrt(r),
// h = min / sqrt(r) and one of w = min / sqrt(r), h = min * sqrt(r). Boxes are ordered by map,
// then row, then column, then the order above, which is the order of the SSD head's outputs.
// Every value is clamped to [0, 1], as in the reference SSD.
#pragma once

#include <cstdint>
#include <vector>

#include <ATen/core/Tensor.h>

#include "vmrn/net/net_config.hpp"

namespace vmrn {

// The number of default boxes for source maps of `map_sizes` cells a side.
std::int64_t default_box_count(const NetConfig& config, const std::vector<int>& map_sizes);

// [P, 4] float32 (cx, cy, w, h), P = default_box_count(config, map_sizes). Throws
// std::invalid_argument when map_sizes does not have one entry per entry of config.min_sizes.
at::Tensor default_boxes(const NetConfig& config, const std::vector<int>& map_sizes);

}  // namespace vmrn

// ROI align, the Object Pairing Pooling Layer and the relation head: the relation side of VMRN,
// in one translation unit (libtorch is slow to compile).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include "vmrn/net/class_head.hpp"
#include "vmrn/net/op2l.hpp"
#include "vmrn/net/relation_head.hpp"
#include "vmrn/net/roi_align.hpp"

namespace vmrn {

namespace {

// One axis of a box's bins: for bin k, its 2 * sampling bilinear taps (cell index and weight,
// the weights of a bin summing to 1), as grid_sample places and weighs them (see roi_align.hpp).
struct Taps {
  std::vector<std::int64_t> index;  // [bins * 2 * sampling]
  std::vector<float> weight;
};

Taps axis_taps(double lo, double hi, std::int64_t cells, int bins, int sampling) {
  Taps t;
  const std::int64_t side = std::int64_t{bins} * sampling;
  const double last = static_cast<double>(cells - 1);
  for (std::int64_t m = 0; m < side; ++m) {
    const double at = lo + (static_cast<double>(m) + 0.5) / static_cast<double>(side) * (hi - lo);
    // Clamped as the border padding clamps; a NaN coordinate (a diverged network's box) reads
    // the first cell rather than outside the map.
    double cell = at * static_cast<double>(cells) - 0.5;
    cell = cell > 0 ? std::min(cell, last) : 0.0;
    const auto c0 = static_cast<std::int64_t>(std::floor(cell));
    const double frac = cell - static_cast<double>(c0);
    t.index.push_back(c0);
    t.index.push_back(std::min(c0 + 1, cells - 1));
    t.weight.push_back(static_cast<float>((1 - frac) / sampling));
    t.weight.push_back(static_cast<float>(frac / sampling));
  }
  return t;
}

// y += w * x over n floats, in blocks of 8 that the compiler vectorises at -O2.
void add_scaled(float* __restrict y, const float* __restrict x, float w, std::int64_t n) {
  std::int64_t c = 0;
  for (; c + 8 <= n; c += 8)
    for (int k = 0; k < 8; ++k) y[c + k] += w * x[c + k];
  for (; c < n; ++c) y[c] += w * x[c];
}

// The boxes as doubles on the CPU, each checked to name an image of the batch.
at::Tensor checked_boxes(const at::Tensor& rois, std::int64_t batch) {
  const at::Tensor boxes = rois.detach().to(at::kCPU, at::kDouble).contiguous();
  const double* box = boxes.data_ptr<double>();
  for (std::int64_t r = 0; r < boxes.size(0); ++r) {
    if (!(box[r * 5] >= 0 && box[r * 5] < static_cast<double>(batch))) {
      char image[32];
      std::snprintf(image, sizeof image, "%g", box[r * 5]);
      throw std::out_of_range("roi_align: box " + std::to_string(r) + " names image " + image +
                              " of a batch of " + std::to_string(batch));
    }
  }
  return boxes;
}

// The values of the grid_sample path computed directly, for CPU float maps: each bin sums its
// 4 * sampling^2 taps over the channels of a cell, which lie side by side in a channels-last copy
// of the map.
at::Tensor roi_align_direct(const at::Tensor& features, const at::Tensor& rois, int output_size,
                            int sampling) {
  const std::int64_t batch = features.size(0), channels = features.size(1);
  const std::int64_t height = features.size(2), width = features.size(3), count = rois.size(0);
  const at::Tensor map = features.detach().permute({0, 2, 3, 1}).contiguous();  // [B, H, W, C]
  const at::Tensor boxes = checked_boxes(rois, batch);
  const double* box = boxes.data_ptr<double>();
  at::Tensor out = at::zeros({count, output_size, output_size, channels}, map.options());
  const float* in = map.data_ptr<float>();
  float* result = out.data_ptr<float>();
  const std::int64_t taps = 2 * std::int64_t{sampling};
  at::parallel_for(0, count, 1, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t r = begin; r < end; ++r) {
      const double* row = box + r * 5;
      const float* image = in + static_cast<std::int64_t>(row[0]) * height * width * channels;
      const Taps x = axis_taps(row[1], row[3], width, output_size, sampling);
      const Taps y = axis_taps(row[2], row[4], height, output_size, sampling);
      for (int i = 0; i < output_size; ++i)
        for (int j = 0; j < output_size; ++j) {
          float* bin = result + ((r * output_size + i) * output_size + j) * channels;
          for (std::int64_t a = i * taps; a < (i + 1) * taps; ++a)
            for (std::int64_t e = j * taps; e < (j + 1) * taps; ++e) {
              const float w =
                  y.weight[static_cast<std::size_t>(a)] * x.weight[static_cast<std::size_t>(e)];
              if (w == 0) continue;
              const float* cell = image + (y.index[static_cast<std::size_t>(a)] * width +
                                           x.index[static_cast<std::size_t>(e)]) *
                                              channels;
              add_scaled(bin, cell, w, channels);
            }
        }
    }
  });
  return out.permute({0, 3, 1, 2}).contiguous();
}

// The gradient of roi_align_direct with respect to the map ([B, C, H, W] as `sizes`): each bin's
// gradient goes back to the cells of its taps with the taps' weights, the adjoint of the
// forward sums. The boxes of one image are done in their order by one thread, so the result
// does not depend on the number of threads.
at::Tensor roi_align_direct_backward(const at::Tensor& grad, const at::Tensor& rois,
                                     at::IntArrayRef sizes, int output_size, int sampling) {
  const std::int64_t batch = sizes[0], channels = sizes[1], height = sizes[2], width = sizes[3];
  at::Tensor map = at::zeros({batch, height, width, channels}, grad.options());  // [B, H, W, C]
  const at::Tensor bins = grad.permute({0, 2, 3, 1}).contiguous();               // [R, s, s, C]
  const at::Tensor boxes = checked_boxes(rois, batch);
  const double* box = boxes.data_ptr<double>();
  std::vector<std::vector<std::int64_t>> of_image(static_cast<std::size_t>(batch));
  for (std::int64_t r = 0; r < boxes.size(0); ++r)
    of_image[static_cast<std::size_t>(box[r * 5])].push_back(r);
  const float* in = bins.data_ptr<float>();
  float* result = map.data_ptr<float>();
  const std::int64_t taps = 2 * std::int64_t{sampling};
  at::parallel_for(0, batch, 1, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t b = begin; b < end; ++b) {
      float* image = result + b * height * width * channels;
      for (std::int64_t r : of_image[static_cast<std::size_t>(b)]) {
        const double* row = box + r * 5;
        const Taps x = axis_taps(row[1], row[3], width, output_size, sampling);
        const Taps y = axis_taps(row[2], row[4], height, output_size, sampling);
        for (int i = 0; i < output_size; ++i)
          for (int j = 0; j < output_size; ++j) {
            const float* bin = in + ((r * output_size + i) * output_size + j) * channels;
            for (std::int64_t a = i * taps; a < (i + 1) * taps; ++a)
              for (std::int64_t e = j * taps; e < (j + 1) * taps; ++e) {
                const float w =
                    y.weight[static_cast<std::size_t>(a)] * x.weight[static_cast<std::size_t>(e)];
                if (w == 0) continue;
                float* cell = image + (y.index[static_cast<std::size_t>(a)] * width +
                                       x.index[static_cast<std::size_t>(e)]) *
                                          channels;
                add_scaled(cell, bin, w, channels);
              }
          }
      }
    }
  });
  return map.permute({0, 3, 1, 2}).contiguous();
}

// roi_align_direct as an autograd function: the gradient reaches the map (not the boxes) through
// roi_align_direct_backward, in place of grid_sample's much slower backward pass on the CPU.
class RoiAlignDirect : public torch::autograd::Function<RoiAlignDirect> {
 public:
  static at::Tensor forward(torch::autograd::AutogradContext* context, const at::Tensor& features,
                            const at::Tensor& rois, std::int64_t output_size,
                            std::int64_t sampling) {
    context->save_for_backward({rois.detach()});
    context->saved_data["sizes"] = features.sizes().vec();
    context->saved_data["output_size"] = output_size;
    context->saved_data["sampling"] = sampling;
    return roi_align_direct(features, rois, static_cast<int>(output_size),
                            static_cast<int>(sampling));
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* context,
                                                 torch::autograd::variable_list grads) {
    const at::Tensor rois = context->get_saved_variables()[0];
    const std::vector<std::int64_t> sizes = context->saved_data["sizes"].toIntVector();
    at::Tensor features;
    if (grads[0].defined())
      features = roi_align_direct_backward(
          grads[0], rois, sizes, static_cast<int>(context->saved_data["output_size"].toInt()),
          static_cast<int>(context->saved_data["sampling"].toInt()));
    return {features, at::Tensor(), at::Tensor(), at::Tensor()};
  }
};

}  // namespace

at::Tensor roi_align(const at::Tensor& features, const at::Tensor& rois, int output_size,
                     int sampling) {
  if (rois.size(0) == 0 || !features.is_cpu() || features.scalar_type() != at::kFloat)
    return roi_align_sampled(features, rois, output_size, sampling);
  if (at::GradMode::is_enabled() && features.requires_grad())
    return RoiAlignDirect::apply(features, rois, output_size, sampling);
  return roi_align_direct(features, rois, output_size, sampling);
}

at::Tensor roi_align_sampled(const at::Tensor& features, const at::Tensor& rois, int output_size,
                             int sampling) {
  const std::int64_t batch = features.size(0), channels = features.size(1);
  const std::int64_t count = rois.size(0);
  if (count == 0) return at::zeros({0, channels, output_size, output_size}, features.options());
  const std::int64_t side = std::int64_t{output_size} * sampling;  // samples per box and axis

  // Each box gets a slot among its image's boxes; the grid of image b holds its boxes' sample
  // points one below the other, padded with zeros (points sampled and thrown away) to the image
  // with most boxes, so that one grid_sample call serves the batch.
  const at::Tensor image_cpu = rois.select(1, 0).detach().to(at::kCPU, at::kLong).contiguous();
  const auto* image = image_cpu.data_ptr<std::int64_t>();
  std::vector<std::int64_t> per_image(static_cast<std::size_t>(batch), 0), flat(count);
  for (std::int64_t r = 0; r < count; ++r) {
    if (image[r] < 0 || image[r] >= batch)
      throw std::out_of_range("roi_align: box " + std::to_string(r) + " names image " +
                              std::to_string(image[r]) + " of a batch of " + std::to_string(batch));
    flat[static_cast<std::size_t>(r)] = image[r];  // finished below, once the widest is known
  }
  std::vector<std::int64_t> slot(static_cast<std::size_t>(count));
  for (std::int64_t r = 0; r < count; ++r)
    slot[static_cast<std::size_t>(r)] = per_image[static_cast<std::size_t>(image[r])]++;
  const std::int64_t widest = *std::max_element(per_image.begin(), per_image.end());
  for (std::int64_t r = 0; r < count; ++r)
    flat[static_cast<std::size_t>(r)] = image[r] * widest + slot[static_cast<std::size_t>(r)];
  const at::Tensor index = at::tensor(flat, at::kLong).to(features.device());

  const at::Tensor box = rois.detach().narrow(1, 1, 4).to(features.scalar_type());
  const at::Tensor t =
      (at::arange(side, features.options()) + 0.5) / static_cast<double>(side);  // (0, 1)
  const auto along = [&](int lo, int hi) {  // [R, side] normalised sample coordinates
    const at::Tensor a = box.select(1, lo).unsqueeze(1), b = box.select(1, hi).unsqueeze(1);
    return (a + t.unsqueeze(0) * (b - a)) * 2 - 1;  // grid_sample's [-1, 1]
  };
  const at::Tensor gx = along(0, 2), gy = along(1, 3);
  const at::Tensor grid = at::stack(
      {gx.unsqueeze(1).expand({count, side, side}), gy.unsqueeze(2).expand({count, side, side})},
      3);  // [R, side (y), side (x), 2 (x, y)]
  const at::Tensor padded =
      at::zeros({batch * widest, side, side, 2}, grid.options()).index_copy_(0, index, grid);
  // interpolation 0: bilinear; padding 1: border; align_corners false.
  const at::Tensor sampled =
      at::grid_sampler(features, padded.view({batch, widest * side, side, 2}), 0, 1, false);
  const at::Tensor per_box = sampled.view({batch, channels, widest, side, side})
                                 .permute({0, 2, 1, 3, 4})
                                 .reshape({batch * widest, channels, side, side})
                                 .index_select(0, index);
  return at::avg_pool2d(per_box, {sampling, sampling}, {sampling, sampling});
}

at::Tensor all_ordered_pairs(std::int64_t n) {
  std::vector<std::int64_t> values;
  for (std::int64_t i = 0; i < n; ++i)
    for (std::int64_t j = 0; j < n; ++j)
      if (i != j) {
        values.push_back(i);
        values.push_back(j);
      }
  return at::tensor(values, at::kLong).view({-1, 2});
}

at::Tensor union_boxes(const at::Tensor& boxes, const at::Tensor& pairs) {
  const at::Tensor s = boxes.index_select(0, pairs.select(1, 0));
  const at::Tensor o = boxes.index_select(0, pairs.select(1, 1));
  return at::cat({at::min(s.narrow(1, 0, 2), o.narrow(1, 0, 2)),
                  at::max(s.narrow(1, 2, 2), o.narrow(1, 2, 2))},
                 1);
}

namespace {

// pair_masks and pair_geometry straight from the numbers, on the CPU when no gradient is asked
// for: a few hundred flops per pair, which the tensor expressions (kept for the gradient and
// other devices) spend as dozens of small operations.
bool direct_pair_path(const at::Tensor& boxes) {
  return boxes.is_cpu() &&
         (boxes.scalar_type() == at::kFloat || boxes.scalar_type() == at::kDouble) &&
         !(at::GradMode::is_enabled() && boxes.requires_grad());
}

// The pairs as int64 on the CPU, [p, 2] against boxes [n, 4], each index checked.
at::Tensor checked_pairs(const char* what, const at::Tensor& boxes, const at::Tensor& pairs) {
  if (boxes.dim() != 2 || boxes.size(1) != 4 || pairs.dim() != 2 || pairs.size(1) != 2)
    throw std::invalid_argument(std::string(what) +
                                ": boxes [n, 4] and pairs [p, 2] are needed, not " +
                                c10::str(boxes.sizes()) + " and " + c10::str(pairs.sizes()));
  const std::int64_t n = boxes.size(0);
  const at::Tensor p = pairs.to(at::kCPU, at::kLong).contiguous();
  const auto* index = p.data_ptr<std::int64_t>();
  for (std::int64_t k = 0; k < p.numel(); ++k)
    if (index[k] < 0 || index[k] >= n)
      throw std::out_of_range(std::string(what) + ": pair " + std::to_string(k / 2) +
                              " names box " + std::to_string(index[k]) + " of " +
                              std::to_string(n));
  return p;
}

// Coverage along one axis of the bins of the union's side [u0, u1] by the box's [a, b].
template <typename T>
void axis_cover(T u0, T u1, T a, T b, int bins, T* out) {
  const T width = (u1 - u0) / static_cast<T>(bins);
  for (int k = 0; k < bins; ++k) {
    const T b0 = u0 + static_cast<T>(k) * width, b1 = b0 + width;
    const T overlap = std::max(std::min(b1, b) - std::max(b0, a), T(0));
    out[k] = width > 0 ? overlap / std::max(width, T(1e-12)) : T(1);
  }
}

template <typename T>
at::Tensor pair_masks_direct(const at::Tensor& boxes, const at::Tensor& pairs, int s) {
  const at::Tensor b = boxes.contiguous();
  const at::Tensor p = checked_pairs("pair_masks", b, pairs);
  const std::int64_t count = p.size(0);
  at::Tensor out = at::empty({count, 2, s, s}, b.options());
  const T* box = b.data_ptr<T>();
  const auto* index = p.data_ptr<std::int64_t>();
  T* o = out.data_ptr<T>();
  std::vector<T> cx(static_cast<std::size_t>(s)), cy(static_cast<std::size_t>(s));
  for (std::int64_t q = 0; q < count; ++q) {
    const T* first = box + 4 * index[2 * q];
    const T* second = box + 4 * index[2 * q + 1];
    const T u[4] = {std::min(first[0], second[0]), std::min(first[1], second[1]),
                    std::max(first[2], second[2]), std::max(first[3], second[3])};
    for (const T* v : {first, second}) {
      axis_cover(u[0], u[2], v[0], v[2], s, cx.data());
      axis_cover(u[1], u[3], v[1], v[3], s, cy.data());
      for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x)
          *o++ = std::clamp(cy[static_cast<std::size_t>(y)] * cx[static_cast<std::size_t>(x)], T(0),
                            T(1));
    }
  }
  return out;
}

template <typename T>
at::Tensor pair_geometry_direct(const at::Tensor& boxes, const at::Tensor& pairs) {
  const at::Tensor b = boxes.contiguous();
  const at::Tensor p = checked_pairs("pair_geometry", b, pairs);
  const std::int64_t count = p.size(0);
  at::Tensor out = at::empty({count, kPairGeometry}, b.options());
  const T* box = b.data_ptr<T>();
  const auto* index = p.data_ptr<std::int64_t>();
  T* g = out.data_ptr<T>();
  const auto area = [](const T* v) {
    return std::max(std::max(v[2] - v[0], T(0)) * std::max(v[3] - v[1], T(0)), T(1e-6));
  };
  for (std::int64_t q = 0; q < count; ++q, g += kPairGeometry) {
    const T* s = box + 4 * index[2 * q];
    const T* o = box + 4 * index[2 * q + 1];
    for (int k = 0; k < 4; ++k) {
      g[k] = s[k];
      g[4 + k] = o[k];
      g[8 + k] = s[k] - o[k];
    }
    const T as = area(s), ao = area(o);
    const T inter = std::max(std::min(s[2], o[2]) - std::max(s[0], o[0]), T(0)) *
                    std::max(std::min(s[3], o[3]) - std::max(s[1], o[1]), T(0));
    g[12] = std::clamp(std::log(as / ao), T(-4), T(4));
    g[13] = inter / as;
    g[14] = inter / ao;
    g[15] = inter / (as + ao - inter);
  }
  return out;
}

}  // namespace

at::Tensor pair_masks(const at::Tensor& boxes, const at::Tensor& pairs, int roi_size) {
  if (direct_pair_path(boxes))
    return boxes.scalar_type() == at::kFloat ? pair_masks_direct<float>(boxes, pairs, roi_size)
                                             : pair_masks_direct<double>(boxes, pairs, roi_size);
  const at::Tensor u = union_boxes(boxes, pairs);                           // [p, 4]
  const at::Tensor k = at::arange(roi_size, boxes.options()).unsqueeze(0);  // [1, s]
  // Coverage along one axis: bins [lo_k, hi_k] of the union's side against the box's [a, b].
  const auto cover = [&](const at::Tensor& box, int lo, int hi) {
    const at::Tensor u0 = u.select(1, lo).unsqueeze(1), u1 = u.select(1, hi).unsqueeze(1);
    const at::Tensor width = (u1 - u0) / roi_size;          // [p, 1]
    const at::Tensor b0 = u0 + k * width, b1 = b0 + width;  // [p, s]
    const at::Tensor a = box.select(1, lo).unsqueeze(1), b = box.select(1, hi).unsqueeze(1);
    const at::Tensor overlap = (at::min(b1, b) - at::max(b0, a)).clamp_min(0);
    // A union of no width along the axis (two degenerate boxes) is covered by both boxes.
    return at::where(width > 0, overlap / width.clamp_min(1e-12), at::ones_like(overlap));
  };
  std::vector<at::Tensor> channels;
  for (int side = 0; side < 2; ++side) {
    const at::Tensor box = boxes.index_select(0, pairs.select(1, side));
    const at::Tensor x = cover(box, 0, 2), y = cover(box, 1, 3);  // [p, s] each
    channels.push_back(y.unsqueeze(2) * x.unsqueeze(1));          // [p, s (y), s (x)]
  }
  return at::stack(channels, 1).clamp(0, 1);  // [p, 2, s, s]
}

at::Tensor pair_geometry(const at::Tensor& boxes, const at::Tensor& pairs) {
  if (direct_pair_path(boxes))
    return boxes.scalar_type() == at::kFloat ? pair_geometry_direct<float>(boxes, pairs)
                                             : pair_geometry_direct<double>(boxes, pairs);
  const at::Tensor s = boxes.index_select(0, pairs.select(1, 0));
  const at::Tensor o = boxes.index_select(0, pairs.select(1, 1));
  const auto area = [](const at::Tensor& b) {
    return ((b.select(1, 2) - b.select(1, 0)).clamp_min(0) *
            (b.select(1, 3) - b.select(1, 1)).clamp_min(0))
        .clamp_min(1e-6);
  };
  const at::Tensor as = area(s), ao = area(o);
  const at::Tensor lo = at::max(s.narrow(1, 0, 2), o.narrow(1, 0, 2));
  const at::Tensor hi = at::min(s.narrow(1, 2, 2), o.narrow(1, 2, 2));
  const at::Tensor side = (hi - lo).clamp_min(0);
  const at::Tensor inter = side.select(1, 0) * side.select(1, 1);
  return at::cat(
      {s, o, s - o, at::log(as / ao).clamp(-4, 4).unsqueeze(1), (inter / as).unsqueeze(1),
       (inter / ao).unsqueeze(1), (inter / (as + ao - inter)).unsqueeze(1)},
      1);
}

at::Tensor relation_targets(const at::Tensor& relations, const at::Tensor& pairs) {
  const std::int64_t n = relations.size(0);
  const at::Tensor p = pairs.to(at::kLong);
  const at::Tensor flat = p.select(1, 0) * n + p.select(1, 1);
  return relations.to(at::kLong).reshape({-1}).index_select(0, flat.to(relations.device())) - 1;
}

PairFeatures op2l(const at::Tensor& features, const std::vector<at::Tensor>& boxes,
                  const std::vector<at::Tensor>& pairs, int roi_size, int sampling) {
  if (boxes.size() != pairs.size() || static_cast<std::int64_t>(boxes.size()) != features.size(0))
    throw std::invalid_argument("op2l: one box list and one pair list per image are needed");
  const auto options = features.options();
  const auto long_options = options.dtype(at::kLong);
  std::vector<at::Tensor> box_rows, union_rows, subject, object, image;
  PairFeatures out;
  std::int64_t offset = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const auto bi = static_cast<double>(b);
    const at::Tensor bx = boxes[b].detach().to(options.dtype());
    const at::Tensor p = pairs[b].to(long_options);
    const std::int64_t n = bx.size(0), count = p.size(0);
    box_rows.push_back(at::cat({at::full({n, 1}, bi, options), bx}, 1));
    out.counts.push_back(n);
    if (count > 0) {
      union_rows.push_back(at::cat({at::full({count, 1}, bi, options), union_boxes(bx, p)}, 1));
      subject.push_back(p.select(1, 0) + offset);
      object.push_back(p.select(1, 1) + offset);
      image.push_back(at::full({count}, static_cast<std::int64_t>(b), long_options));
    }
    offset += n;
  }
  std::vector<at::Tensor> rows = box_rows;
  rows.insert(rows.end(), union_rows.begin(), union_rows.end());
  const at::Tensor all = at::cat(rows);
  const at::Tensor f = roi_align(features, all, roi_size, sampling);
  out.box_features = f.narrow(0, 0, offset);
  out.union_features = f.narrow(0, offset, all.size(0) - offset);
  const auto empty = at::zeros({0}, long_options);
  out.subject = subject.empty() ? empty : at::cat(subject);
  out.object = object.empty() ? empty : at::cat(object);
  // One call for the pairs of all images: rows of the batch's boxes.
  const at::Tensor batch_boxes = all.narrow(0, 0, offset).narrow(1, 1, 4);
  const at::Tensor batch_pairs = at::stack({out.subject, out.object}, 1);
  out.union_masks = pair_masks(batch_boxes, batch_pairs, roi_size);
  out.geometry = pair_geometry(batch_boxes, batch_pairs);
  out.boxes = batch_boxes;
  out.image = image.empty() ? empty : at::cat(image);
  return out;
}

at::Tensor unordered_pair_scores(const at::Tensor& logits, std::int64_t n) {
  std::vector<std::int64_t> ab, ba;
  for (std::int64_t a = 0; a < n; ++a)
    for (std::int64_t b = a + 1; b < n; ++b) {
      ab.push_back(a * (n - 1) + (b - 1));
      ba.push_back(b * (n - 1) + a);
    }
  if (ab.empty()) return at::zeros({0, 3}, logits.options());
  const at::Tensor probs = at::softmax(logits, 1);
  const auto device = logits.device();
  const at::Tensor forward = probs.index_select(0, at::tensor(ab, at::kLong).to(device));
  const at::Tensor swapped = probs.index_select(0, at::tensor(ba, at::kLong).to(device))
                                 .index_select(1, at::tensor({1, 0, 2}, at::kLong).to(device));
  return (forward + swapped) / 2;
}

namespace {

torch::nn::Sequential branch(int in, int out, bool norm) {
  namespace nn = torch::nn;
  nn::Sequential s;
  for (int k = 0; k < 2; ++k) {
    s->push_back(nn::Conv2d(nn::Conv2dOptions(k == 0 ? in : out, out, 3).padding(1).bias(!norm)));
    if (norm) s->push_back(nn::GroupNorm(nn::GroupNormOptions(std::min(8, out), out)));
    s->push_back(nn::ReLU(nn::ReLUOptions(true)));
  }
  return s;
}

// The relation head's first fully connected layer on [subject, object, union, geometry] of each
// pair, applied block by block: the union and geometry blocks per pair, the subject and object
// blocks once per box, their rows picked per pair. As an autograd function, so that the weight's
// gradient is made in one matrix, block by block, instead of one zero-padded full-size matrix per
// block (slicing the weight costs four of them and their sum, a tenth of a training step's
// backward pass).
class FirstLayer : public torch::autograd::Function<FirstLayer> {
 public:
  // u [P, K], s and o [n, K], g [P, G] (G may be 0), subject and object [P] box rows, weight
  // [F, 3 K + G], bias [F]. Returns [P, F].
  static at::Tensor forward(torch::autograd::AutogradContext* context, const at::Tensor& u,
                            const at::Tensor& s, const at::Tensor& o, const at::Tensor& g,
                            const at::Tensor& subject, const at::Tensor& object,
                            const at::Tensor& weight, const at::Tensor& bias) {
    context->save_for_backward({u, s, o, g, subject, object, weight});
    const std::int64_t k = s.size(1), geometry = g.size(1);
    at::Tensor x = at::addmm(bias, u, weight.narrow(1, 2 * k, k).t());
    x.add_(at::mm(s, weight.narrow(1, 0, k).t()).index_select(0, subject));
    x.add_(at::mm(o, weight.narrow(1, k, k).t()).index_select(0, object));
    if (geometry > 0) x.addmm_(g, weight.narrow(1, 3 * k, geometry).t());
    return x;
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* context,
                                                 torch::autograd::variable_list grads) {
    const auto saved = context->get_saved_variables();
    const at::Tensor &u = saved[0], &s = saved[1], &o = saved[2], &g = saved[3];
    const at::Tensor &subject = saved[4], &object = saved[5], &weight = saved[6];
    const at::Tensor gx = grads[0].contiguous();
    const std::int64_t k = s.size(1), geometry = g.size(1), units = weight.size(0);
    // Each box's gradient: the sum over the pairs it is the subject (object) of.
    const at::Tensor gs = at::zeros({s.size(0), units}, gx.options()).index_add_(0, subject, gx);
    const at::Tensor go = at::zeros({o.size(0), units}, gx.options()).index_add_(0, object, gx);
    at::Tensor gw = at::empty_like(weight);
    gw.narrow(1, 0, k).copy_(at::mm(gs.t(), s));
    gw.narrow(1, k, k).copy_(at::mm(go.t(), o));
    gw.narrow(1, 2 * k, k).copy_(at::mm(gx.t(), u));
    at::Tensor gg;
    if (geometry > 0) {
      gw.narrow(1, 3 * k, geometry).copy_(at::mm(gx.t(), g));
      gg = at::mm(gx, weight.narrow(1, 3 * k, geometry));
    } else {
      gg = at::zeros_like(g);
    }
    return {at::mm(gx, weight.narrow(1, 2 * k, k)),
            at::mm(gs, weight.narrow(1, 0, k)),
            at::mm(go, weight.narrow(1, k, k)),
            gg,
            at::Tensor(),
            at::Tensor(),
            gw,
            gx.sum(0)};
  }
};

}  // namespace

RelationContextImpl::RelationContextImpl(int in_channels, int roi_size, int layers) {
  namespace nn = torch::nn;
  appearance_ = register_module(
      "appearance", nn::Linear(std::int64_t{in_channels} * roi_size * roi_size, kUnits));
  place_ = register_module("place", nn::Linear(6, kUnits));
  layers_ = register_module("layers", nn::ModuleList());
  for (int k = 0; k < layers; ++k)
    layers_->push_back(
        nn::TransformerEncoderLayer(nn::TransformerEncoderLayerOptions(kUnits, kHeads)
                                        .dim_feedforward(kFeedForward)
                                        .dropout(0)));
}

at::Tensor RelationContextImpl::forward(const at::Tensor& box_features, const at::Tensor& boxes,
                                        const std::vector<std::int64_t>& counts) {
  const at::Tensor size = boxes.narrow(1, 2, 2) - boxes.narrow(1, 0, 2);
  at::Tensor x = appearance_->forward(box_features.flatten(1)) +
                 place_->forward(at::cat({boxes, size}, 1).to(box_features.dtype()));
  std::vector<at::Tensor> images;
  std::int64_t offset = 0;
  for (const std::int64_t n : counts) {
    if (n == 0) continue;
    at::Tensor t = x.narrow(0, offset, n).unsqueeze(1);  // [n, 1, kUnits]: sequence first
    for (const auto& layer : *layers_)
      t = layer->as<torch::nn::TransformerEncoderLayerImpl>()->forward(t);
    images.push_back(t.squeeze(1));
    offset += n;
  }
  return images.empty() ? x : at::cat(images);
}

RelationHeadImpl::RelationHeadImpl(int in_channels, int branch_channels, int fc, int roi_size,
                                   bool norm, bool masks, bool geometry, int context)
    : masks_(masks), geometry_(geometry) {
  namespace nn = torch::nn;
  subject_ = register_module("subject", branch(in_channels, branch_channels, norm));
  object_ = register_module("object", branch(in_channels, branch_channels, norm));
  union_ = register_module("union", branch(in_channels + (masks ? 2 : 0), branch_channels, norm));
  if (geometry)
    geometry_net_ = register_module(
        "geometry",
        nn::Sequential(nn::Linear(kPairGeometry, kGeometryUnits), nn::ReLU(nn::ReLUOptions(true))));
  const std::int64_t flat =
      std::int64_t{3} * branch_channels * roi_size * roi_size + (geometry ? kGeometryUnits : 0);
  fc_ = register_module(
      "fc", nn::Sequential(nn::Linear(flat, fc), nn::ReLU(nn::ReLUOptions(true)),
                           nn::Linear(fc, fc), nn::ReLU(nn::ReLUOptions(true)), nn::Linear(fc, 3)));
  if (context > 0) {
    context_ = register_module("context", RelationContext(in_channels, roi_size, context));
    const auto into_first = [&] {
      return nn::Linear(nn::LinearOptions(RelationContextImpl::kUnits, fc).bias(false));
    };
    context_subject_ = register_module("context_subject", into_first());
    context_object_ = register_module("context_object", into_first());
  }
}

std::pair<at::Tensor, at::Tensor> RelationHeadImpl::box_branches(const at::Tensor& boxes) {
  // The two branches run as one: the first convolution's filters stacked, the second as two
  // groups, each group normalisation over both with twice the groups (a group never spans the
  // two) and their gains stacked. The same layers and weights, half the calls.
  namespace nn = torch::nn;
  const auto stacked = [](const at::Tensor& a, const at::Tensor& b) {
    return a.defined() ? at::cat({a, b}) : at::Tensor();
  };
  at::Tensor x = boxes;
  std::int64_t groups = 1;
  for (std::size_t k = 0; k < subject_->size(); ++k) {
    if (const auto* s = subject_->ptr(k)->as<nn::Conv2dImpl>()) {
      const auto* o = object_->ptr(k)->as<nn::Conv2dImpl>();
      // 3 x 3, padding 1, as branch() makes them.
      x = at::conv2d(x, at::cat({s->weight, o->weight}), stacked(s->bias, o->bias), 1, 1, 1,
                     groups);
      groups = 2;
    } else if (const auto* s = subject_->ptr(k)->as<nn::GroupNormImpl>()) {
      const auto* o = object_->ptr(k)->as<nn::GroupNormImpl>();
      x = at::group_norm(x, 2 * s->options.num_groups(), stacked(s->weight, o->weight),
                         stacked(s->bias, o->bias), s->options.eps());
    } else {
      x = at::relu(x);
    }
  }
  const std::int64_t c = x.size(1) / 2;
  return {x.narrow(1, 0, c), x.narrow(1, c, c)};
}

at::Tensor RelationHeadImpl::forward(const PairFeatures& pairs) {
  if (pairs.pairs() == 0) return at::zeros({0, 3}, pairs.box_features.options());
  // The first fully connected layer acts on [subject, object, union, geometry] flattened, so it
  // is the sum of its column blocks applied to each part: the subject and object blocks are
  // applied once per box and then picked per pair, not once per pair (n against n (n - 1)).
  const auto [subject, object] = box_branches(pairs.box_features);
  const at::Tensor s = subject.flatten(1), o = object.flatten(1);  // [n, K]
  const at::Tensor u = union_
                           ->forward(masks_ ? at::cat({pairs.union_features, pairs.union_masks}, 1)
                                            : pairs.union_features)
                           .flatten(1);  // [P, K]
  const auto first = fc_->ptr<torch::nn::LinearImpl>(0);
  const at::Tensor g =
      geometry_ ? geometry_net_->forward(pairs.geometry) : at::zeros({u.size(0), 0}, u.options());
  at::Tensor x = FirstLayer::apply(u, s.contiguous(), o.contiguous(), g, pairs.subject,
                                   pairs.object, first->weight, first->bias);
  if (context_) {  // as the subject and object blocks: once per box, picked per pair
    const at::Tensor t = context_->forward(pairs.box_features, pairs.boxes, pairs.counts);
    x = x + context_subject_->forward(t).index_select(0, pairs.subject) +
        context_object_->forward(t).index_select(0, pairs.object);
  }
  for (auto layer = fc_->begin() + 1; layer != fc_->end(); ++layer) x = layer->forward(x);
  return x;
}

ClassHeadImpl::ClassHeadImpl(int in_channels, int roi_size, int num_classes, int convs) {
  namespace nn = torch::nn;
  nn::Sequential layers;
  int channels = in_channels;
  for (int k = 0; k < convs; ++k) {
    layers->push_back(nn::Conv2d(nn::Conv2dOptions(channels, kChannels, 3).padding(1).bias(false)));
    layers->push_back(nn::GroupNorm(nn::GroupNormOptions(8, kChannels)));
    layers->push_back(nn::ReLU(nn::ReLUOptions(true)));
    channels = kChannels;
  }
  const std::int64_t flat = std::int64_t{channels} * roi_size * roi_size;
  layers->push_back(nn::Flatten());
  layers->push_back(nn::Linear(flat, kUnits));
  layers->push_back(nn::ReLU(nn::ReLUOptions(true)));
  layers->push_back(nn::Linear(kUnits, kUnits));
  layers->push_back(nn::ReLU(nn::ReLUOptions(true)));
  layers->push_back(nn::Linear(kUnits, num_classes + 1));
  fc_ = register_module("fc", layers);
}

at::Tensor ClassHeadImpl::forward(const at::Tensor& box_features) {
  return fc_->forward(box_features);
}

}  // namespace vmrn

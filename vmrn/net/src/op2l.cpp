// ROI align, the Object Pairing Pooling Layer and the relation head: the relation side of VMRN,
// in one translation unit (libtorch is slow to compile).
#include <algorithm>
#include <stdexcept>
#include <string>

#include <torch/torch.h>

#include "vmrn/op2l.hpp"
#include "vmrn/relation_head.hpp"
#include "vmrn/roi_align.hpp"

namespace vmrn {

at::Tensor roi_align(const at::Tensor& features, const at::Tensor& rois, int output_size,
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

at::Tensor pair_masks(const at::Tensor& boxes, const at::Tensor& pairs, int roi_size) {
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
  std::int64_t offset = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const auto bi = static_cast<double>(b);
    const at::Tensor bx = boxes[b].detach().to(options.dtype());
    const at::Tensor p = pairs[b].to(long_options);
    const std::int64_t n = bx.size(0), count = p.size(0);
    box_rows.push_back(at::cat({at::full({n, 1}, bi, options), bx}, 1));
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
  PairFeatures out;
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

}  // namespace

RelationHeadImpl::RelationHeadImpl(int in_channels, int branch_channels, int fc, int roi_size,
                                   bool norm, bool masks, bool geometry)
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
}

at::Tensor RelationHeadImpl::forward(const PairFeatures& pairs) {
  if (pairs.pairs() == 0) return at::zeros({0, 3}, pairs.box_features.options());
  const at::Tensor s = subject_->forward(pairs.box_features).index_select(0, pairs.subject);
  const at::Tensor o = object_->forward(pairs.box_features).index_select(0, pairs.object);
  const at::Tensor u = union_->forward(
      masks_ ? at::cat({pairs.union_features, pairs.union_masks}, 1) : pairs.union_features);
  at::Tensor joint = at::cat({s, o, u}, 1).flatten(1);
  if (geometry_) joint = at::cat({joint, geometry_net_->forward(pairs.geometry)}, 1);
  return fc_->forward(joint);
}

}  // namespace vmrn

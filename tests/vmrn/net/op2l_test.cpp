// ROI align against a direct bilinear computation, OP2L's pairs, union boxes and features, and
// the averaging of the two directions of a pair.
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <ATen/Parallel.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "vmrn/net/op2l.hpp"
#include "vmrn/net/relation_head.hpp"
#include "vmrn/net/roi_align.hpp"

namespace vmrn {
namespace {

// Bilinear interpolation of an H x W map at (y, x) in cell-centre units, the coordinate clamped
// to the map.
double bilinear(const at::Tensor& map, double y, double x) {
  const auto h = map.size(0), w = map.size(1);
  y = std::clamp(y, 0.0, static_cast<double>(h - 1));
  x = std::clamp(x, 0.0, static_cast<double>(w - 1));
  const auto y0 = static_cast<std::int64_t>(std::floor(y));
  const auto x0 = static_cast<std::int64_t>(std::floor(x));
  const auto y1 = std::min(y0 + 1, h - 1), x1 = std::min(x0 + 1, w - 1);
  const double ly = y - static_cast<double>(y0), lx = x - static_cast<double>(x0);
  const auto at = [&](std::int64_t r, std::int64_t c) { return map[r][c].item<double>(); };
  return (1 - ly) * (1 - lx) * at(y0, x0) + (1 - ly) * lx * at(y0, x1) +
         ly * (1 - lx) * at(y1, x0) + ly * lx * at(y1, x1);
}

// The ways of computing it: directly on the CPU, without and with a gradient to the features
// (an autograd function), and from grid_sample (roi_align_sampled, the path of other devices).
enum class RoiPath { kDirect, kDirectWithGradient, kGridSample };

at::Tensor roi_align_by(RoiPath path, const at::Tensor& features, const at::Tensor& rois,
                        int output_size, int sampling) {
  if (path == RoiPath::kGridSample)
    return roi_align_sampled(
        features.requires_grad() ? features : features.clone().requires_grad_(), rois, output_size,
        sampling);
  return roi_align(path == RoiPath::kDirect ? features.detach() : features, rois, output_size,
                   sampling);
}

class RoiAlignPaths : public ::testing::TestWithParam<RoiPath> {};

TEST_P(RoiAlignPaths, MatchesADirectBilinearComputation) {
  torch::manual_seed(7);
  const int out = 7, s = 2;
  const at::Tensor features =
      torch::randn({2, 3, 9, 11}).requires_grad_(GetParam() != RoiPath::kDirect);
  // (image, x0, y0, x1, y1): inside, a thin one, one reaching past the borders, a tiny one.
  const at::Tensor rois = torch::tensor({0.0f, 0.1f,  0.2f,  0.7f,  0.9f,   //
                                         1.0f, 0.3f,  0.05f, 0.35f, 0.95f,  //
                                         1.0f, -0.1f, 0.6f,  1.05f, 1.2f,   //
                                         0.0f, 0.5f,  0.5f,  0.52f, 0.51f})
                              .view({4, 5});
  const at::Tensor got = roi_align_by(GetParam(), features, rois, out, s);
  ASSERT_EQ(got.sizes(), (std::vector<std::int64_t>{4, 3, out, out}));
  EXPECT_EQ(got.requires_grad(), GetParam() != RoiPath::kDirect);
  const double h = 9, w = 11;
  for (std::int64_t r = 0; r < rois.size(0); ++r) {
    const auto b = rois[r][0].item<std::int64_t>();
    const double x0 = rois[r][1].item<double>(), y0 = rois[r][2].item<double>();
    const double bw = (rois[r][3].item<double>() - x0) / out;
    const double bh = (rois[r][4].item<double>() - y0) / out;
    for (std::int64_t c = 0; c < 3; ++c)
      for (int i = 0; i < out; ++i)
        for (int j = 0; j < out; ++j) {
          double sum = 0;
          for (int sy = 0; sy < s; ++sy)
            for (int sx = 0; sx < s; ++sx) {
              const double y = (y0 + (i + (sy + 0.5) / s) * bh) * h - 0.5;
              const double x = (x0 + (j + (sx + 0.5) / s) * bw) * w - 0.5;
              sum += bilinear(features[b][c], y, x);
            }
          EXPECT_NEAR(got[r][c][i][j].item<double>(), sum / (s * s), 1e-5)
              << "roi " << r << " channel " << c << " bin " << i << "," << j;
        }
  }
}

INSTANTIATE_TEST_SUITE_P(RoiAlign, RoiAlignPaths,
                         ::testing::Values(RoiPath::kDirect, RoiPath::kDirectWithGradient,
                                           RoiPath::kGridSample),
                         [](const auto& info) {
                           return info.param == RoiPath::kDirect ? "Direct"
                                  : info.param == RoiPath::kDirectWithGradient
                                      ? "DirectWithGradient"
                                      : "GridSample";
                         });

// The paths agree on many boxes over a batch, tiny, huge and outside ones included, at any
// sampling, in their values and in the gradients they send back to the map; each refuses a box
// naming no image of the batch.
TEST(RoiAlign, TheDirectPathAgreesWithTheGridSamplePath) {
  torch::manual_seed(11);
  const at::Tensor features = torch::randn({3, 16, 13, 17});
  const at::Tensor corners = torch::rand({60, 4}) * 1.4 - 0.2;
  const at::Tensor rois = torch::cat({torch::randint(0, 3, {60, 1}).to(torch::kFloat),
                                      at::min(corners.narrow(1, 0, 2), corners.narrow(1, 2, 2)),
                                      at::max(corners.narrow(1, 0, 2), corners.narrow(1, 2, 2))},
                                     1);
  const at::Tensor weights = torch::randn({60, 16, 7, 7});
  for (int sampling : {1, 2, 3}) {
    SCOPED_TRACE(sampling);
    const at::Tensor direct = roi_align(features, rois, 7, sampling);
    const at::Tensor a = features.clone().requires_grad_(true);
    const at::Tensor b = features.clone().requires_grad_(true);
    const at::Tensor with_gradient = roi_align(a, rois, 7, sampling);
    const at::Tensor grid = roi_align_sampled(b, rois, 7, sampling);
    ASSERT_EQ(direct.sizes(), grid.sizes());
    EXPECT_FALSE(direct.requires_grad());
    EXPECT_TRUE(with_gradient.requires_grad());
    EXPECT_TRUE(grid.requires_grad());
    EXPECT_LT((direct - grid.detach()).abs().max().item<double>(), 1e-5);
    EXPECT_TRUE(torch::equal(direct, with_gradient.detach()));
    (with_gradient * weights).sum().backward();
    (grid * weights).sum().backward();
    EXPECT_GT(b.grad().abs().max().item<double>(), 1.0);
    EXPECT_LT((a.grad() - b.grad()).abs().max().item<double>(), 1e-4);
  }
  // A box with NaN corners (a diverged network's) reads inside the map, and its gradient lands
  // there too.
  const at::Tensor nan = torch::tensor({1.0f, NAN, 0.1f, 0.5f, NAN}).view({1, 5});
  EXPECT_TRUE(torch::isfinite(roi_align(features, nan, 7, 2)).all().item<bool>());
  const at::Tensor f = features.clone().requires_grad_(true);
  roi_align(f, nan, 7, 2).sum().backward();
  EXPECT_TRUE(torch::isfinite(f.grad()).all().item<bool>());
  EXPECT_NEAR(f.grad()[1].sum().item<double>(), 16 * 49, 1e-3);
  const at::Tensor stray = torch::tensor({3.0f, 0.1f, 0.1f, 0.5f, 0.5f}).view({1, 5});
  for (RoiPath path : {RoiPath::kDirect, RoiPath::kDirectWithGradient, RoiPath::kGridSample}) {
    try {
      roi_align_by(path, features.clone().requires_grad_(path != RoiPath::kDirect), stray, 7, 2);
      ADD_FAILURE() << "a box of image 3 was accepted";
    } catch (const std::out_of_range& e) {
      EXPECT_STREQ(e.what(), "roi_align: box 0 names image 3 of a batch of 3");
    }
  }
}

// The backward pass of the direct path gives the same gradient whatever the number of threads
// (each image's boxes are added by one thread, in order).
TEST(RoiAlign, TheDirectGradientDoesNotDependOnTheThreads) {
  torch::manual_seed(5);
  const at::Tensor features = torch::randn({4, 8, 12, 12});
  const at::Tensor rois = torch::cat({torch::randint(0, 4, {40, 1}).to(torch::kFloat),
                                      torch::rand({40, 2}) * 0.5, torch::rand({40, 2}) * 0.5 + 0.5},
                                     1);
  const at::Tensor weights = torch::randn({40, 8, 7, 7});
  const int threads = at::get_num_threads();
  std::vector<at::Tensor> grads;
  for (int t : {1, 2, 3}) {
    at::set_num_threads(t);
    const at::Tensor f = features.clone().requires_grad_(true);
    (roi_align(f, rois, 7, 2) * weights).sum().backward();
    grads.push_back(f.grad());
  }
  at::set_num_threads(threads);
  EXPECT_TRUE(torch::equal(grads[0], grads[1]));
  EXPECT_TRUE(torch::equal(grads[0], grads[2]));
}

class RoiAlignGradients : public ::testing::TestWithParam<RoiPath> {};

TEST_P(RoiAlignGradients, ReachTheFeatures) {
  torch::manual_seed(2);
  const at::Tensor features = torch::randn({2, 4, 10, 10}, torch::requires_grad());
  const at::Tensor rois =
      torch::tensor({1.0f, 0.0f, 0.0f, 0.3f, 0.3f, 1.0f, 0.5f, 0.5f, 0.9f, 0.8f}).view({2, 5});
  roi_align_by(GetParam(), features, rois, 7, 2).sum().backward();
  const at::Tensor g = features.grad();
  ASSERT_TRUE(g.defined());
  // Each output is a weighted mean of cells (weights summing to 1): the gradient of the sum
  // over 2 boxes, 4 channels and 49 bins adds up to 4 * 2 * 49 over image 1.
  EXPECT_NEAR(g[1].sum().item<double>(), 4 * 2 * 49, 1e-3);
  EXPECT_EQ(g[0].abs().sum().item<double>(), 0.0);  // no box on image 0
  // Cells far from both boxes get nothing.
  EXPECT_EQ(g[1][0][9][0].item<double>(), 0.0);
  EXPECT_GT(g[1][0][0][0].item<double>(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(RoiAlign, RoiAlignGradients,
                         ::testing::Values(RoiPath::kDirectWithGradient, RoiPath::kGridSample),
                         [](const auto& info) {
                           return info.param == RoiPath::kGridSample ? "GridSample"
                                                                     : "DirectWithGradient";
                         });

TEST(Op2l, AllOrderedPairsInSubjectMajorOrder) {
  const at::Tensor p = all_ordered_pairs(3);
  const std::vector<std::int64_t> expected{0, 1, 0, 2, 1, 0, 1, 2, 2, 0, 2, 1};
  ASSERT_EQ(p.sizes(), (std::vector<std::int64_t>{6, 2}));
  EXPECT_TRUE(torch::equal(p.reshape({-1}), torch::tensor(expected, torch::kLong)));
  for (std::int64_t n : {0, 1, 2, 5}) {
    const at::Tensor q = all_ordered_pairs(n);
    EXPECT_EQ(q.size(0), n * (n - 1));
    for (std::int64_t r = 0; r < q.size(0); ++r) {
      const auto i = q[r][0].item<std::int64_t>(), j = q[r][1].item<std::int64_t>();
      EXPECT_EQ(r, i * (n - 1) + (j < i ? j : j - 1));  // the documented row formula
    }
  }
}

TEST(Op2l, UnionBoxesAndTargets) {
  const at::Tensor boxes =
      torch::tensor({0.1f, 0.2f, 0.3f, 0.4f, 0.25f, 0.1f, 0.6f, 0.35f, 0.7f, 0.7f, 0.8f, 0.9f})
          .view({3, 4});
  const at::Tensor u = union_boxes(boxes, all_ordered_pairs(3));
  EXPECT_TRUE(torch::allclose(u[0], torch::tensor({0.1f, 0.1f, 0.6f, 0.4f})));  // (0, 1)
  EXPECT_TRUE(torch::allclose(u[4], torch::tensor({0.1f, 0.2f, 0.8f, 0.9f})));  // (2, 0)
  EXPECT_TRUE(torch::allclose(u[2], u[0]));                                     // (1, 0)
  // Object 1 lies on object 0: (0, 1) parent, (1, 0) child; object 2 apart.
  const at::Tensor relations = torch::tensor({0, 1, 3, 2, 0, 3, 3, 3, 0}).view({3, 3});
  const at::Tensor t = relation_targets(relations, all_ordered_pairs(3));
  EXPECT_TRUE(torch::equal(t, torch::tensor({0, 2, 1, 2, 2, 2}, torch::kLong)));
}

// The masks and the geometry have two paths: straight from the numbers (CPU, no gradient) and
// tensor expressions (a gradient asked for, or another device). Each test runs on both.
class PairPaths : public ::testing::TestWithParam<bool> {};

TEST_P(PairPaths, PairMasksHoldTheCoverageOfEachBin) {
  // Two boxes side by side in a union of 1 x 1, bins of 0.5: box 0 covers 0.6 of the left bins
  // along x (0.3 of 0.5) and all along y; box 1 0.6 of the left bins and all of the right ones.
  const at::Tensor boxes = torch::tensor({0.0, 0.0, 0.3, 1.0, 0.2, 0.0, 1.0, 1.0})
                               .view({2, 4})
                               .requires_grad_(GetParam());
  const at::Tensor m = pair_masks(boxes, all_ordered_pairs(2), 2);
  EXPECT_EQ(m.requires_grad(), GetParam());
  ASSERT_EQ(m.sizes(), (std::vector<std::int64_t>{2, 2, 2, 2}));
  const at::Tensor first = torch::tensor({0.6, 0.0, 0.6, 0.0}).view({2, 2});
  const at::Tensor second = torch::tensor({0.6, 1.0, 0.6, 1.0}).view({2, 2});
  EXPECT_TRUE(torch::allclose(m[0][0], first));  // pair (0, 1): subject 0
  EXPECT_TRUE(torch::allclose(m[0][1], second));
  EXPECT_TRUE(torch::allclose(m[1][0], second));  // pair (1, 0): channels swapped
  EXPECT_TRUE(torch::allclose(m[1][1], first));
  // A degenerate union (two equal points) is covered by both.
  const at::Tensor point = torch::tensor({0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5})
                               .view({2, 4})
                               .requires_grad_(GetParam());
  EXPECT_TRUE(torch::equal(pair_masks(point, all_ordered_pairs(2), 3),
                           torch::ones({2, 2, 3, 3}, torch::kDouble)));
}

TEST_P(PairPaths, PairGeometryDescribesTheTwoBoxes) {
  // Box 0 of area 0.06, box 1 of area 0.02; they meet in [0.3, 0.4] x [0.2, 0.3] (area 0.01).
  const at::Tensor boxes = torch::tensor({0.1, 0.1, 0.4, 0.3, 0.3, 0.2, 0.5, 0.3})
                               .view({2, 4})
                               .requires_grad_(GetParam());
  const at::Tensor g = pair_geometry(boxes, all_ordered_pairs(2));
  EXPECT_EQ(g.requires_grad(), GetParam());
  ASSERT_EQ(g.sizes(), (std::vector<std::int64_t>{2, kPairGeometry}));
  const double a0 = 0.3 * 0.2, a1 = 0.2 * 0.1, inter = 0.1 * 0.1;
  const at::Tensor expected =
      torch::tensor({0.1, 0.1, 0.4, 0.3, 0.3, 0.2, 0.5, 0.3, -0.2, -0.1, -0.1, 0.0,
                     std::log(a0 / a1), inter / a0, inter / a1, inter / (a0 + a1 - inter)});
  EXPECT_TRUE(torch::allclose(g[0], expected));
  EXPECT_NEAR(g[1][12].item<double>(), std::log(a1 / a0), 1e-6);  // (1, 0): the other way
  EXPECT_NEAR(g[1][13].item<double>(), inter / a1, 1e-6);
  // A box of no area: its area counts as 1e-6 and the log ratio stops at 4.
  const at::Tensor flat = torch::tensor({0.2, 0.2, 0.2, 0.6, 0.0, 0.0, 1.0, 1.0})
                              .view({2, 4})
                              .requires_grad_(GetParam());
  const at::Tensor h = pair_geometry(flat, all_ordered_pairs(2));
  EXPECT_DOUBLE_EQ(h[0][12].item<double>(), -4.0);
  EXPECT_DOUBLE_EQ(h[1][12].item<double>(), 4.0);
  EXPECT_DOUBLE_EQ(h[0][14].item<double>(), 0.0);
}

// Against a direct count: the share of a fine grid of points in each bin that lies in the box.
TEST_P(PairPaths, PairMasksMatchADirectCount) {
  torch::manual_seed(8);
  const int n = 5, s = 7, fine = 60;  // 60 x 60 points per bin
  const at::Tensor corners = torch::rand({n, 2, 2}, torch::kDouble);
  const at::Tensor boxes =
      torch::cat({std::get<0>(corners.min(1)), std::get<0>(corners.max(1))}, 1)  // [n, 4]
          .requires_grad_(GetParam());
  const at::Tensor pairs = all_ordered_pairs(n);
  const at::Tensor m = pair_masks(boxes, pairs, s);
  const at::Tensor u = union_boxes(boxes, pairs);
  for (std::int64_t q = 0; q < pairs.size(0); q += 3) {
    const double ux = u[q][0].item<double>(), uy = u[q][1].item<double>();
    const double w = (u[q][2].item<double>() - ux) / s, h = (u[q][3].item<double>() - uy) / s;
    for (int side = 0; side < 2; ++side) {
      const at::Tensor b = boxes[pairs[q][side].item<std::int64_t>()];
      const double x0 = b[0].item<double>(), y0 = b[1].item<double>();
      const double x1 = b[2].item<double>(), y1 = b[3].item<double>();
      for (int by = 0; by < s; ++by)
        for (int bx = 0; bx < s; ++bx) {
          int inside = 0;
          for (int i = 0; i < fine; ++i)
            for (int j = 0; j < fine; ++j) {
              const double y = uy + (by + (i + 0.5) / fine) * h;
              const double x = ux + (bx + (j + 0.5) / fine) * w;
              inside += x >= x0 && x <= x1 && y >= y0 && y <= y1;
            }
          EXPECT_NEAR(m[q][side][by][bx].item<double>(), inside / double(fine * fine), 2.0 / fine)
              << "pair " << q << " side " << side << " bin " << by << "," << bx;
        }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Op2l, PairPaths, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Tensor" : "Direct"; });

TEST(Op2l, TheDirectPairPathsAgreeWithTheTensorPaths) {
  torch::manual_seed(12);
  const int n = 7;
  const at::Tensor corners = torch::rand({n, 2, 2}) * 1.4 - 0.2;  // some past the image
  at::Tensor boxes = torch::cat({std::get<0>(corners.min(1)), std::get<0>(corners.max(1))}, 1);
  boxes[3] = torch::tensor({0.4f, 0.4f, 0.4f, 0.4f});  // a point
  boxes[4] = torch::tensor({0.1f, 0.5f, 0.9f, 0.5f});  // a line
  boxes[5] = boxes[6].clone();                         // the same box twice
  const at::Tensor pairs = all_ordered_pairs(n);
  const at::Tensor with_grad = boxes.clone().requires_grad_(true);
  const at::Tensor masks = pair_masks(boxes, pairs, 7), geometry = pair_geometry(boxes, pairs);
  EXPECT_FALSE(masks.requires_grad());
  EXPECT_EQ(masks.scalar_type(), at::kFloat);
  EXPECT_LT((masks - pair_masks(with_grad, pairs, 7)).abs().max().item<float>(), 1e-6);
  EXPECT_LT((geometry - pair_geometry(with_grad, pairs)).abs().max().item<float>(), 1e-5);
  // No pairs: empty results of the right shapes.
  const at::Tensor none = torch::zeros({0, 2}, torch::kLong);
  EXPECT_EQ(pair_masks(boxes, none, 7).sizes(), (std::vector<std::int64_t>{0, 2, 7, 7}));
  EXPECT_EQ(pair_geometry(boxes, none).sizes(), (std::vector<std::int64_t>{0, kPairGeometry}));
  // Boxes or pairs of another shape are refused.
  EXPECT_THROW(
      {
        try {
          pair_masks(boxes.narrow(1, 0, 3), pairs, 7);
        } catch (const std::invalid_argument& e) {
          EXPECT_EQ(std::string(e.what()),
                    "pair_masks: boxes [n, 4] and pairs [p, 2] are needed, not [7, 3] and [42, 2]");
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_THROW(pair_geometry(boxes, pairs.view({-1})), std::invalid_argument);
  // A pair naming a box that is not there is refused, not read.
  const at::Tensor stray = torch::tensor({0, 1, 2, 9}, torch::kLong).view({2, 2});
  for (const auto& [what, call] : std::vector<std::pair<std::string, std::function<void()>>>{
           {"pair_masks", [&] { pair_masks(boxes, stray, 7); }},
           {"pair_geometry", [&] { pair_geometry(boxes, stray); }}}) {
    try {
      call();
      ADD_FAILURE() << what << " took a stray index";
    } catch (const std::out_of_range& e) {
      EXPECT_EQ(std::string(e.what()), what + ": pair 1 names box 9 of 7");
    }
  }
}

// Without masks or geometry the head cannot tell (i, j) from (j, i): on a constant map both
// boxes pool the same features, and so do the two orders of the pair. Either breaks that
// symmetry.
TEST(Op2l, MasksTellTheTwoOrdersOfAPairApart) {
  torch::manual_seed(9);
  const at::Tensor features = torch::ones({1, 4, 10, 10});
  const std::vector<at::Tensor> boxes{
      torch::tensor({0.1f, 0.1f, 0.5f, 0.5f, 0.3f, 0.3f, 0.9f, 0.8f}).view({2, 4})};
  const PairFeatures f = op2l(features, boxes, {all_ordered_pairs(2)});
  ASSERT_EQ(f.union_masks.sizes(), (std::vector<std::int64_t>{2, 2, 7, 7}));
  EXPECT_TRUE(torch::equal(f.union_masks, pair_masks(boxes[0], all_ordered_pairs(2), 7)));
  for (const auto& [masks, geometry] : {std::pair{false, false}, {true, false}, {false, true}}) {
    RelationHead head(4, 4, 16, 7, true, masks, geometry);
    const at::Tensor logits = head->forward(f);
    EXPECT_EQ(torch::allclose(logits[0], logits[1], 1e-6, 1e-6), !masks && !geometry)
        << masks << geometry;
  }
}

TEST(Op2l, OnePassForTheBatchWithBoxAndUnionFeatures) {
  torch::manual_seed(4);
  const at::Tensor features = torch::randn({2, 5, 12, 12});
  const std::vector<at::Tensor> boxes{
      torch::tensor({0.1f, 0.1f, 0.4f, 0.5f, 0.5f, 0.2f, 0.9f, 0.6f, 0.2f, 0.6f, 0.5f, 0.9f})
          .view({3, 4}),
      torch::tensor({0.0f, 0.0f, 0.5f, 0.5f, 0.4f, 0.4f, 1.0f, 1.0f}).view({2, 4})};
  const std::vector<at::Tensor> pairs{all_ordered_pairs(3), all_ordered_pairs(2)};
  const PairFeatures f = op2l(features, boxes, pairs, 7, 2);
  EXPECT_EQ(f.pairs(), 6 + 2);
  EXPECT_EQ(f.box_features.sizes(), (std::vector<std::int64_t>{5, 5, 7, 7}));
  EXPECT_EQ(f.union_features.sizes(), (std::vector<std::int64_t>{8, 5, 7, 7}));
  EXPECT_TRUE(torch::equal(f.image, torch::tensor({0, 0, 0, 0, 0, 0, 1, 1}, torch::kLong)));
  EXPECT_TRUE(torch::equal(f.subject, torch::tensor({0, 0, 1, 1, 2, 2, 3, 4}, torch::kLong)));
  EXPECT_TRUE(torch::equal(f.object, torch::tensor({1, 2, 0, 2, 0, 1, 4, 3}, torch::kLong)));
  // Features equal those of roi_align on each box and union box alone.
  const auto alone = [&](std::int64_t image, const at::Tensor& box) {
    return roi_align(
        features, torch::cat({torch::full({1, 1}, static_cast<float>(image)), box.view({1, 4})}, 1),
        7, 2)[0];
  };
  EXPECT_TRUE(torch::allclose(f.box_features[4], alone(1, boxes[1][1]), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(f.union_features[3], alone(0, union_boxes(boxes[0], pairs[0])[3]),
                              1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(f.union_features[7],
                              alone(1, torch::tensor({0.0f, 0.0f, 1.0f, 1.0f})), 1e-5, 1e-6));
  // A subset of pairs works as well (online data drops some).
  const PairFeatures some = op2l(features, boxes, {pairs[0].narrow(0, 1, 2), pairs[1]}, 7, 2);
  EXPECT_EQ(some.pairs(), 4);
  EXPECT_TRUE(torch::equal(some.subject, torch::tensor({0, 1, 3, 4}, torch::kLong)));
}

TEST(Op2l, RelationHeadGivesOneRowPerPairAndGradientsToTheFeatures) {
  torch::manual_seed(5);
  const at::Tensor features = torch::randn({1, 16, 10, 10}, torch::requires_grad());
  RelationHead head(16, 8, 32, 7, true, true, true);
  const std::vector<at::Tensor> boxes{
      torch::tensor({0.1f, 0.1f, 0.4f, 0.5f, 0.5f, 0.2f, 0.9f, 0.6f, 0.2f, 0.6f, 0.5f, 0.9f})
          .view({3, 4})};
  const at::Tensor logits = head->forward(op2l(features, boxes, {all_ordered_pairs(3)}));
  EXPECT_EQ(logits.sizes(), (std::vector<std::int64_t>{6, 3}));
  logits.sum().backward();
  EXPECT_GT(features.grad().abs().sum().item<double>(), 0.0);
}

// The head applies its first fully connected layer block by block (the subject and object
// blocks once per box): the same logits as the layer on the concatenated pair features, and the
// same gradients to every parameter and to the features.
TEST(Op2l, RelationHeadEqualsItsLayersOnTheConcatenatedFeatures) {
  torch::manual_seed(9);
  const at::Tensor features = torch::randn({2, 16, 10, 10}, torch::requires_grad());
  const std::vector<at::Tensor> boxes{
      torch::tensor({0.1f, 0.1f, 0.4f, 0.5f, 0.5f, 0.2f, 0.9f, 0.6f, 0.2f, 0.6f, 0.5f, 0.9f, 0.0f,
                     0.0f, 1.0f, 1.0f})
          .view({4, 4}),
      torch::tensor({0.3f, 0.3f, 0.6f, 0.7f, 0.5f, 0.1f, 0.8f, 0.4f}).view({2, 4})};
  const PairFeatures f = op2l(features, boxes, {all_ordered_pairs(4), all_ordered_pairs(2)});
  for (bool geometry : {false, true}) {
    SCOPED_TRACE(geometry);
    RelationHead head(16, 8, 32, 7, true, true, geometry);
    auto parts = head->named_children();
    const auto run = [&](const char* name, const at::Tensor& x) {
      return parts[name]->as<torch::nn::SequentialImpl>()->forward(x);
    };
    std::vector<at::Tensor> joint{
        run("subject", f.box_features).index_select(0, f.subject).flatten(1),
        run("object", f.box_features).index_select(0, f.object).flatten(1),
        run("union", at::cat({f.union_features, f.union_masks}, 1)).flatten(1)};
    if (geometry) joint.push_back(run("geometry", f.geometry));
    const at::Tensor expected = run("fc", at::cat(joint, 1));
    const at::Tensor got = head->forward(f);
    ASSERT_EQ(got.sizes(), (std::vector<std::int64_t>{14, 3}));
    EXPECT_TRUE(torch::allclose(got, expected, 1e-5, 1e-6)) << (got - expected).abs().max();
    // Gradients of a weighted sum of the logits, one way and then the other.
    const at::Tensor weights = torch::randn({14, 3});
    const auto gradients = [&](const at::Tensor& logits) {
      head->zero_grad();
      if (features.grad().defined()) features.mutable_grad().zero_();
      (logits * weights).sum().backward({}, /*retain_graph=*/true);
      std::vector<at::Tensor> g{features.grad().clone()};
      for (const at::Tensor& p : head->parameters()) g.push_back(p.grad().clone());
      return g;
    };
    const std::vector<at::Tensor> want = gradients(expected), have = gradients(got);
    ASSERT_EQ(want.size(), have.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
      EXPECT_GT(want[k].abs().max().item<double>(), 0.0) << "tensor " << k;
      EXPECT_TRUE(torch::allclose(have[k], want[k], 1e-4, 1e-5))
          << "tensor " << k << ": " << (have[k] - want[k]).abs().max();
    }
  }
}

// The self-attention over an image's boxes (relations judged per image): one encoding a box, the
// boxes of one image attending to each other only, and the same encodings in another order for
// the boxes in another order.
TEST(RelationContext, AttendsWithinEachImageAndFollowsTheBoxOrder) {
  torch::manual_seed(11);
  const at::Tensor features = torch::randn({2, 16, 10, 10});
  const at::Tensor first =
      torch::tensor({0.1f, 0.1f, 0.4f, 0.5f, 0.5f, 0.2f, 0.9f, 0.6f, 0.2f, 0.6f, 0.5f, 0.9f})
          .view({3, 4});
  const at::Tensor second =
      torch::tensor({0.3f, 0.3f, 0.6f, 0.7f, 0.5f, 0.1f, 0.8f, 0.4f}).view({2, 4});
  const PairFeatures f =
      op2l(features, {first, second}, {all_ordered_pairs(3), all_ordered_pairs(2)});
  EXPECT_EQ(f.counts, (std::vector<std::int64_t>{3, 2}));
  EXPECT_TRUE(torch::equal(f.boxes, torch::cat({first, second})));
  RelationContext context(16, 7, 2);
  const at::Tensor t = context->forward(f.box_features, f.boxes, f.counts);
  ASSERT_EQ(t.sizes(), (std::vector<std::int64_t>{5, RelationContextImpl::kUnits}));
  // Another second image: the first image's encodings do not move, the second's do.
  const at::Tensor moved = second + 0.05f;
  const PairFeatures g =
      op2l(features, {first, moved}, {all_ordered_pairs(3), all_ordered_pairs(2)});
  const at::Tensor u = context->forward(g.box_features, g.boxes, g.counts);
  EXPECT_TRUE(torch::equal(u.narrow(0, 0, 3), t.narrow(0, 0, 3)));
  EXPECT_GT((u.narrow(0, 3, 2) - t.narrow(0, 3, 2)).abs().max().item<double>(), 1e-4);
  // One more box in the first image changes the encodings of the other two there.
  const at::Tensor more = torch::cat({first, torch::tensor({0.0f, 0.0f, 1.0f, 1.0f}).view({1, 4})});
  const PairFeatures h =
      op2l(features, {more, second}, {all_ordered_pairs(4), all_ordered_pairs(2)});
  const at::Tensor v = context->forward(h.box_features, h.boxes, h.counts);
  EXPECT_GT((v.narrow(0, 0, 3) - t.narrow(0, 0, 3)).abs().max().item<double>(), 1e-4);
  EXPECT_TRUE(torch::allclose(v.narrow(0, 4, 2), t.narrow(0, 3, 2), 1e-5, 1e-6));
  // The first image's boxes reversed: the same encodings, reversed.
  const at::Tensor reversed = first.flip({0});
  const PairFeatures r =
      op2l(features, {reversed, second}, {all_ordered_pairs(3), all_ordered_pairs(2)});
  const at::Tensor w = context->forward(r.box_features, r.boxes, r.counts);
  EXPECT_TRUE(torch::allclose(w.narrow(0, 0, 3), t.narrow(0, 0, 3).flip({0}), 1e-5, 1e-6))
      << (w.narrow(0, 0, 3) - t.narrow(0, 0, 3).flip({0})).abs().max();
}

// With context, a pair's logits depend on the other boxes of its image (without, they do not),
// and the gradients reach the context's parameters and the features.
TEST(RelationContext, PairsAreJudgedKnowingTheOtherObjects) {
  torch::manual_seed(12);
  const at::Tensor features = torch::randn({1, 16, 10, 10}, torch::requires_grad());
  const at::Tensor two =
      torch::tensor({0.1f, 0.1f, 0.4f, 0.5f, 0.3f, 0.2f, 0.9f, 0.6f}).view({2, 4});
  const at::Tensor three = torch::cat({two, torch::tensor({0.2f, 0.6f, 0.5f, 0.9f}).view({1, 4})});
  for (const int layers : {0, 1}) {
    SCOPED_TRACE(layers);
    torch::manual_seed(13);
    RelationHead head(16, 8, 32, 7, true, true, true, layers);
    EXPECT_EQ(head->named_children().contains("context"), layers > 0);
    // Pair (0, 1) is the first row of both.
    const at::Tensor alone = head->forward(op2l(features, {two}, {all_ordered_pairs(2)}));
    const at::Tensor among = head->forward(op2l(features, {three}, {all_ordered_pairs(3)}));
    ASSERT_EQ(among.sizes(), (std::vector<std::int64_t>{6, 3}));
    const double change = (among[0] - alone[0]).abs().max().item<double>();
    if (layers == 0) {
      EXPECT_LT(change, 1e-6);
    } else {
      EXPECT_GT(change, 1e-4);
      among.sum().backward();
      double mass = 0;
      for (const auto& p : head->named_parameters())
        if (p.key().rfind("context", 0) == 0) mass += p.value().grad().abs().sum().item<double>();
      EXPECT_GT(mass, 0.0);
      EXPECT_GT(features.grad().abs().sum().item<double>(), 0.0);
    }
  }
}

TEST(Op2l, BothDirectionsAreAveragedWithParentAndChildSwapped) {
  // Three boxes; logits of (0,1), (0,2), (1,0), (1,2), (2,0), (2,1).
  const at::Tensor logits = torch::tensor({2.0f, 0.0f, 0.0f,   // (0,1): parent
                                           0.0f, 0.0f, 3.0f,   // (0,2): none
                                           0.0f, 1.0f, 0.0f,   // (1,0): child
                                           1.0f, 1.0f, 1.0f,   // (1,2)
                                           0.0f, 2.0f, 1.0f,   // (2,0)
                                           0.0f, 0.0f, 0.0f})  // (2,1)
                                .view({6, 3});
  const at::Tensor p = torch::softmax(logits, 1);
  const at::Tensor scores = unordered_pair_scores(logits, 3);
  ASSERT_EQ(scores.sizes(), (std::vector<std::int64_t>{3, 3}));
  const auto expect = [&](int row, int ab, int ba) {
    for (int k = 0; k < 3; ++k) {
      const int swapped = k == 0 ? 1 : k == 1 ? 0 : 2;
      EXPECT_NEAR(scores[row][k].item<float>(),
                  (p[ab][k].item<float>() + p[ba][swapped].item<float>()) / 2, 1e-6);
    }
  };
  expect(0, 0, 2);  // (0, 1) with (1, 0)
  expect(1, 1, 4);  // (0, 2) with (2, 0)
  expect(2, 3, 5);  // (1, 2) with (2, 1)
  // (0, 1): parent from one side, child of the reverse: parent wins clearly.
  EXPECT_EQ(scores[0].argmax().item<std::int64_t>(), 0);
  EXPECT_EQ(unordered_pair_scores(torch::zeros({0, 3}), 1).size(0), 0);
}

}  // namespace
}  // namespace vmrn

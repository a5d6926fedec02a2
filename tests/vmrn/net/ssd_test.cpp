// SSD parts: default boxes, box coding, matching, hard negative mining, NMS, detection output.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <torch/torch.h>

#include "vmrn/net/backbone.hpp"
#include "vmrn/net/box_coding.hpp"
#include "vmrn/net/default_boxes.hpp"
#include "vmrn/net/detection_output.hpp"
#include "vmrn/net/multibox_loss.hpp"
#include "vmrn/net/vmrn_model.hpp"

namespace vmrn {
namespace {

TEST(DefaultBoxes, Ssd300HasExactly8732OverSixMaps) {
  const NetConfig config = make_config("vgg16", 31, 300);
  const Backbone backbone(config);
  EXPECT_EQ(backbone->map_sizes(), (std::vector<int>{38, 19, 10, 5, 3, 1}));
  EXPECT_EQ(backbone->channels(), (std::vector<int>{512, 1024, 512, 256, 256, 256}));
  EXPECT_EQ(default_box_count(config, backbone->map_sizes()), 8732);
  const at::Tensor boxes = default_boxes(config, backbone->map_sizes());
  ASSERT_EQ(boxes.sizes(), (std::vector<std::int64_t>{8732, 4}));
  // First cell of the 38 x 38 map: the small square, the large square, then ratio 2 both ways.
  const double c = 0.5 / 38, s = 0.1, l = std::sqrt(0.1 * 0.2), q = std::sqrt(2.0);
  const std::vector<std::vector<double>> expected{
      {c, c, s, s}, {c, c, l, l}, {c, c, s * q, s / q}, {c, c, s / q, s * q}};
  for (std::size_t k = 0; k < expected.size(); ++k)
    for (std::size_t v = 0; v < 4; ++v)
      EXPECT_NEAR(boxes[k][v].item<float>(), expected[k][v], 1e-6) << k << " " << v;
  // Second cell (row 0, column 1) starts at box 4.
  EXPECT_NEAR(boxes[4][0].item<float>(), 1.5 / 38, 1e-6);
  // The last box: the 1 x 1 map's ratio-1/2 box, centred, clamped to the image.
  EXPECT_NEAR(boxes[8731][0].item<float>(), 0.5, 1e-6);
  EXPECT_NEAR(boxes[8731][3].item<float>(), std::min(1.0, 0.88 * q), 1e-6);
  EXPECT_GE(boxes.min().item<float>(), 0.0f);
  EXPECT_LE(boxes.max().item<float>(), 1.0f);
}

TEST(DefaultBoxes, CompactHasTheSameMapsAt300AndItsOutputsMatchThem) {
  const NetConfig config = make_config("compact", 5, 300);
  Backbone backbone(config);
  EXPECT_EQ(backbone->map_sizes(), (std::vector<int>{38, 19, 10, 5, 3, 1}));
  torch::NoGradGuard no_grad;
  backbone->eval();
  const std::vector<at::Tensor> maps = backbone->forward(torch::zeros({1, 3, 300, 300}));
  ASSERT_EQ(maps.size(), 6u);
  for (std::size_t k = 0; k < maps.size(); ++k) {
    EXPECT_EQ(maps[k].size(1), backbone->channels()[k]);
    EXPECT_EQ(maps[k].size(2), backbone->map_sizes()[k]);
    EXPECT_EQ(maps[k].size(3), backbone->map_sizes()[k]);
  }
  // A smaller input also gives six maps, computed without a dry run.
  Backbone small(make_config("compact", 5, 128));
  EXPECT_EQ(small->map_sizes(), (std::vector<int>{16, 8, 4, 2, 1, 1}));
  small->eval();
  const std::vector<at::Tensor> small_maps = small->forward(torch::zeros({1, 3, 128, 128}));
  for (std::size_t k = 0; k < small_maps.size(); ++k)
    EXPECT_EQ(small_maps[k].size(2), small->map_sizes()[k]);
}

TEST(DefaultBoxes, ConfigsRefuseWhatTheyCannotTake) {
  EXPECT_THROW(make_config("resnet", 3), std::invalid_argument);
  EXPECT_THROW(make_config("compact", 0), std::invalid_argument);
  EXPECT_THROW(make_config("vgg16", 3, 267), std::invalid_argument);
  EXPECT_NO_THROW(Backbone(make_config("vgg16", 3, 268)));
}

TEST(BoxCoding, KnownOffsets) {
  const at::Tensor prior = torch::tensor({0.5f, 0.5f, 0.2f, 0.2f}).view({1, 4});
  const at::Tensor gt = torch::tensor({0.45f, 0.4f, 0.65f, 0.6f}).view({1, 4});  // centre 0.55
  const at::Tensor t = encode_boxes(gt, prior);
  EXPECT_NEAR(t[0][0].item<float>(), 0.05 / (0.1 * 0.2), 1e-5);
  EXPECT_NEAR(t[0][1].item<float>(), 0.0, 1e-6);
  EXPECT_NEAR(t[0][2].item<float>(), 0.0, 1e-6);
  EXPECT_NEAR(t[0][3].item<float>(), 0.0, 1e-6);
  const at::Tensor wide = torch::tensor({0.3f, 0.4f, 0.7f, 0.6f}).view({1, 4});  // w 0.4 = 2 p_w
  EXPECT_NEAR(encode_boxes(wide, prior)[0][2].item<float>(), std::log(2.0) / 0.2, 1e-5);
}

TEST(BoxCoding, EncodeDecodeRoundTrip) {
  torch::manual_seed(3);
  const at::Tensor priors =
      torch::cat({torch::rand({500, 2}), torch::rand({500, 2}) * 0.8 + 0.05}, 1);  // centre form
  const at::Tensor lo = torch::rand({500, 2}) * 0.7;
  const at::Tensor boxes = torch::cat({lo, lo + torch::rand({500, 2}) * 0.3 + 0.01}, 1);
  const at::Tensor back = decode_boxes(encode_boxes(boxes, priors), priors);
  EXPECT_LT((back - boxes).abs().max().item<float>(), 1e-5);
  // And the other way: offsets -> boxes -> offsets.
  const at::Tensor loc = torch::randn({500, 4});
  const at::Tensor again = encode_boxes(decode_boxes(loc, priors), priors);
  EXPECT_LT((again - loc).abs().max().item<float>(), 1e-3);
  // Batched decoding broadcasts over the leading dimension.
  EXPECT_EQ(decode_boxes(loc.unsqueeze(0).repeat({2, 1, 1}), priors).sizes(),
            (std::vector<std::int64_t>{2, 500, 4}));
}

TEST(BoxCoding, IouOfKnownBoxes) {
  const at::Tensor a = torch::tensor({0.0f, 0.0f, 0.5f, 0.5f, 0.2f, 0.2f, 0.2f, 0.2f}).view({2, 4});
  const at::Tensor b = torch::tensor({0.25f, 0.0f, 0.75f, 0.5f}).view({1, 4});
  const at::Tensor iou = box_iou(a, b);
  EXPECT_NEAR(iou[0][0].item<float>(), 0.125 / 0.375, 1e-6);
  EXPECT_EQ(iou[1][0].item<float>(), 0.0f);  // an empty box
  EXPECT_EQ(box_iou(a.narrow(0, 1, 1), a.narrow(0, 1, 1))[0][0].item<float>(), 0.0f);
}

TEST(Matching, ThresholdAndForcedBestDefaultBox) {
  // Three default boxes; ground truth 0 overlaps box 0 well, ground truth 1 overlaps nothing by
  // 0.5 but box 2 best.
  const at::Tensor priors = to_center(
      torch::tensor({0.0f, 0.0f, 0.4f, 0.4f, 0.5f, 0.5f, 0.9f, 0.9f, 0.6f, 0.0f, 1.0f, 0.3f})
          .view({3, 4}));
  const at::Tensor gt =
      torch::tensor({0.0f, 0.0f, 0.4f, 0.45f, 0.7f, 0.0f, 0.9f, 0.1f}).view({2, 4});
  const at::Tensor classes = torch::tensor({4, 7}, torch::kLong);
  ASSERT_LT(box_iou(gt.narrow(0, 1, 1), to_corners(priors)).max().item<float>(), 0.5f);
  const MatchResult m = match_default_boxes(gt, classes, priors);
  EXPECT_EQ(m.labels[0].item<std::int64_t>(), 5);
  EXPECT_EQ(m.labels[1].item<std::int64_t>(), 0);  // background
  EXPECT_EQ(m.labels[2].item<std::int64_t>(), 8);  // forced
  EXPECT_EQ(m.gt[2].item<std::int64_t>(), 1);
  EXPECT_EQ(m.gt[1].item<std::int64_t>(), -1);
  EXPECT_TRUE(
      torch::allclose(m.loc[2], encode_boxes(gt.narrow(0, 1, 1), priors.narrow(0, 2, 1))[0]));
  EXPECT_EQ(m.loc[1].abs().sum().item<float>(), 0.0f);
  // No ground truth: all background.
  const MatchResult none =
      match_default_boxes(torch::zeros({0, 4}), torch::zeros({0}, torch::kLong), priors);
  EXPECT_EQ(none.labels.sum().item<std::int64_t>(), 0);
}

// negative_threshold below the threshold makes the default boxes in between neutral: neither
// positive nor negatives. One ground truth and four default boxes of IoU 1, 0.6, 5/11 and 0.
TEST(Matching, DefaultBoxesBetweenTheNegativeThresholdAndTheThresholdAreNeutral) {
  const at::Tensor gt = torch::tensor({0.0f, 0.0f, 0.4f, 0.4f}).view({1, 4});
  const at::Tensor priors =
      to_center(torch::tensor({0.0f, 0.0f, 0.4f, 0.4f, 0.1f, 0.0f, 0.5f, 0.4f, 0.15f, 0.0f, 0.55f,
                               0.4f, 0.6f, 0.6f, 0.9f, 0.9f})
                    .view({4, 4}));
  const at::Tensor classes = torch::tensor({2}, torch::kLong);
  const at::Tensor iou = box_iou(gt, to_corners(priors))[0];
  EXPECT_NEAR(iou[1].item<float>(), 0.6f, 1e-6);
  EXPECT_NEAR(iou[2].item<float>(), 5.0f / 11, 1e-6);
  const auto labels = [](const MatchResult& m) {
    return std::vector<std::int64_t>(m.labels.data_ptr<std::int64_t>(),
                                     m.labels.data_ptr<std::int64_t>() + m.labels.numel());
  };
  const auto neutral = [](const MatchResult& m) {
    const at::Tensor n = m.neutral.to(torch::kLong);
    return std::vector<std::int64_t>(n.data_ptr<std::int64_t>(),
                                     n.data_ptr<std::int64_t>() + n.numel());
  };
  // SSD: no neutral zone (the threshold left as it is, or given equal).
  for (const MatchResult& m : {match_default_boxes(gt, classes, priors, 0.5),
                               match_default_boxes(gt, classes, priors, 0.5, 0.1, 0.2, 0.5)}) {
    EXPECT_EQ(labels(m), (std::vector<std::int64_t>{3, 3, 0, 0}));
    EXPECT_EQ(neutral(m), (std::vector<std::int64_t>{0, 0, 0, 0}));
  }
  // Negatives below 0.4: the box of IoU 5/11 is neutral, and stays background for its label.
  const MatchResult zone = match_default_boxes(gt, classes, priors, 0.5, 0.1, 0.2, 0.4);
  EXPECT_EQ(labels(zone), (std::vector<std::int64_t>{3, 3, 0, 0}));
  EXPECT_EQ(neutral(zone), (std::vector<std::int64_t>{0, 0, 1, 0}));
  EXPECT_EQ(zone.gt[2].item<std::int64_t>(), -1);
  EXPECT_EQ(zone.loc[2].abs().sum().item<float>(), 0.0f);
  // Matching from 0.4 instead makes it positive.
  const MatchResult lower = match_default_boxes(gt, classes, priors, 0.4);
  EXPECT_EQ(labels(lower), (std::vector<std::int64_t>{3, 3, 3, 0}));
  EXPECT_EQ(neutral(lower), (std::vector<std::int64_t>{0, 0, 0, 0}));
  // A forced match (the ground truth's best box, whatever its IoU) is never neutral.
  const MatchResult forced =
      match_default_boxes(gt, classes, priors.narrow(0, 2, 2), 0.5, 0.1, 0.2, 0.0);
  EXPECT_EQ(labels(forced), (std::vector<std::int64_t>{3, 0}));
  EXPECT_EQ(neutral(forced), (std::vector<std::int64_t>{0, 1}));  // IoU 0 >= 0
  // No ground truth: nothing is neutral.
  EXPECT_FALSE(match_default_boxes(torch::zeros({0, 4}), torch::zeros({0}, torch::kLong), priors,
                                   0.5, 0.1, 0.2, 0.0)
                   .neutral.any()
                   .item<bool>());
}

// ATSS written out with loops over plain numbers (box_coding.hpp's rule), for random objects on
// compact's default boxes: the labels and ground truths match exactly.
struct AtssReference {
  std::vector<std::int64_t> labels, gt;
};

AtssReference atss_reference(const at::Tensor& gt, const at::Tensor& classes,
                             const at::Tensor& priors, const std::vector<std::int64_t>& counts,
                             const std::vector<int>& per_cell, int top_k) {
  const at::Tensor iou_t = box_iou(gt, to_corners(priors)).contiguous();
  const std::int64_t n = gt.size(0), p = priors.size(0);
  const auto iou = [&](std::int64_t j, std::int64_t i) { return iou_t[j][i].item<float>(); };
  const at::Tensor pc = priors.contiguous();
  const float* q = pc.data_ptr<float>();
  const at::Tensor gc = gt.contiguous();
  const float* g = gc.data_ptr<float>();
  std::vector<float> best(static_cast<std::size_t>(p), -1.0f);
  std::vector<std::int64_t> owner(static_cast<std::size_t>(p), -1);
  for (std::int64_t j = 0; j < n; ++j) {
    const float cx = (g[4 * j] + g[4 * j + 2]) / 2, cy = (g[4 * j + 1] + g[4 * j + 3]) / 2;
    std::vector<std::int64_t> candidates;
    std::int64_t start = 0;
    for (std::size_t k = 0; k < counts.size(); ++k) {
      std::vector<std::int64_t> order(static_cast<std::size_t>(counts[k]));
      for (std::int64_t i = 0; i < counts[k]; ++i) order[static_cast<std::size_t>(i)] = start + i;
      const auto d = [&](std::int64_t i) {
        const float dx = cx - q[4 * i], dy = cy - q[4 * i + 1];
        return dx * dx + dy * dy;
      };
      std::stable_sort(order.begin(), order.end(),
                       [&](std::int64_t a, std::int64_t b) { return d(a) < d(b); });
      const auto take = std::min<std::int64_t>(counts[k], std::int64_t{top_k} * per_cell[k]);
      candidates.insert(candidates.end(), order.begin(), order.begin() + take);
      start += counts[k];
    }
    double mean = 0, var = 0;
    for (std::int64_t i : candidates) mean += iou(j, i);
    mean /= static_cast<double>(candidates.size());
    for (std::int64_t i : candidates) var += (iou(j, i) - mean) * (iou(j, i) - mean);
    const double threshold = mean + std::sqrt(var / static_cast<double>(candidates.size() - 1));
    for (std::int64_t i : candidates) {
      const bool inside = q[4 * i] > g[4 * j] && q[4 * i] < g[4 * j + 2] &&
                          q[4 * i + 1] > g[4 * j + 1] && q[4 * i + 1] < g[4 * j + 3];
      if (iou(j, i) >= threshold && inside && iou(j, i) > best[static_cast<std::size_t>(i)]) {
        best[static_cast<std::size_t>(i)] = iou(j, i);
        owner[static_cast<std::size_t>(i)] = j;
      }
    }
  }
  for (std::int64_t j = 0; j < n; ++j) {  // without a positive: its best box, if free
    if (std::count(owner.begin(), owner.end(), j) > 0) continue;
    std::int64_t arg = 0;
    for (std::int64_t i = 1; i < p; ++i)
      if (iou(j, i) > iou(j, arg)) arg = i;
    if (owner[static_cast<std::size_t>(arg)] < 0) owner[static_cast<std::size_t>(arg)] = j;
  }
  AtssReference r;
  for (std::int64_t i = 0; i < p; ++i) {
    const std::int64_t o = owner[static_cast<std::size_t>(i)];
    r.gt.push_back(o);
    r.labels.push_back(o < 0 ? 0 : classes[o].item<std::int64_t>() + 1);
  }
  return r;
}

// compact at 300 x 300: the default boxes and, per source map, their count and boxes per cell.
struct CompactPriors {
  NetConfig config = make_config("compact", 5);
  std::vector<int> maps{38, 19, 10, 5, 3, 1};
  at::Tensor priors = default_boxes(config, maps);
  std::vector<std::int64_t> counts;
  std::vector<int> per_cell;
  CompactPriors() {
    for (std::size_t k = 0; k < maps.size(); ++k) {
      per_cell.push_back(config.boxes_per_cell(k));
      counts.push_back(std::int64_t{maps[k]} * maps[k] * per_cell.back());
    }
  }
};

TEST(Matching, AtssEqualsAReferenceOnRandomObjects) {
  const CompactPriors c;
  torch::manual_seed(7);
  for (int trial = 0; trial < 6; ++trial) {
    const std::int64_t n = 1 + trial;
    const at::Tensor xy = torch::rand({n, 2}) * 0.7;
    const at::Tensor wh = torch::rand({n, 2}) * 0.28 + 0.02;
    const at::Tensor gt = torch::cat({xy, xy + wh}, 1);
    const at::Tensor classes = torch::randint(0, 5, {n}, torch::kLong);
    for (int top_k : {1, 9}) {
      const MatchResult m = match_atss(gt, classes, c.priors, c.counts, c.per_cell, top_k, 0.5);
      const AtssReference r = atss_reference(gt, classes, c.priors, c.counts, c.per_cell, top_k);
      const at::Tensor labels = m.labels.contiguous(), owners = m.gt.contiguous();
      EXPECT_EQ(std::vector<std::int64_t>(labels.data_ptr<std::int64_t>(),
                                          labels.data_ptr<std::int64_t>() + labels.numel()),
                r.labels)
          << "trial " << trial << ", top_k " << top_k;
      EXPECT_EQ(std::vector<std::int64_t>(owners.data_ptr<std::int64_t>(),
                                          owners.data_ptr<std::int64_t>() + owners.numel()),
                r.gt)
          << "trial " << trial << ", top_k " << top_k;
      // The positives' offsets encode their ground truth; neutral boxes are background with an
      // IoU of at least 0.5.
      const at::Tensor pos = (m.labels > 0).nonzero().squeeze(1);
      EXPECT_TRUE(torch::allclose(m.loc.index_select(0, pos),
                                  encode_boxes(gt.index_select(0, m.gt.index_select(0, pos)),
                                               c.priors.index_select(0, pos)),
                                  1e-5, 1e-5));
      const at::Tensor best = std::get<0>(box_iou(gt, to_corners(c.priors)).max(0));
      EXPECT_TRUE(torch::equal(m.neutral, (m.labels == 0) & (best >= 0.5)));
    }
  }
}

// A pen of 75 x 7 pixels in a 300-pixel image: its best IoU with any default box is near 0.27, so
// SSD's threshold gives it the forced box alone; ATSS gives it the boxes nearest it.
TEST(Matching, AtssGivesAThinObjectPositivesOfItsOwn) {
  const CompactPriors c;
  const at::Tensor pen = torch::tensor({100.0f, 150.0f, 175.0f, 157.0f}).view({1, 4}) / 300.0f;
  const at::Tensor classes = torch::tensor({2}, torch::kLong);
  const at::Tensor iou = box_iou(pen, to_corners(c.priors))[0];
  EXPECT_LT(iou.max().item<float>(), 0.3f);
  const MatchResult ssd = match_default_boxes(pen, classes, c.priors);
  EXPECT_EQ((ssd.labels > 0).sum().item<std::int64_t>(), 1);
  const MatchResult atss = match_atss(pen, classes, c.priors, c.counts, c.per_cell, 9, 0.5);
  const at::Tensor positive = (atss.labels > 0).nonzero().squeeze(1);
  // The three cells of its row on the 38 x 38 map whose centres lie inside it, each with its
  // square (IoU 0.17), larger square (0.15) and 2:1 box (0.26); nothing of the other maps.
  EXPECT_EQ(positive.size(0), 9);
  const at::Tensor boxes = c.priors.index_select(0, positive);
  EXPECT_TRUE((positive < c.counts[0]).all().item<bool>());
  EXPECT_EQ((boxes.select(1, 2) > boxes.select(1, 3)).sum().item<std::int64_t>(), 3);
  EXPECT_TRUE(((boxes.select(1, 1) > 150.0f / 300) & (boxes.select(1, 1) < 157.0f / 300))
                  .all()
                  .item<bool>());
}

// Two objects that want one default box: it goes to the one it overlaps more.
TEST(Matching, AtssGivesABoxWantedByTwoObjectsToTheOneItOverlapsMore) {
  // One map of 2 x 2 cells, one box a cell (side 0.5 at the centres 0.25 and 0.75).
  const at::Tensor priors = torch::tensor({0.25f, 0.25f, 0.5f, 0.5f, 0.75f, 0.25f, 0.5f, 0.5f,
                                           0.25f, 0.75f, 0.5f, 0.5f, 0.75f, 0.75f, 0.5f, 0.5f})
                                .view({4, 4});
  // Both contain the first cell's centre; the first overlaps its box more (0.45 of it).
  const at::Tensor gt =
      torch::tensor({0.0f, 0.0f, 0.45f, 0.5f, 0.2f, 0.2f, 0.6f, 0.6f}).view({2, 4});
  const at::Tensor classes = torch::tensor({0, 1}, torch::kLong);
  // IoU 0.9 and 0.28 with the first cell's box, each one's best.
  const at::Tensor iou = box_iou(gt, to_corners(priors));
  EXPECT_NEAR(iou[0][0].item<float>(), 0.9f, 1e-6);
  EXPECT_NEAR(iou[1][0].item<float>(), 0.09f / 0.32f, 1e-6);
  EXPECT_EQ(iou.argmax(1)[1].item<std::int64_t>(), 0);
  const MatchResult m = match_atss(gt, classes, priors, {4}, {1}, 1, 0.5);
  EXPECT_EQ(m.gt[0].item<std::int64_t>(), 0);
  EXPECT_EQ(m.labels[0].item<std::int64_t>(), 1);
  // The second is left without a positive, and its best box is held: it does not take it away
  // (SSD's forced match of the later ground truth does).
  EXPECT_EQ((m.labels > 0).sum().item<std::int64_t>(), 1);
  const MatchResult ssd = match_default_boxes(gt, classes, priors);
  EXPECT_EQ(ssd.gt[0].item<std::int64_t>(), 1);
  // Alone, the second takes that box (through ATSS: one candidate, the threshold its IoU).
  const MatchResult alone =
      match_atss(gt.narrow(0, 1, 1), classes.narrow(0, 1, 1), priors, {4}, {1}, 1, 0.5);
  EXPECT_EQ(alone.labels[0].item<std::int64_t>(), 2);
}

TEST(Matching, AtssRefusesSourceMapsThatDoNotHoldTheDefaultBoxes) {
  const CompactPriors c;
  const at::Tensor gt = torch::tensor({0.1f, 0.1f, 0.3f, 0.3f}).view({1, 4});
  const at::Tensor classes = torch::tensor({0}, torch::kLong);
  std::vector<std::int64_t> short_counts = c.counts;
  short_counts.pop_back();
  try {
    match_atss(gt, classes, c.priors, short_counts, {4, 6, 6, 6, 4}, 9, 0.5);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "match_atss: the source maps hold " +
                                         std::to_string(c.priors.size(0) - 4) +
                                         " default boxes, not " + std::to_string(c.priors.size(0)));
  }
  EXPECT_THROW(match_atss(gt, classes, c.priors, c.counts, c.per_cell, 0, 0.5),
               std::invalid_argument);
  NetConfig atss = c.config;
  atss.assignment = "atss";
  const at::Tensor loc = torch::zeros({1, c.priors.size(0), 4});
  const at::Tensor conf = torch::zeros({1, c.priors.size(0), 6});
  EXPECT_THROW(multibox_loss(loc, conf, {gt}, {classes}, c.priors, atss), std::invalid_argument);
  const MultiboxLoss l = multibox_loss(loc, conf, {gt}, {classes}, c.priors, atss, c.maps);
  EXPECT_GE(l.positives, 1);
}

TEST(MultiboxLoss, HardNegativesAreThreeTimesThePositivesAndTheHardest) {
  torch::manual_seed(1);
  const at::Tensor loss = torch::rand({2, 40});
  at::Tensor positive = torch::zeros({2, 40}, torch::kBool);
  positive[0][3] = true;
  positive[0][17] = true;  // image 0: 2 positives, image 1: none
  const at::Tensor neg = hard_negative_mask(loss, positive, 3);
  EXPECT_EQ(neg[0].sum().item<std::int64_t>(), 6);
  EXPECT_EQ(neg[1].sum().item<std::int64_t>(), 0);
  EXPECT_FALSE((neg & positive).any().item<bool>());
  // The kept negatives are the six largest losses among negatives.
  const at::Tensor candidates = loss[0].masked_fill(positive[0], -1);
  const float sixth = std::get<0>(candidates.topk(6))[5].item<float>();
  EXPECT_GE(loss[0].masked_select(neg[0]).min().item<float>(), sixth);
  // Fewer negatives than 3 x positives: all of them.
  at::Tensor crowded = torch::ones({1, 5}, torch::kBool);
  crowded[0][0] = false;
  EXPECT_EQ(hard_negative_mask(torch::rand({1, 5}), crowded, 3).sum().item<std::int64_t>(), 1);
}

// Neutral default boxes are never mined, however large their loss, and do not count as
// candidates.
TEST(MultiboxLoss, HardNegativeMiningSkipsTheNeutralBoxes) {
  const at::Tensor loss = torch::tensor({{0.1f, 0.9f, 0.8f, 0.7f, 0.2f, 0.3f, 0.4f, 0.6f}});
  at::Tensor positive = torch::zeros({1, 8}, torch::kBool);
  positive[0][0] = true;
  at::Tensor neutral = torch::zeros({1, 8}, torch::kBool);
  neutral[0][1] = true;
  neutral[0][3] = true;
  const auto kept = [](const at::Tensor& mask) {
    std::vector<std::int64_t> k;
    for (std::int64_t i = 0; i < mask.size(1); ++i)
      if (mask[0][i].item<bool>()) k.push_back(i);
    return k;
  };
  // Without the neutral boxes the three hardest are 1, 2 and 3; with them out, 2, 7 and 6.
  EXPECT_EQ(kept(hard_negative_mask(loss, positive, 3)), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(kept(hard_negative_mask(loss, positive, 3, neutral)),
            (std::vector<std::int64_t>{2, 6, 7}));
  // Ratio 10 asks for 10; there are 5 candidates (8 less 1 positive and 2 neutral).
  EXPECT_EQ(kept(hard_negative_mask(loss, positive, 10, neutral)),
            (std::vector<std::int64_t>{2, 4, 5, 6, 7}));
}

TEST(MultiboxLoss, PerfectPredictionsCostAlmostNothingAndMiningKeepsTheRatio) {
  const NetConfig config = make_config("compact", 3, 300);
  const at::Tensor priors = default_boxes(config, {38, 19, 10, 5, 3, 1});
  const std::vector<at::Tensor> gt{
      torch::tensor({0.1f, 0.1f, 0.4f, 0.5f, 0.5f, 0.2f, 0.9f, 0.7f}).view({2, 4})};
  const std::vector<at::Tensor> cls{torch::tensor({0, 2}, torch::kLong)};
  const MatchResult m = match_default_boxes(gt[0], cls[0], priors, config.match_iou);
  const at::Tensor conf = torch::one_hot(m.labels, 4).to(torch::kFloat) * 40;  // confident
  const MultiboxLoss perfect =
      multibox_loss(m.loc.unsqueeze(0), conf.unsqueeze(0), gt, cls, priors, config);
  EXPECT_GT(perfect.positives, 2);
  EXPECT_EQ(perfect.negatives, 3 * perfect.positives);
  EXPECT_LT(perfect.loc.item<float>(), 1e-6);
  EXPECT_LT(perfect.conf.item<float>(), 1e-6);
  // Uniform logits: cross entropy log(4) on each of the 4 * positives boxes, per positive.
  const MultiboxLoss flat =
      multibox_loss(torch::zeros({1, priors.size(0), 4}), torch::zeros({1, priors.size(0), 4}), gt,
                    cls, priors, config);
  EXPECT_NEAR(flat.conf.item<float>(), 4 * std::log(4.0), 1e-4);
  EXPECT_GT(flat.loc.item<float>(), 0.0f);

  // The neutral zone: logits that call every default box of IoU 0.3-0.5 "class 1" make those
  // the hardest negatives. Mined (no zone), they raise the loss; neutral, they are left out and
  // the loss is the uniform one again.
  NetConfig zone = config;
  zone.negative_iou = 0.3;
  const MatchResult z =
      match_default_boxes(gt[0], cls[0], priors, zone.match_iou, zone.variance_center,
                          zone.variance_size, zone.negative_iou);
  ASSERT_GT(z.neutral.sum().item<std::int64_t>(), 0);
  at::Tensor wrong = torch::zeros({1, priors.size(0), 4});
  wrong[0].select(1, 1).masked_fill_(z.neutral, 10.0);
  const MultiboxLoss mined =
      multibox_loss(torch::zeros({1, priors.size(0), 4}), wrong, gt, cls, priors, config);
  const MultiboxLoss skipped =
      multibox_loss(torch::zeros({1, priors.size(0), 4}), wrong, gt, cls, priors, zone);
  EXPECT_EQ(skipped.positives, flat.positives);
  EXPECT_EQ(skipped.negatives, 3 * skipped.positives);
  EXPECT_NEAR(skipped.conf.item<float>(), 4 * std::log(4.0), 1e-4);
  EXPECT_GT(mined.conf.item<float>(), skipped.conf.item<float>() + 1);
}

TEST(Detection, NmsKeepsTheBestOfOverlappingBoxes) {
  const at::Tensor boxes = torch::tensor({0.0f, 0.0f, 0.5f, 0.5f,     // 0
                                          0.02f, 0.0f, 0.52f, 0.5f,   // 1: IoU 0.92 with 0
                                          0.6f, 0.6f, 0.9f, 0.9f,     // 2: apart
                                          0.25f, 0.0f, 0.75f, 0.5f})  // 3: IoU 1/3 with 0
                               .view({4, 4});
  const at::Tensor scores = torch::tensor({0.8f, 0.9f, 0.3f, 0.5f});
  EXPECT_EQ(nms(boxes, scores, 0.45), (std::vector<std::int64_t>{1, 3, 2}));
  EXPECT_EQ(nms(boxes, scores, 0.2), (std::vector<std::int64_t>{1, 2}));
}

TEST(Detection, DecodesPerClassAndCapsTheCount) {
  NetConfig config = make_config("compact", 2, 300);
  const at::Tensor priors = to_center(
      torch::tensor({0.1f, 0.1f, 0.3f, 0.3f, 0.12f, 0.1f, 0.32f, 0.3f, 0.6f, 0.6f, 0.8f, 0.9f})
          .view({3, 4}));
  // Prior 0 and 1 (overlapping) say class 0, prior 2 says class 1; background elsewhere.
  at::Tensor conf = torch::zeros({1, 3, 3});
  conf[0][0][1] = 5;
  conf[0][1][1] = 4;
  conf[0][2][2] = 6;
  const at::Tensor loc = torch::zeros({1, 3, 4});
  const std::vector<Detections> d = detect(loc, conf, priors, config, 0.5, 100);
  ASSERT_EQ(d.size(), 1u);
  ASSERT_EQ(d[0].scores.size(0), 2);
  EXPECT_EQ(d[0].labels[0].item<std::int64_t>(), 1);  // best first
  EXPECT_EQ(d[0].labels[1].item<std::int64_t>(), 0);
  EXPECT_TRUE(torch::allclose(d[0].boxes[1], to_corners(priors)[0]));
  EXPECT_NEAR(d[0].scores[0].item<float>(), std::exp(6.0) / (std::exp(6.0) + 2), 1e-5);
  EXPECT_EQ(detect(loc, conf, priors, config, 0.5, 1)[0].scores.size(0), 1);
  // The default threshold 0.01 lets everything through but NMS still applies.
  // Class 0: prior 1 suppressed by prior 0; class 1: prior 2 and prior 1 (probability 0.018).
  EXPECT_EQ(detect(loc, conf, priors, config)[0].scores.size(0), 3);
}

// Objectness scoring: NMS among all classes at once (two overlapping boxes of different classes
// are one object), each kept box scored objectness x P(class | object) for its best classes.
TEST(Detection, ObjectnessIsClassAgnosticAndScoresTheClassesOfEachBox) {
  NetConfig config = make_config("compact", 3, 300);
  const at::Tensor priors = to_center(
      torch::tensor({0.1f, 0.1f, 0.3f, 0.3f, 0.12f, 0.1f, 0.32f, 0.3f, 0.6f, 0.6f, 0.8f, 0.9f})
          .view({3, 4}));
  // Probabilities [background, a, b, c]: box 0 an object split between a and b, box 1 (over box
  // 0) says c, box 2 says c alone.
  const at::Tensor probs =
      torch::tensor({0.1f, 0.5f, 0.3f, 0.1f, 0.3f, 0.0f, 0.1f, 0.6f, 0.2f, 0.0f, 0.0f, 0.8f})
          .view({1, 3, 4});
  const DecodedOutput output{probs, to_corners(priors).unsqueeze(0)};
  const std::vector<Detections> objects = select_objects(output, config, 0.01, 100);
  ASSERT_EQ(objects.size(), 1u);
  const Detections& d = objects[0];
  // Box 0 (objectness 0.9) suppresses box 1 (0.7, IoU 0.82 > 0.45) whatever their classes.
  ASSERT_EQ(d.scores.size(0), 2);
  EXPECT_NEAR(d.scores[0].item<float>(), 0.9f, 1e-6);
  EXPECT_NEAR(d.scores[1].item<float>(), 0.8f, 1e-6);
  EXPECT_EQ(d.labels[0].item<std::int64_t>(), 0);
  EXPECT_EQ(d.labels[1].item<std::int64_t>(), 2);
  EXPECT_TRUE(torch::allclose(d.boxes[1], to_corners(priors)[2]));
  EXPECT_TRUE(torch::allclose(d.class_probs[0], torch::tensor({5.0f, 3.0f, 1.0f}) / 9.0f));
  // Per class, box 1 survives as a c beside box 2 (a: box 0; b: box 0; c: boxes 2 and 1).
  EXPECT_EQ(select_detections(output, config, 0.01, 100)[0].scores.size(0), 4);

  // Two classes a box (box 0: a 0.5, b 0.3; box 2: c 0.8 then a and b at 0), from 0.05.
  const Detections scored = score_objects(d, d.class_probs, 2, 0.05, 100);
  ASSERT_EQ(scored.scores.size(0), 3);
  EXPECT_NEAR(scored.scores[0].item<float>(), 0.8f, 1e-6);  // box 2, c
  EXPECT_EQ(scored.labels[0].item<std::int64_t>(), 2);
  EXPECT_NEAR(scored.scores[1].item<float>(), 0.5f, 1e-6);  // box 0, a: 0.9 x 5/9
  EXPECT_EQ(scored.labels[1].item<std::int64_t>(), 0);
  EXPECT_NEAR(scored.scores[2].item<float>(), 0.3f, 1e-6);  // box 0, b
  EXPECT_TRUE(torch::allclose(scored.boxes[1], to_corners(priors)[0]));
  EXPECT_TRUE(torch::allclose(scored.boxes[2], to_corners(priors)[0]));
  EXPECT_EQ(score_objects(d, d.class_probs, 1, 0.05, 100).scores.size(0), 2);
  EXPECT_EQ(score_objects(d, d.class_probs, 2, 0.05, 2).scores.size(0), 2);  // the cap
  EXPECT_EQ(score_objects(d, d.class_probs, 2, 0.6, 100).scores.size(0), 1);
}

// A network set to objectness scoring detects and rescores that way (the class head's classes
// over their sum); set back, it gives the per-class detections again; another mode is refused.
TEST(Detection, NetworkScoresByObjectnessWhenSetTo) {
  torch::manual_seed(3);
  NetConfig config = make_config("compact", 4, 64);
  config.class_head = true;
  config.max_detections = 20;
  Vmrn net(config);
  net->eval();
  torch::NoGradGuard no_grad;
  const at::Tensor images = torch::rand({2, 3, 64, 64});
  const VmrnOutput out = net->forward(images);
  const std::vector<Detections> per_class = net->rescore(out.maps, {}, net->detect(out));
  net->set_detection_scores("objectness");
  const std::vector<Detections> objects = net->detect(out);
  const std::vector<Detections> scored = net->rescore(out.maps, {}, objects);
  ASSERT_EQ(scored.size(), 2u);
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_TRUE(objects[b].class_probs.defined());
    std::vector<at::Tensor> boxes{objects[b].boxes}, maps;
    for (const at::Tensor& m : out.maps) maps.push_back(m.narrow(0, b, 1));
    const at::Tensor q = torch::softmax(net->class_logits(maps, boxes), 1).narrow(1, 1, 4);
    const Detections expected =
        score_objects(objects[b], q / q.sum(1, true), config.classes_per_box,
                      config.score_threshold, config.max_detections);
    EXPECT_TRUE(torch::allclose(scored[b].scores, expected.scores, 1e-5, 1e-6)) << b;
    EXPECT_TRUE(torch::equal(scored[b].labels, expected.labels)) << b;
  }
  net->set_detection_scores("class");
  const std::vector<Detections> again = net->rescore(out.maps, {}, net->detect(out));
  EXPECT_TRUE(torch::equal(again[0].scores, per_class[0].scores));
  EXPECT_THROW(net->set_detection_scores("area"), std::invalid_argument);
}

// Every default box of both configs has its mirror image (cx -> 1 - cx, the same cy, w and h),
// the permutation is its own inverse, and a set of boxes without symmetry is refused by name.
TEST(Detection, MirrorPermutationPairsEveryDefaultBoxWithItsMirrorImage) {
  for (const char* name : {"compact", "vgg16"}) {
    SCOPED_TRACE(name);
    const NetConfig config = make_config(name, 3, 300);
    const at::Tensor priors = default_boxes(config, Backbone(config)->map_sizes());
    const at::Tensor m = mirror_permutation(priors);
    ASSERT_EQ(m.sizes(), (at::IntArrayRef{priors.size(0)}));
    EXPECT_TRUE(torch::equal(m.index_select(0, m), torch::arange(priors.size(0))));
    EXPECT_TRUE(torch::equal(std::get<0>(m.sort()), torch::arange(priors.size(0))));
    const at::Tensor mirrored = priors.index_select(0, m);
    EXPECT_TRUE(torch::allclose(mirrored.select(1, 0), 1 - priors.select(1, 0), 0, 1e-6));
    EXPECT_TRUE(torch::equal(mirrored.narrow(1, 1, 3), priors.narrow(1, 1, 3)));
    EXPECT_GT(
        (m != torch::arange(priors.size(0))).sum().item<std::int64_t>(),
        priors.size(0) * 9 / 10);  // only boxes centred on the middle column map to themselves
  }
  const at::Tensor lopsided =
      torch::tensor({0.3f, 0.5f, 0.2f, 0.2f, 0.7f, 0.5f, 0.2f, 0.2f, 0.4f, 0.5f, 0.1f, 0.1f})
          .view({3, 4});
  try {
    mirror_permutation(lopsided);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "mirror_permutation: default box 2 (cx 0.400000) has no mirror image among the "
                 "default boxes");
  }
  EXPECT_THROW(mirror_permutation(torch::zeros({4, 3})), std::invalid_argument);
}

// The flipped pass is mirrored back box by box and averaged with the plain one: exact values on
// two default boxes that mirror each other, and an output averaged with its own mirror image is
// itself.
TEST(Detection, FlipAveragingMirrorsTheFlippedPassBack) {
  const at::Tensor m = torch::tensor({1, 0}, torch::kLong);
  DecodedOutput plain, flipped;
  plain.probs = torch::tensor({0.2f, 0.8f, 0.6f, 0.4f}).view({1, 2, 2});
  plain.boxes = torch::tensor({0.1f, 0.2f, 0.3f, 0.4f, 0.6f, 0.5f, 0.9f, 0.7f}).view({1, 2, 4});
  flipped.probs = torch::tensor({0.5f, 0.5f, 0.4f, 0.6f}).view({1, 2, 2});
  flipped.boxes = torch::tensor({0.1f, 0.5f, 0.5f, 0.9f, 0.7f, 0.2f, 0.8f, 0.4f}).view({1, 2, 4});
  const DecodedOutput a = average_mirrored(plain, flipped, m);
  // Box 0 pairs with the flipped pass's box 1, (0.7, 0.2, 0.8, 0.4) mirrored: (0.2, 0.2, 0.3, 0.4).
  EXPECT_TRUE(
      torch::allclose(a.probs, torch::tensor({0.3f, 0.7f, 0.55f, 0.45f}).view({1, 2, 2}), 0, 1e-6));
  EXPECT_TRUE(torch::allclose(
      a.boxes, torch::tensor({0.15f, 0.2f, 0.3f, 0.4f, 0.55f, 0.5f, 0.9f, 0.8f}).view({1, 2, 4}), 0,
      1e-6));
  EXPECT_TRUE(torch::allclose(mirror_boxes(torch::tensor({0.1f, 0.2f, 0.3f, 0.4f}).view({1, 4})),
                              torch::tensor({0.7f, 0.2f, 0.9f, 0.4f}).view({1, 4}), 0, 1e-6));

  torch::manual_seed(5);
  const NetConfig config = make_config("compact", 4, 300);
  const at::Tensor priors = default_boxes(config, Backbone(config)->map_sizes());
  const at::Tensor mirror = mirror_permutation(priors);
  const std::int64_t p = priors.size(0);
  const DecodedOutput d =
      decode_output(torch::randn({2, p, 4}) * 0.3, torch::randn({2, p, 5}), priors, config);
  // The mirror image of d: box m[i] of it is box i of d mirrored (the permutation is its own
  // inverse).
  DecodedOutput image;
  image.probs = d.probs.index_select(1, mirror);
  image.boxes = mirror_boxes(d.boxes).index_select(1, mirror);
  const DecodedOutput same = average_mirrored(d, image, mirror);
  EXPECT_TRUE(torch::equal(same.probs, d.probs));
  EXPECT_TRUE(torch::allclose(same.boxes, d.boxes, 0, 1e-6));
}

// The detection output equals a reference built from tensor operations and the public nms():
// per class the candidates of probability >= threshold, the best top_k_per_class, NMS, then the
// best max_detections over all classes. Logits of a few integer values make many scores equal,
// so the order of ties is checked too, and caps below what NMS keeps per class check that the
// selection may stop early without changing the result.
TEST(Detection, EqualsAReferenceOnRandomOutputs) {
  torch::manual_seed(3);
  NetConfig config = make_config("compact", 6, 300);
  config.top_k_per_class = 40;
  const std::int64_t p = 500;
  const at::Tensor centres = torch::rand({p, 2}) * 0.8 + 0.1;
  const at::Tensor sizes = torch::rand({p, 2}) * 0.3 + 0.05;
  const at::Tensor priors = torch::cat({centres, sizes}, 1);
  const at::Tensor loc = torch::randn({2, p, 4}) * 0.5;
  const at::Tensor gaussian = torch::randn({2, p, 7}) * 2;
  const at::Tensor ties = torch::randint(-1, 2, {2, p, 7}).to(torch::kFloat);
  std::size_t tied = 0;
  for (const at::Tensor& conf : {gaussian, ties}) {
    for (const auto& [threshold, max] :
         {std::pair{0.01, 100}, std::pair{0.3, 25}, std::pair{0.05, 24}, std::pair{0.01, 5}}) {
      SCOPED_TRACE(std::to_string(threshold) + " " + std::to_string(max));
      const std::vector<Detections> d = detect(loc, conf, priors, config, threshold, max);
      ASSERT_EQ(d.size(), 2u);
      for (std::int64_t b = 0; b < 2; ++b) {
        SCOPED_TRACE(b);
        const at::Tensor probs = at::softmax(conf[b], 1);
        const at::Tensor boxes =
            decode_boxes(loc[b], priors, config.variance_center, config.variance_size).clamp(0, 1);
        // score, class, default box
        std::vector<std::tuple<float, std::int64_t, std::int64_t>> expected;
        for (std::int64_t c = 1; c < 7; ++c) {
          const at::Tensor s = probs.select(1, c);
          at::Tensor idx = (s >= threshold).nonzero().squeeze(1);
          if (idx.numel() == 0) continue;
          at::Tensor cs = s.index_select(0, idx);
          const at::Tensor sorted = std::get<1>(cs.sort(/*stable=*/true, 0, /*descending=*/true));
          idx =
              idx.index_select(0, sorted.narrow(0, 0, std::min<std::int64_t>(40, sorted.size(0))));
          cs = s.index_select(0, idx);
          for (std::int64_t k : nms(boxes.index_select(0, idx), cs, config.nms_iou))
            expected.emplace_back(cs[k].item<float>(), c - 1, idx[k].item<std::int64_t>());
        }
        std::stable_sort(expected.begin(), expected.end(), [](const auto& x, const auto& y) {
          return std::get<0>(x) > std::get<0>(y);
        });
        if (expected.size() > static_cast<std::size_t>(max))
          expected.resize(static_cast<std::size_t>(max));
        ASSERT_EQ(d[b].scores.size(0), static_cast<std::int64_t>(expected.size()));
        EXPECT_GE(expected.size(), std::min<std::size_t>(5, static_cast<std::size_t>(max)));
        for (std::size_t k = 0; k < expected.size(); ++k) {
          const auto j = static_cast<std::int64_t>(k);
          EXPECT_EQ(d[b].scores[j].item<float>(), std::get<0>(expected[k])) << k;
          EXPECT_EQ(d[b].labels[j].item<std::int64_t>(), std::get<1>(expected[k])) << k;
          EXPECT_TRUE(torch::equal(d[b].boxes[j], boxes[std::get<2>(expected[k])])) << k;
          if (k > 0 && std::get<0>(expected[k]) == std::get<0>(expected[k - 1])) ++tied;
        }
      }
    }
  }
  EXPECT_GT(tied, 20u);  // the integer logits did make ties among the detections
}

// keep_best on the output of detect() at a lower threshold and a higher cap is detect() at the
// higher threshold and the lower cap, box for box (the training loss takes the online relation
// data's detections from the class head's this way); on its own it keeps each image's prefix of
// scores >= the threshold, at most the cap.
TEST(Detection, KeepBestOfTheLowerThresholdsIsDetectAtTheHigherOnes) {
  torch::manual_seed(8);
  NetConfig config = make_config("compact", 5, 300);
  config.top_k_per_class = 60;
  const std::int64_t p = 600;
  const at::Tensor priors =
      torch::cat({torch::rand({p, 2}) * 0.8 + 0.1, torch::rand({p, 2}) * 0.3 + 0.05}, 1);
  const at::Tensor loc = torch::randn({3, p, 4}) * 0.5;
  for (const at::Tensor& conf :
       {torch::randn({3, p, 6}) * 3, torch::randint(-2, 3, {3, p, 6}).to(torch::kFloat) * 2}) {
    for (const auto& [low, high] : {std::pair{std::pair{0.05, 24}, std::pair{0.5, 10}},
                                    std::pair{std::pair{0.01, 400}, std::pair{0.6, 400}},
                                    std::pair{std::pair{0.2, 30}, std::pair{0.2, 3}}}) {
      SCOPED_TRACE(std::to_string(high.first) + " " + std::to_string(high.second));
      const std::vector<Detections> all = detect(loc, conf, priors, config, low.first, low.second);
      const std::vector<Detections> want =
          detect(loc, conf, priors, config, high.first, high.second);
      const std::vector<Detections> got = keep_best(all, high.first, high.second);
      ASSERT_EQ(got.size(), 3u);
      std::int64_t kept = 0, dropped = 0;
      for (std::size_t b = 0; b < 3; ++b) {
        EXPECT_TRUE(torch::equal(got[b].boxes, want[b].boxes)) << b;
        EXPECT_TRUE(torch::equal(got[b].scores, want[b].scores)) << b;
        EXPECT_TRUE(torch::equal(got[b].labels, want[b].labels)) << b;
        kept += want[b].scores.size(0);
        dropped += all[b].scores.size(0) - want[b].scores.size(0);
      }
      EXPECT_GT(kept, 3);
      EXPECT_GT(dropped, 3);  // the lower thresholds did give more
    }
  }
  Detections d;
  d.boxes = torch::rand({4, 4});
  d.scores = torch::tensor({0.9f, 0.5f, 0.5f, 0.2f});
  d.labels = torch::tensor({2, 0, 1, 0}, torch::kLong);
  const std::vector<Detections> none = keep_best({d}, 0.95, 10);
  EXPECT_EQ(none[0].scores.size(0), 0);
  EXPECT_EQ(none[0].boxes.sizes(), (at::IntArrayRef{0, 4}));
  const std::vector<Detections> three = keep_best({d}, 0.5, 10);  // 0.5 itself is kept
  EXPECT_TRUE(torch::equal(three[0].labels, torch::tensor({2, 0, 1}, torch::kLong)));
  EXPECT_TRUE(torch::equal(three[0].boxes, d.boxes.narrow(0, 0, 3)));
  EXPECT_EQ(keep_best({d}, 0.0, 2)[0].scores.size(0), 2);
  EXPECT_EQ(keep_best({d}, 0.0, 0)[0].scores.size(0), 0);
}

}  // namespace
}  // namespace vmrn

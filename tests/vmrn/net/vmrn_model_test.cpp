// The full VMRN: shapes, the loss's weighting, where the relation gradient goes (and does not
// with --no-rel-grad), online relation data, and overfitting 8 synthetic images.
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "support/temp_dir.hpp"
#include "vmrd/scene/synth.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/data_loader.hpp"
#include "vmrn/net/detection_output.hpp"
#include "vmrn/net/op2l.hpp"
#include "vmrn/net/relation_data.hpp"
#include "vmrn/net/vmrn_model.hpp"

namespace vmrn {
namespace {

// Two random 64 x 64 images: three objects (1 on 0, 2 apart) and two objects (0 on 1).
Batch tiny_batch() {
  torch::manual_seed(9);
  Batch b;
  b.images = torch::randn({2, 3, 64, 64});
  b.boxes = {
      torch::tensor({0.1f, 0.1f, 0.6f, 0.6f, 0.2f, 0.2f, 0.4f, 0.4f, 0.7f, 0.6f, 0.95f, 0.9f})
          .view({3, 4}),
      torch::tensor({0.3f, 0.1f, 0.5f, 0.3f, 0.1f, 0.1f, 0.9f, 0.9f}).view({2, 4})};
  b.classes = {torch::tensor({0, 1, 2}, torch::kLong), torch::tensor({1, 0}, torch::kLong)};
  b.relations = {torch::tensor({0, 1, 3, 2, 0, 3, 3, 3, 0}, torch::kLong).view({3, 3}),
                 torch::tensor({0, 2, 1, 0}, torch::kLong).view({2, 2})};
  b.ids = {"a", "b"};
  return b;
}

double gradient_mass(const std::vector<at::Tensor>& parameters) {
  double sum = 0;
  for (const at::Tensor& p : parameters)
    if (p.grad().defined()) sum += p.grad().abs().sum().item<double>();
  return sum;
}

TEST(Vmrn, OutputsOneRowPerDefaultBox) {
  Vmrn net(make_config("compact", 4, 300));
  net->eval();
  torch::NoGradGuard no_grad;
  const VmrnOutput out = net->forward(torch::zeros({2, 3, 300, 300}));
  EXPECT_EQ(net->priors().size(0), 8732);
  EXPECT_EQ(out.loc.sizes(), (std::vector<std::int64_t>{2, 8732, 4}));
  EXPECT_EQ(out.conf.sizes(), (std::vector<std::int64_t>{2, 8732, 5}));
  EXPECT_EQ(out.shared().sizes(), (std::vector<std::int64_t>{2, 64, 38, 38}));
  const std::vector<Detections> d = net->detect(out);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_LE(d[0].scores.size(0), 100);
  const std::vector<at::Tensor> s =
      net->relation_scores(out.shared(), {tiny_batch().boxes[0], torch::zeros({1, 4})});
  EXPECT_EQ(s[0].sizes(), (std::vector<std::int64_t>{3, 3}));
  EXPECT_EQ(s[1].size(0), 0);
  EXPECT_TRUE(torch::allclose(s[0].sum(1), torch::ones({3})));
}

// compact's top-down path: the shared map is the stride-8 layers' output plus the 1x1-convolved
// second map, upsampled (nearest); the other maps are those of the same weights without it.
// At 100 pixels the maps are 13 and 7 cells, so the upsampling is not a plain doubling.
TEST(Vmrn, TopDownPathAddsTheUpsampledSecondMapToTheShared) {
  NetConfig config = make_config("compact", 3, 100);
  ASSERT_TRUE(config.top_down);
  EXPECT_FALSE(make_config("vgg16", 3).top_down);
  torch::manual_seed(2);
  Vmrn on(config);
  config.top_down = false;
  Vmrn off(config);
  std::vector<std::string> extra;
  {
    torch::NoGradGuard no_grad;
    const auto theirs = off->named_parameters();
    for (const auto& p : on->named_parameters()) {
      if (theirs.contains(p.key()))
        theirs[p.key()].copy_(p.value());
      else
        extra.push_back(p.key());
    }
  }
  EXPECT_EQ(extra, (std::vector<std::string>{"backbone.lateral.weight", "backbone.lateral.bias"}));
  on->eval();
  off->eval();
  torch::NoGradGuard no_grad;
  const at::Tensor images = torch::randn({2, 3, 100, 100});
  const std::vector<at::Tensor> with = on->features(images), without = off->features(images);
  ASSERT_EQ(with.size(), 6u);
  for (std::size_t k = 1; k < with.size(); ++k) EXPECT_TRUE(torch::equal(with[k], without[k])) << k;
  ASSERT_EQ(with[0].sizes(), (std::vector<std::int64_t>{2, 64, 13, 13}));
  ASSERT_EQ(with[1].sizes(), (std::vector<std::int64_t>{2, 128, 7, 7}));
  // Directly: each cell (i, j) of the shared map takes cell (7 i / 13, 7 j / 13), rounded down.
  const auto named = on->named_parameters();
  const at::Tensor w = named["backbone.lateral.weight"].view({64, 128});
  const at::Tensor bias = named["backbone.lateral.bias"];
  const auto second = without[1].accessor<float, 4>();
  const auto base = without[0].accessor<float, 4>(), got = with[0].accessor<float, 4>();
  const auto wa = w.accessor<float, 2>();
  const auto ba = bias.accessor<float, 1>();
  double worst = 0;
  for (int b = 0; b < 2; ++b)
    for (int c = 0; c < 64; ++c)
      for (int i = 0; i < 13; ++i)
        for (int j = 0; j < 13; ++j) {
          double v = base[b][c][i][j] + ba[c];
          for (int d = 0; d < 128; ++d)
            v += double{wa[c][d]} * second[b][d][i * 7 / 13][j * 7 / 13];
          worst = std::max(worst, std::abs(v - got[b][c][i][j]));
        }
  EXPECT_LT(worst, 1e-4);
}

// compact's backbone (patch_stem, stride4_convs, stride8_channels, stride8_convs,
// stride16_convs): the layers and what a cell of the shared map sees. With every weight positive
// and a positive image, no ReLU is ever 0, so the input pixels whose gradient reaches a cell are
// exactly its receptive field. With the stem of two 3x3 convolutions it is 39 pixels wide for the
// earlier compact (one convolution after each downsampling one), 16 more for each convolution at
// stride 8, 8 more for each at stride 4; the patch stem (4 pixels where the two give 7) takes 3
// off. (After the shared map, group normalisation reaches every pixel, so stride16_convs is
// checked by its layers and sizes.)
TEST(Vmrn, CompactBackboneSetsTheLayersAndTheReceptiveField) {
  const auto receptive_field = [](bool patch, int stride4, int stride8, int channels = 64) {
    NetConfig config = make_config("compact", 3, 128);
    config.top_down = false;
    config.patch_stem = patch;
    config.stride4_convs = stride4;
    config.stride8_convs = stride8;
    config.stride8_channels = channels;
    Vmrn net(config);
    net->eval();
    std::vector<std::vector<std::int64_t>> convs;
    {
      torch::NoGradGuard no_grad;
      for (const auto& p : net->named_parameters())
        if (p.key().rfind("backbone.stage0.", 0) == 0 && p.value().dim() == 4) {
          convs.push_back(p.value().sizes().vec());
          p.value().uniform_(0.01, 0.02);
        }
    }
    EXPECT_EQ(static_cast<int>(convs.size()), (patch ? 2 : 3) + stride4 + stride8);
    EXPECT_EQ(convs.front(), (patch ? std::vector<std::int64_t>{32, 3, 4, 4}
                                    : std::vector<std::int64_t>{16, 3, 3, 3}));
    EXPECT_EQ(convs.back(),
              (std::vector<std::int64_t>{channels, stride8 == 0 ? 32 : channels, 3, 3}));
    const at::Tensor image = torch::full({1, 3, 128, 128}, 0.5).requires_grad_(true);
    const at::Tensor shared = net->features(image)[0];
    EXPECT_EQ(shared.sizes(), (std::vector<std::int64_t>{1, channels, 16, 16}));
    shared.select(2, 8).select(2, 8).sum().backward();
    const at::Tensor columns = image.grad().abs().sum({0, 1, 2}) > 0;
    return columns.sum().item<int>();
  };
  EXPECT_EQ(receptive_field(false, 1, 1), 39);
  EXPECT_EQ(receptive_field(false, 0, 3), 63);
  EXPECT_EQ(receptive_field(false, 1, 3), 71);
  EXPECT_EQ(receptive_field(false, 0, 0), 15);
  EXPECT_EQ(receptive_field(true, 0, 3, 96), 60);
  EXPECT_EQ(receptive_field(true, 1, 1, 40), 36);
  EXPECT_EQ(receptive_field(true, 0, 0), 12);
  // After the stride-16 downsampling convolution: the source maps keep their sizes.
  for (const int stride16 : {0, 2, 5}) {
    NetConfig config = make_config("compact", 3, 128);
    config.top_down = false;
    config.stride16_convs = stride16;
    Vmrn net(config);
    int convs = 0;
    for (const auto& p : net->named_parameters())
      if (p.key().rfind("backbone.stage1.", 0) == 0 && p.value().dim() == 4) ++convs;
    EXPECT_EQ(convs, 1 + stride16);
    torch::NoGradGuard no_grad;
    const std::vector<at::Tensor> maps = net->features(torch::zeros({1, 3, 128, 128}));
    EXPECT_EQ(maps[0].sizes(), (std::vector<std::int64_t>{1, 64, 16, 16}));
    EXPECT_EQ(maps[1].sizes(), (std::vector<std::int64_t>{1, 128, 8, 8}));
  }
  const auto refusal = [](const char* name, const std::function<void(NetConfig&)>& set) {
    NetConfig config = make_config(name, 3);
    set(config);
    try {
      Vmrn net(config);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(refusal("compact", [](NetConfig& c) { c.stride4_convs = -1; }),
            "compact: stride4_convs is 0 or more, not -1");
  EXPECT_EQ(refusal("compact", [](NetConfig& c) { c.stride8_convs = -2; }),
            "compact: stride8_convs is 0 or more, not -2");
  EXPECT_EQ(refusal("compact", [](NetConfig& c) { c.stride16_convs = -1; }),
            "compact: stride16_convs is 0 or more, not -1");
  EXPECT_EQ(refusal("compact", [](NetConfig& c) { c.stride8_channels = 0; }),
            "compact: stride8_channels is 1 or more, not 0");
  const std::string vgg16 =
      "vgg16 has VGG-16's layers: patch_stem, stride4_convs, stride8_convs, stride8_channels and "
      "stride16_convs are compact's (off and 0 here)";
  EXPECT_EQ(refusal("vgg16", [](NetConfig& c) { c.stride8_convs = 1; }), vgg16);
  EXPECT_EQ(refusal("vgg16", [](NetConfig& c) { c.stride16_convs = 2; }), vgg16);
  EXPECT_EQ(refusal("vgg16", [](NetConfig& c) { c.patch_stem = true; }), vgg16);
  EXPECT_EQ(refusal("vgg16", [](NetConfig& c) { c.stride8_channels = 64; }), vgg16);
}

TEST(Vmrn, Vgg16TrainsAndPredictsOnTheCpu) {
  at::set_num_threads(1);
  torch::manual_seed(3);
  Vmrn net(make_config("vgg16", 3, 300));
  EXPECT_EQ(net->priors().size(0), 8732);
  Batch batch = tiny_batch();
  batch.images = torch::randn({1, 3, 300, 300});
  batch.boxes.resize(1);
  batch.classes.resize(1);
  batch.relations.resize(1);
  batch.ids.resize(1);
  torch::optim::Adam optimiser(net->parameters(), torch::optim::AdamOptions(1e-4));
  std::vector<double> losses;
  for (int k = 0; k < 3; ++k) {
    optimiser.zero_grad();
    const VmrnLoss loss = net->loss(batch);
    ASSERT_TRUE(std::isfinite(loss.total.item<double>()));
    EXPECT_EQ(loss.offline_pairs, 6);
    loss.total.backward();
    optimiser.step();
    losses.push_back(loss.total.item<double>());
  }
  EXPECT_LT(losses.back(), losses.front());
  net->eval();
  torch::NoGradGuard no_grad;
  const VmrnOutput out = net->forward(batch.images);
  EXPECT_EQ(out.shared().sizes(), (std::vector<std::int64_t>{1, 512, 38, 38}));
  const std::vector<Detections> d = net->detect(out);
  EXPECT_LE(d[0].scores.size(0), 100);
  EXPECT_EQ(net->relation_scores(out.shared(), batch.boxes)[0].size(0), 3);
}

TEST(Vmrn, RelationLossReachesTheBackboneUnlessNoRelGrad) {
  for (bool relation_grad : {true, false}) {
    SCOPED_TRACE(relation_grad ? "relation gradient" : "--no-rel-grad");
    NetConfig config = make_config("compact", 3, 64);
    config.mu = 0;  // the relation loss only
    config.online = false;
    config.relation_grad = relation_grad;
    torch::manual_seed(1);
    Vmrn net(config);
    const VmrnLoss loss = net->loss(tiny_batch());
    EXPECT_EQ(loss.offline_pairs, 6 + 2);
    loss.total.backward();
    EXPECT_GT(gradient_mass(net->relation_head()->parameters()), 0.0);
    const double backbone = gradient_mass(net->backbone()->parameters());
    if (relation_grad)
      EXPECT_GT(backbone, 0.0);
    else
      EXPECT_EQ(backbone, 0.0);
  }
  // The detector-only warm-up leaves the relation head alone.
  Vmrn net(make_config("compact", 3, 64));
  net->loss(tiny_batch(), false).total.backward();
  EXPECT_EQ(gradient_mass(net->relation_head()->parameters()), 0.0);
  EXPECT_GT(gradient_mass(net->backbone()->parameters()), 0.0);
}

// compact at 64 pixels with mu 0.3 and this lambda, in which every detection of the untrained
// detector takes a ground truth, so that tiny_batch() has online pairs.
NetConfig online_pairs_config(double lambda) {
  NetConfig config = make_config("compact", 3, 64);
  config.mu = 0.3;
  config.lambda = lambda;
  config.online_score = 0.0;
  config.online_min_iou = 0.0;
  return config;
}

TEST(Vmrn, LossWeighsDetectionOnlineAndOffline) {
  NetConfig config = online_pairs_config(0.6);
  torch::manual_seed(2);
  Vmrn net(config);
  const VmrnLoss l = net->loss(tiny_batch());
  EXPECT_GT(l.online_pairs, 0);
  EXPECT_EQ(l.offline_pairs, 8);
  const double expected = 0.3 * l.detection.item<double>() +
                          0.7 * (0.6 * l.online.item<double>() + 0.4 * l.offline.item<double>());
  EXPECT_NEAR(l.total.item<double>(), expected, 1e-5);
  EXPECT_NEAR(l.detection.item<double>(), l.loc.item<double>() + l.conf.item<double>(), 1e-5);
  // Offline data only: it takes the whole 1 - mu.
  config.online = false;
  torch::manual_seed(2);
  Vmrn offline(config);
  const VmrnLoss o = offline->loss(tiny_batch());
  EXPECT_NEAR(o.total.item<double>(),
              0.3 * o.detection.item<double>() + 0.7 * o.offline.item<double>(), 1e-5);
  EXPECT_EQ(o.online_pairs, 0);
}

// --lambda pairs: lambda is the batch's share of online pairs, so the relation term is the mean
// cross entropy over all its pairs; a batch without online pairs gives the offline ones the
// whole relation weight (with lambda 0.5 they would have half).
TEST(Vmrn, LossWeighsTheRelationDataByPairs) {
  NetConfig config = make_config("compact", 3, 64);
  EXPECT_EQ(relation_lambda(config, 3, 9), 0.5);  // off: the fixed lambda
  config.lambda_by_pairs = true;
  EXPECT_EQ(relation_lambda(config, 3, 9), 0.25);
  EXPECT_EQ(relation_lambda(config, 0, 9), 0.0);
  EXPECT_EQ(relation_lambda(config, 5, 0), 1.0);
  EXPECT_EQ(relation_lambda(config, 0, 0), 0.0);
  config.online = false;  // one kind of data takes the whole weight, by pairs or not
  EXPECT_EQ(relation_lambda(config, 0, 9), 0.0);
  config.online = true;
  config.offline = false;
  EXPECT_EQ(relation_lambda(config, 5, 0), 1.0);

  config = online_pairs_config(0.9);  // lambda unused by pairs
  config.lambda_by_pairs = true;
  torch::manual_seed(2);
  Vmrn net(config);
  const VmrnLoss l = net->loss(tiny_batch());
  ASSERT_GT(l.online_pairs, 0);
  EXPECT_EQ(l.offline_pairs, 8);
  const double share =
      static_cast<double>(l.online_pairs) / static_cast<double>(l.online_pairs + l.offline_pairs);
  EXPECT_NEAR(l.total.item<double>(),
              0.3 * l.detection.item<double>() +
                  0.7 * (share * l.online.item<double>() + (1 - share) * l.offline.item<double>()),
              1e-5);
  // The same network with a fixed lambda of that share: the same loss.
  NetConfig fixed = config;
  fixed.lambda_by_pairs = false;
  fixed.lambda = share;
  torch::manual_seed(2);
  Vmrn same(fixed);
  EXPECT_NEAR(same->loss(tiny_batch()).total.item<double>(), l.total.item<double>(), 1e-6);

  // No detection reaches the online threshold: no online pair, the offline data has it all.
  config.online_score = 1.0;
  torch::manual_seed(2);
  Vmrn none(config);
  const VmrnLoss n = none->loss(tiny_batch());
  EXPECT_EQ(n.online_pairs, 0);
  EXPECT_EQ(n.offline_pairs, 8);
  EXPECT_GT(n.offline.item<double>(), 0.0);
  EXPECT_NEAR(n.total.item<double>(),
              0.3 * n.detection.item<double>() + 0.7 * n.offline.item<double>(), 1e-5);
  fixed = config;
  fixed.lambda_by_pairs = false;
  fixed.lambda = 0.5;
  torch::manual_seed(2);
  Vmrn halves(fixed);
  EXPECT_NEAR(halves->loss(tiny_batch()).total.item<double>(),
              0.3 * n.detection.item<double>() + 0.35 * n.offline.item<double>(), 1e-5);
}

// --class-head: the class head trains on every ground-truth box (its class) and on the
// detector's detections at its own thresholds (the class of the ground truth each overlaps most
// by online_min_iou, else the background), inside the detector's term, and its loss reaches the
// backbone even with --no-rel-grad. The online relation data is the same as without the head
// (the loss takes it from the class head's detections). Without the head the network has no such
// module and the loss is as before.
TEST(ClassHead, LossTrainsItOnTheGroundTruthAndTheDetections) {
  NetConfig config = make_config("compact", 3, 64);
  EXPECT_EQ(config.class_score, 0.05);
  EXPECT_EQ(config.class_max_detections, 24);
  config.class_head = true;
  config.class_score = 0.0;  // the untrained detector's best detections...
  config.class_max_detections = 3;
  config.online_score = 0.0;  // ... and fewer for the online relation data
  config.online_max_detections = 2;
  config.mu = 0.3;
  config.relation_grad = false;
  torch::manual_seed(4);
  Vmrn net(config);
  ASSERT_TRUE(net->class_head());
  const Batch batch = tiny_batch();
  const VmrnLoss l = net->loss(batch);
  EXPECT_EQ(l.class_boxes, 5 + 2 * 3);  // five ground truths, three detections an image
  // The detector-only steps of the warm-up train the head on the same boxes.
  EXPECT_EQ(net->loss(batch, false).class_boxes, 5 + 2 * 3);
  // The online relation data is the one of the same network without the head (built first,
  // the head last: the same weights), whether the loss derives it from the class head's
  // detections (thresholds that take them all in) or detects it apart.
  // Eight online detections an image, each paired with the ground truth it overlaps most
  // however little, so that the untrained detector's make pairs.
  for (const auto& [score, max] :
       {std::pair{0.0, 12}, std::pair{0.0, 8}, std::pair{0.6, 12}, std::pair{0.0, 4}}) {
    SCOPED_TRACE(std::to_string(score) + " " + std::to_string(max));
    NetConfig c = config;
    c.online_max_detections = 8;
    c.online_min_iou = 0.0;
    c.class_score = score;
    c.class_max_detections = max;
    torch::manual_seed(4);
    Vmrn with(c);
    c.class_head = false;
    torch::manual_seed(4);
    Vmrn without(c);
    const VmrnLoss a = with->loss(batch), b = without->loss(batch);
    EXPECT_EQ(a.online_pairs, 14);
    EXPECT_EQ(a.online_pairs, b.online_pairs);
    EXPECT_EQ(a.online.item<double>(), b.online.item<double>());
    EXPECT_EQ(a.offline.item<double>(), b.offline.item<double>());
    EXPECT_EQ(a.detection.item<double>(), b.detection.item<double>());
    if (score == 0.0) {
      EXPECT_EQ(a.class_boxes, 5 + 2 * max);
    }
  }
  EXPECT_NEAR(l.total.item<double>(),
              0.3 * (l.detection.item<double>() + l.cls.item<double>()) +
                  0.7 * (0.5 * l.online.item<double>() + 0.5 * l.offline.item<double>()),
              1e-5);
  // The loss again, from the same weights and the same detections, by hand.
  const VmrnOutput out = net->forward(batch.images);
  const std::vector<Detections> dets =
      detect(out.loc, out.conf, net->priors(), config, 0.0, config.class_max_detections);
  std::vector<at::Tensor> boxes, targets;
  for (std::size_t b = 0; b < 2; ++b) {
    const at::Tensor assigned = assign_detections(dets[b].boxes, batch.boxes[b], 0.5);
    std::vector<std::int64_t> t;
    for (std::int64_t i = 0; i < batch.classes[b].size(0); ++i)
      t.push_back(batch.classes[b][i].item<std::int64_t>() + 1);
    for (std::int64_t i = 0; i < assigned.size(0); ++i) {
      const std::int64_t g = assigned[i].item<std::int64_t>();
      t.push_back(g < 0 ? 0 : batch.classes[b][g].item<std::int64_t>() + 1);
    }
    boxes.push_back(torch::cat({batch.boxes[b], dets[b].boxes}));
    targets.push_back(torch::tensor(t, torch::kLong));
  }
  const at::Tensor logits = net->class_logits(out.maps, boxes);
  EXPECT_EQ(logits.sizes(), (std::vector<std::int64_t>{11, 4}));
  EXPECT_NEAR(l.cls.item<double>(),
              torch::nn::functional::cross_entropy(logits, torch::cat(targets)).item<double>(),
              1e-5);
  // The class head's gradient reaches the backbone, --no-rel-grad or not.
  config.mu = 1;  // the detector's term only
  double backbone[2] = {0, 0};
  for (bool head : {false, true}) {
    config.class_head = head;
    torch::manual_seed(4);
    Vmrn n(config);
    n->loss(batch).total.backward();
    if (head) {
      EXPECT_GT(gradient_mass(n->class_head()->parameters()), 0.0);
    }
    backbone[head ? 1 : 0] = gradient_mass(n->backbone()->parameters());
  }
  EXPECT_GT(backbone[0], 0.0);
  EXPECT_NE(backbone[1], backbone[0]);
  // Without the head: no module, no parameters named class_head.*, a zero loss.
  config.class_head = false;
  Vmrn plain(config);
  EXPECT_FALSE(plain->class_head());
  for (const auto& item : plain->named_parameters())
    EXPECT_NE(item.key().rfind("class_head.", 0), 0u) << item.key();
  const VmrnLoss p = plain->loss(batch);
  EXPECT_EQ(p.cls.item<double>(), 0.0);
  EXPECT_EQ(p.class_boxes, 0);
  try {
    plain->class_logits(out.maps, boxes);
    ADD_FAILURE() << "no throw";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "class_logits: the network has no class head (config class_head off)");
  }
}

// rescore: each detection's score becomes sqrt(score * q), q the class head's probability of its
// class, and the detections are sorted again; with a flipped map, q is the mean of the two
// passes. The head's last layer is set so that q is the same everywhere: 0.1, 0.2, 0.3, 0.4
// (background, classes 0, 1, 2).
TEST(ClassHead, RescoreTakesTheGeometricMeanAndSortsAgain) {
  NetConfig config = make_config("compact", 3, 64);
  config.class_head = true;
  torch::manual_seed(5);
  Vmrn net(config);
  net->eval();
  torch::NoGradGuard no_grad;
  torch::nn::Linear last{nullptr};
  for (const auto& m : net->class_head()->modules(false))
    if (auto linear = std::dynamic_pointer_cast<torch::nn::LinearImpl>(m))
      last = torch::nn::Linear(linear);
  ASSERT_TRUE(last);
  ASSERT_EQ(last->weight.size(0), 4);
  last->weight.zero_();
  last->bias.copy_(torch::log(torch::tensor({0.1f, 0.2f, 0.3f, 0.4f})));
  const std::vector<at::Tensor> maps = net->forward(torch::randn({2, 3, 64, 64})).maps;
  std::vector<at::Tensor> flipped_maps;
  for (const at::Tensor& m : maps) flipped_maps.push_back(m.flip({3}));
  Detections d;
  d.boxes = torch::tensor({0.1f, 0.1f, 0.5f, 0.5f, 0.2f, 0.3f, 0.9f, 0.8f, 0.0f, 0.0f, 1.0f, 1.0f})
                .view({3, 4});
  d.scores = torch::tensor({0.9f, 0.5f, 0.3f});
  d.labels = torch::tensor({0, 2, 1}, torch::kLong);
  Detections none;
  none.boxes = torch::zeros({0, 4});
  none.scores = torch::zeros({0});
  none.labels = torch::zeros({0}, torch::kLong);
  for (const bool flipped : {false, true}) {
    SCOPED_TRACE(flipped ? "with the flipped pass" : "one pass");
    const std::vector<Detections> r =
        net->rescore(maps, flipped ? flipped_maps : std::vector<at::Tensor>{}, {d, none});
    ASSERT_EQ(r.size(), 2u);
    // sqrt(0.9 * 0.2) = 0.424, sqrt(0.5 * 0.4) = 0.447, sqrt(0.3 * 0.3) = 0.3: 1, 0, 2.
    ASSERT_EQ(r[0].scores.size(0), 3);
    EXPECT_NEAR(r[0].scores[0].item<float>(), std::sqrt(0.5f * 0.4f), 1e-6);
    EXPECT_NEAR(r[0].scores[1].item<float>(), std::sqrt(0.9f * 0.2f), 1e-6);
    EXPECT_NEAR(r[0].scores[2].item<float>(), std::sqrt(0.3f * 0.3f), 1e-6);
    EXPECT_TRUE(torch::equal(r[0].labels, torch::tensor({2, 0, 1}, torch::kLong)));
    EXPECT_TRUE(torch::equal(r[0].boxes, d.boxes.index_select(0, torch::tensor({1, 0, 2}))));
    EXPECT_EQ(r[1].scores.size(0), 0);
  }
  // q taken at each box: with the trained layer back, the scores differ box by box, and the
  // mean with the flipped pass differs from one pass.
  last->weight.normal_(0, 1);
  const Detections one = net->rescore(maps, {}, {d, none})[0];
  const Detections two = net->rescore(maps, flipped_maps, {d, none})[0];
  EXPECT_FALSE(torch::allclose(one.scores, two.scores));
  const at::Tensor q = torch::softmax(net->class_logits(maps, {d.boxes, none.boxes}), 1);
  for (std::int64_t i = 0; i < 3; ++i) {
    const std::int64_t k = (one.labels == d.labels[i]).nonzero()[0][0].item<std::int64_t>();
    EXPECT_NEAR(one.scores[k].item<float>(),
                std::sqrt(d.scores[i].item<float>() *
                          q[i][d.labels[i].item<std::int64_t>() + 1].item<float>()),
                1e-6);
  }
  // Without the head, the detections as they are.
  config.class_head = false;
  Vmrn plain(config);
  const Detections same = plain->rescore(maps, {}, {d})[0];
  EXPECT_TRUE(torch::equal(same.scores, d.scores));
  EXPECT_TRUE(torch::equal(same.labels, d.labels));
}

// The class head as a second stage: pooled from the first two source maps (the shared map's 64
// channels and the stride-16 map's 128 stacked), through a 3x3 convolution of 128 channels; the
// logits depend on the second map only when it is pooled (without the top-down path, which
// carries the second map into the shared one); fewer maps, or more maps than the backbone has,
// are refused.
TEST(ClassHead, SecondStagePoolsFromTwoMapsThroughConvolutions) {
  NetConfig config = make_config("compact", 3, 64);
  config.class_head = true;
  config.top_down = false;
  const std::vector<at::Tensor> boxes{
      torch::tensor({0.1f, 0.1f, 0.5f, 0.5f, 0.2f, 0.3f, 0.9f, 0.8f}).view({2, 4}),
      torch::tensor({0.0f, 0.0f, 1.0f, 1.0f}).view({1, 4})};
  const at::Tensor images = torch::randn({2, 3, 64, 64});
  for (const auto& [maps, convs] : {std::pair{1, 0}, {2, 0}, {2, 1}, {1, 2}}) {
    SCOPED_TRACE(std::to_string(maps) + " maps, " + std::to_string(convs) + " convolutions");
    config.class_head_maps = maps;
    config.class_head_convs = convs;
    torch::manual_seed(6);
    Vmrn net(config);
    auto params = net->class_head()->named_parameters();
    const at::Tensor& in = params[convs > 0 ? "fc.0.weight" : "fc.1.weight"];
    if (convs > 0) {
      EXPECT_EQ(in.sizes(),
                (std::vector<std::int64_t>{ClassHeadImpl::kChannels, maps == 2 ? 192 : 64, 3, 3}));
      EXPECT_EQ(params["fc." + std::to_string(3 * convs + 1) + ".weight"].size(1),
                ClassHeadImpl::kChannels * 49);
    } else {
      EXPECT_EQ(in.size(1), (maps == 2 ? 192 : 64) * 49);
    }
    const VmrnOutput out = net->forward(images);
    const at::Tensor logits = net->class_logits(out.maps, boxes);
    ASSERT_EQ(logits.sizes(), (std::vector<std::int64_t>{3, 4}));
    const auto used = torch::autograd::grad({logits.sum()}, {out.maps[1]}, {}, true, false, true);
    EXPECT_EQ(used[0].defined() && used[0].abs().sum().item<double>() > 0, maps == 2);
    if (maps == 2) {
      try {
        net->class_logits({out.maps[0]}, boxes);
        ADD_FAILURE() << "no throw";
      } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "class_logits: the class head pools from 2 maps, 1 given");
      }
    }
  }
  config.class_head_maps = 7;
  try {
    Vmrn net(config);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "class_head_maps is in [1, 6], not 7");
  }
}

TEST(RelationData, OnlineDetectionsTakeTheGroundTruthTheyOverlapMost) {
  const at::Tensor gt =
      torch::tensor({0.1f, 0.1f, 0.5f, 0.5f, 0.3f, 0.3f, 0.7f, 0.7f, 0.6f, 0.0f, 0.9f, 0.3f})
          .view({3, 4});
  // Object 1 lies on 0, 2 apart (rows: 0 parent of 1).
  const at::Tensor relations =
      torch::tensor({0, 1, 3, 2, 0, 3, 3, 3, 0}, torch::kLong).view({3, 3});
  const at::Tensor dets = torch::tensor({0.31f, 0.3f,  0.7f,  0.72f,   // ~ gt 1
                                         0.1f,  0.12f, 0.5f,  0.5f,    // ~ gt 0
                                         0.32f, 0.28f, 0.69f, 0.7f,    // ~ gt 1 again
                                         0.0f,  0.8f,  0.2f,  1.0f,    // nothing
                                         0.35f, 0.35f, 0.55f, 0.55f})  // gt 0 and 1 a bit, < 0.5
                              .view({5, 4});
  const at::Tensor assigned = assign_detections(dets, gt, 0.5);
  EXPECT_TRUE(torch::equal(assigned, torch::tensor({1, 0, 1, -1, -1}, torch::kLong)));
  EXPECT_EQ(assign_detections(dets, gt, 0.0)[4].item<std::int64_t>(), 1);  // the larger IoU
  const RelationSamples s = online_relation_samples(dets, gt, relations, 0.5);
  ASSERT_EQ(s.boxes.size(0), 3);  // detections 0, 1, 2
  EXPECT_TRUE(torch::equal(s.gt, torch::tensor({1, 0, 1}, torch::kLong)));
  // Pairs of kept detections except (0, 2) and (2, 0), which map to the same ground truth.
  EXPECT_TRUE(
      torch::equal(s.pairs.reshape({-1}), torch::tensor({0, 1, 1, 0, 1, 2, 2, 1}, torch::kLong)));
  // (det 0 ~ gt 1, det 1 ~ gt 0): gt 1 is gt 0's child.
  EXPECT_TRUE(torch::equal(s.targets, torch::tensor({1, 0, 0, 1}, torch::kLong)));
  EXPECT_TRUE(torch::allclose(s.boxes[1], dets[1]));
  // No ground truth or no detection: nothing.
  EXPECT_EQ(
      online_relation_samples(dets, torch::zeros({0, 4}), torch::zeros({0, 0}, torch::kLong), 0.5)
          .pairs.size(0),
      0);
  const RelationSamples off = offline_relation_samples(gt, relations);
  EXPECT_EQ(off.pairs.size(0), 6);
  EXPECT_TRUE(torch::equal(off.targets, torch::tensor({0, 2, 1, 2, 2, 2}, torch::kLong)));
}

// Share of unordered ground-truth pairs whose averaged prediction is the true label.
double relation_accuracy_on_ground_truth(Vmrn& net, const Batch& batch) {
  net->eval();
  torch::NoGradGuard no_grad;
  const VmrnOutput out = net->forward(batch.images);
  const std::vector<at::Tensor> scores = net->relation_scores(out.shared(), batch.boxes);
  std::int64_t right = 0, all = 0;
  for (std::size_t b = 0; b < batch.size(); ++b) {
    const std::int64_t n = batch.boxes[b].size(0);
    std::int64_t row = 0;
    for (std::int64_t i = 0; i < n; ++i)
      for (std::int64_t j = i + 1; j < n; ++j, ++row) {
        const std::int64_t want = batch.relations[b][i][j].item<std::int64_t>() - 1;
        right += scores[b][row].argmax().item<std::int64_t>() == want ? 1 : 0;
        ++all;
      }
  }
  net->train();
  return all == 0 ? 0.0 : static_cast<double>(right) / static_cast<double>(all);
}

TEST(Vmrn, OverfitsEightSyntheticImagesToPerfectRelationsOnGroundTruth) {
  at::set_num_threads(1);
  const auto start = std::chrono::steady_clock::now();
  vmrd::testing::TempDir dir;
  vmrd::SynthOptions synth;
  synth.images = 8;
  synth.seed = 21;
  synth.width = 320;
  synth.height = 240;
  synth.threads = 2;
  vmrd::synthesize_dataset(dir / "ds", synth);
  vmrd::TensorExportOptions tensors;
  tensors.size = 128;
  vmrd::export_tensors(dir / "ds", dir / "t.h5", tensors);

  DataLoaderOptions options;
  options.batch_size = 8;
  options.shuffle = false;
  DataLoader loader(dir / "t.h5", options);
  const Batch batch = loader.next();
  ASSERT_EQ(batch.size(), 8u);
  std::int64_t pairs = 0, parents = 0;
  for (const at::Tensor& r : batch.relations) {
    pairs += r.size(0) * (r.size(0) - 1) / 2;
    parents += (r == 1).sum().item<std::int64_t>();
  }
  ASSERT_GT(parents, 0);  // the scenes have stacks, not only NONE pairs

  torch::manual_seed(0);
  Vmrn net(make_config("compact", static_cast<int>(loader.file().classes().size()), 128));
  torch::optim::Adam optimiser(net->parameters(), torch::optim::AdamOptions(2e-3));
  double accuracy = 0;
  int iterations = 0;
  for (int it = 1; it <= 400 && accuracy < 1.0; ++it) {
    optimiser.zero_grad();
    net->loss(batch).total.backward();
    optimiser.step();
    iterations = it;
    if (it % 10 == 0) accuracy = relation_accuracy_on_ground_truth(net, batch);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "overfit: " << pairs << " unordered pairs, accuracy " << accuracy << " after "
            << iterations << " iterations, " << seconds << " s\n";
  EXPECT_EQ(accuracy, 1.0);
}

}  // namespace
}  // namespace vmrn

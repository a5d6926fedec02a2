// Checkpoints: the config's text round trip, refusals, and a resumed run taking exactly the
// steps of the uninterrupted one (weights, batch-norm statistics, momentum, data position).
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "sample_tensors.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/checkpoint.hpp"
#include "vmrn/net/data_loader.hpp"

namespace vmrn {
namespace {

TEST(Checkpoint, ConfigTextRoundTripsExactly) {
  for (const std::string& name : config_names()) {
    SCOPED_TRACE(name);
    NetConfig c = make_config(name, 7, 300);
    c.mu = 0.25;
    c.min_sizes[2] = 0.1 + 0.2;  // not a short decimal
    c.relation_grad = false;
    c.online = false;
    c.aspect_ratios[0] = {2, 3};
    c.aspect_ratios[5] = {};
    c.online_max_detections = 4;
    c.lambda_by_pairs = true;
    c.assignment = "atss";
    c.atss_top_k = 4;
    c.detection_scores = "objectness";
    c.classes_per_box = 2;
    c.class_head_maps = 2;
    c.class_head_convs = 3;
    c.relation_context = 2;
    const NetConfig back = config_from_text(to_text(c));
    EXPECT_EQ(back, c) << to_text(back);
  }
}

TEST(Checkpoint, ConfigTextRefusesUnknownKeysAndBadValues) {
  const std::string good = to_text(make_config("compact", 3));
  const auto message = [](const std::string& text) {
    try {
      config_from_text(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(good + "colour blue\n"), "config line 48: unknown key 'colour'");
  EXPECT_EQ(message(good + "mu half\n"), "config line 48: bad value for 'mu': half");
  EXPECT_EQ(message(good + "online 2\n"), "config line 48: bad value for 'online': 2");
  EXPECT_EQ(message(good + "min_sizes 0.1 x\n"),
            "config line 48: bad value for 'min_sizes': 0.1 x");
  EXPECT_EQ(message(good + "assignment nearest\n"),
            "config line 48: 'assignment' is iou or atss, not 'nearest'");
  EXPECT_EQ(message(good + "atss_top_k 0\n"), "config line 48: 'atss_top_k' is in [1, 64], not 0");
  EXPECT_EQ(message(good + "detection_scores area\n"),
            "config line 48: 'detection_scores' is class or objectness, not 'area'");
  EXPECT_EQ(message(good + "classes_per_box 0\n"),
            "config line 48: 'classes_per_box' is at least 1, not 0");
  EXPECT_EQ(message(good + "class_head_maps 3\n"),
            "config line 48: 'class_head_maps' is in [1, 2], not 3");
  EXPECT_EQ(message(good + "class_head_convs -1\n"),
            "config line 48: 'class_head_convs' is in [0, 4], not -1");
  EXPECT_EQ(message(good + "relation_context 5\n"),
            "config line 48: 'relation_context' is in [0, 4], not 5");
  EXPECT_EQ(message("name compact\nimage_size 300\n"), "config: no 'num_classes' line");
}

// The spatial masks and the pair geometry are on in both configs; a config text from before
// them (no relation_masks or relation_geometry line) reads as a head without either, so that
// older checkpoints still load.
TEST(Checkpoint, ConfigTextWithoutMasksOrGeometryIsThePapersHead) {
  for (const std::string name : {"compact", "vgg16"}) {
    const NetConfig c = make_config(name, 3);
    EXPECT_TRUE(c.relation_masks);
    std::string text = to_text(c);
    EXPECT_NE(text.find("\nrelation_masks 1\n"), std::string::npos);
    EXPECT_TRUE(config_from_text(text).relation_masks);
    for (const std::string line : {"relation_masks 1\n", "relation_geometry 1\n"})
      text.erase(text.find(line), line.size());
    NetConfig old = c;
    old.relation_masks = false;
    old.relation_geometry = false;
    EXPECT_EQ(config_from_text(text), old);
  }
}

// compact has a top-down path and vgg16 none; a config text from before it (no top_down line)
// reads as none, so that older compact checkpoints still load.
TEST(Checkpoint, ConfigTextWithoutTopDownHasNone) {
  NetConfig c = make_config("compact", 3);
  std::string text = to_text(c);
  const std::string line = "top_down 1\n";
  ASSERT_NE(text.find("\n" + line), std::string::npos) << text;
  EXPECT_TRUE(config_from_text(text).top_down);
  text.erase(text.find(line), line.size());
  c.top_down = false;
  EXPECT_EQ(config_from_text(text), c);
  EXPECT_NE(to_text(make_config("vgg16", 3)).find("\ntop_down 0\n"), std::string::npos);
}

// The relation loss weighted by pairs (--lambda pairs) is off in both configs; its line reads
// back, and a config text from before it (no lambda_by_pairs line) has the fixed lambda.
TEST(Checkpoint, ConfigTextKeepsTheLambdaByPairs) {
  for (const std::string name : {"compact", "vgg16"}) {
    NetConfig c = make_config(name, 3);
    EXPECT_FALSE(c.lambda_by_pairs);
    EXPECT_EQ(c.lambda, 0.5);
    std::string text = to_text(c);
    const std::string line = "lambda_by_pairs 0\n";
    ASSERT_NE(text.find("\n" + line), std::string::npos) << text;
    c.lambda_by_pairs = true;
    EXPECT_NE(to_text(c).find("\nlambda_by_pairs 1\n"), std::string::npos);
    EXPECT_TRUE(config_from_text(to_text(c)).lambda_by_pairs);
    text.erase(text.find(line), line.size());
    c.lambda_by_pairs = false;
    EXPECT_EQ(config_from_text(text), c);
  }
}

// The class head (--class-head) is off in both configs; its line reads back, and a config text
// from before it (no class_head line) has none, so that older checkpoints still load.
TEST(Checkpoint, ConfigTextKeepsTheClassHead) {
  for (const char* name : {"compact", "vgg16"}) {
    SCOPED_TRACE(name);
    NetConfig c = make_config(name, 3);
    EXPECT_FALSE(c.class_head);
    std::string text = to_text(c);
    ASSERT_NE(text.find("\nclass_head 0\n"), std::string::npos) << text;
    text.erase(text.find("class_head 0\n"), std::string("class_head 0\n").size());
    EXPECT_EQ(config_from_text(text), c);
    c.class_head = true;
    EXPECT_EQ(config_from_text(to_text(c)), c);
    // The class head's detections in training; a text from before them (the first class head's
    // checkpoints) trained it on the online data's.
    EXPECT_EQ(c.class_score, 0.05);
    EXPECT_EQ(c.class_max_detections, 24);
    c.class_score = 0.25;
    c.class_max_detections = 7;
    EXPECT_EQ(config_from_text(to_text(c)), c);
    text = to_text(c);
    for (const std::string line : {"class_score 0.25\n", "class_max_detections 7\n"}) {
      ASSERT_NE(text.find("\n" + line), std::string::npos) << line << " in\n" << text;
      text.erase(text.find(line), line.size());
    }
    c.class_score = c.online_score;
    c.class_max_detections = c.online_max_detections;
    EXPECT_EQ(c.class_score, 0.5);
    EXPECT_EQ(c.class_max_detections, 10);
    EXPECT_EQ(config_from_text(text), c);
  }
}

// compact's backbone is in the text. One from before the stem and stride-8 width options (the
// last version's checkpoints) has the stem of 3x3 convolutions and 64 channels at stride 8; one
// from before stride16_convs also none after the stride-16 one; one from before the depth
// options also one convolution after each downsampling one up to the shared map. vgg16 has its
// own layers: off and 0, with or without the lines.
TEST(Checkpoint, ConfigTextWithoutTheBackboneOptionsIsTheEarlierCompact) {
  const auto without = [](std::string text, const std::vector<std::string>& lines) {
    for (const std::string& line : lines) {
      EXPECT_NE(text.find("\n" + line), std::string::npos) << line << " in\n" << text;
      if (text.find(line) != std::string::npos) text.erase(text.find(line), line.size());
    }
    return text;
  };
  NetConfig c = make_config("compact", 3);
  EXPECT_EQ(c.stride16_convs, 2);
  EXPECT_FALSE(c.patch_stem);
  EXPECT_EQ(c.stride8_channels, 64);
  c.patch_stem = true;
  c.stride4_convs = 2;
  c.stride8_convs = 5;
  c.stride16_convs = 4;
  c.stride8_channels = 80;
  const std::string text = to_text(c);
  EXPECT_EQ(config_from_text(text), c);
  std::vector<std::string> removed{"patch_stem 1\n", "stride8_channels 80\n"};
  c.patch_stem = false;
  c.stride8_channels = 64;
  EXPECT_EQ(config_from_text(without(text, removed)), c);
  removed.push_back("stride16_convs 4\n");
  c.stride16_convs = 0;
  EXPECT_EQ(config_from_text(without(text, removed)), c);
  removed.insert(removed.end(), {"stride4_convs 2\n", "stride8_convs 5\n"});
  c.stride4_convs = 1;
  c.stride8_convs = 1;
  EXPECT_EQ(config_from_text(without(text, removed)), c);
  const NetConfig vgg = make_config("vgg16", 3);
  EXPECT_EQ(vgg.stride4_convs, 0);
  EXPECT_EQ(vgg.stride8_convs, 0);
  EXPECT_EQ(vgg.stride16_convs, 0);
  EXPECT_FALSE(vgg.patch_stem);
  EXPECT_EQ(vgg.stride8_channels, 0);
  EXPECT_EQ(config_from_text(without(to_text(vgg), {"stride8_convs 0\n", "stride16_convs 0\n",
                                                    "patch_stem 0\n", "stride8_channels 0\n"})),
            vgg);
}

// The matching thresholds are in the text; one from before negative_iou has no neutral zone:
// negatives start at its match_iou.
TEST(Checkpoint, ConfigTextWithoutNegativeIouHasNoNeutralZone) {
  NetConfig c = make_config("vgg16", 3);
  EXPECT_EQ(c.match_iou, 0.5);
  EXPECT_EQ(c.negative_iou, 0.5);
  c.match_iou = 0.6;
  c.negative_iou = 0.35;
  std::string text = to_text(c);
  ASSERT_NE(text.find("\nmatch_iou 0.59999999999999998\n"), std::string::npos) << text;
  ASSERT_NE(text.find("\nnegative_iou 0.34999999999999998\n"), std::string::npos) << text;
  EXPECT_EQ(config_from_text(text), c);
  const std::string line = "negative_iou 0.34999999999999998\n";
  text.erase(text.find(line), line.size());
  c.negative_iou = 0.6;
  EXPECT_EQ(config_from_text(text), c);
}

struct Steps {
  std::vector<double> losses;
  std::vector<at::Tensor> parameters;
};

torch::optim::SGDOptions sgd() {
  return torch::optim::SGDOptions(0.01).momentum(0.9).nesterov(true).weight_decay(5e-4);
}

// `steps` optimiser steps on the loader's next batches.
void train(Vmrn& net, torch::optim::Optimizer& optimiser, DataLoader& loader, int steps,
           Steps* run) {
  net->train();
  for (int k = 0; k < steps; ++k) {
    optimiser.zero_grad();
    const VmrnLoss loss = net->loss(loader.next());
    loss.total.backward();
    optimiser.step();
    if (run) run->losses.push_back(loss.total.item<double>());
  }
  if (run)
    for (const at::Tensor& p : net->parameters()) run->parameters.push_back(p.detach().clone());
}

TEST(Checkpoint, ResumeTakesExactlyTheSameNextSteps) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  DataLoaderOptions options;
  options.batch_size = 2;
  options.augment = true;
  options.seed = 4;
  const int classes = static_cast<int>(vmrd::TensorFile(dir / "t.h5").classes().size());

  // The uninterrupted run: 3 steps, a checkpoint, 2 more.
  torch::manual_seed(0);
  Vmrn a(make_config("compact", classes, 64));
  torch::optim::SGD a_opt(a->parameters(), sgd());
  DataLoader a_data(dir / "t.h5", options);
  train(a, a_opt, a_data, 3, nullptr);
  const TrainState saved{3, a_data.epoch(), a_data.position(), options.seed};
  save_checkpoint(dir / "ckpt.pt", *a, a_opt, saved);
  Steps want;
  train(a, a_opt, a_data, 2, &want);

  // Resumed: another initialisation, overwritten by the checkpoint.
  const NetConfig config = read_checkpoint_config(dir / "ckpt.pt");
  EXPECT_EQ(config, a->config());
  torch::manual_seed(123);
  Vmrn b(config);
  torch::optim::SGD b_opt(b->parameters(), sgd());
  const TrainState state = load_checkpoint(dir / "ckpt.pt", *b, b_opt);
  EXPECT_EQ(state, saved);
  DataLoader b_data(dir / "t.h5", options);
  b_data.seek(state.epoch, state.position);
  Steps got;
  train(b, b_opt, b_data, 2, &got);
  EXPECT_EQ(got.losses, want.losses);
  ASSERT_EQ(got.parameters.size(), want.parameters.size());
  for (std::size_t k = 0; k < want.parameters.size(); ++k)
    EXPECT_TRUE(torch::equal(got.parameters[k], want.parameters[k])) << "parameter " << k;
  const auto a_buffers = a->buffers(), b_buffers = b->buffers();
  for (std::size_t k = 0; k < a_buffers.size(); ++k)
    EXPECT_TRUE(torch::equal(a_buffers[k], b_buffers[k])) << "buffer " << k;

  // The optimiser's state matters: the same weights with a fresh optimiser step elsewhere.
  torch::manual_seed(5);
  Vmrn c(config);
  torch::optim::SGD c_opt(c->parameters(), sgd());
  load_checkpoint(dir / "ckpt.pt", *c, c_opt);
  torch::optim::SGD fresh(c->parameters(), sgd());
  DataLoader c_data(dir / "t.h5", options);
  c_data.seek(state.epoch, state.position);
  Steps other;
  train(c, fresh, c_data, 2, &other);
  EXPECT_EQ(other.losses.front(), want.losses.front());  // the first loss precedes any step
  bool differs = false;
  for (std::size_t k = 0; k < want.parameters.size(); ++k)
    differs = differs || !torch::equal(other.parameters[k], want.parameters[k]);
  EXPECT_TRUE(differs);
}

// The averaged weights (--ema) are kept beside the trained ones: load_checkpoint restores both,
// load_weights picks them by Weights, and a checkpoint without them says so.
TEST(Checkpoint, KeepsTheAveragedWeightsBesideTheTrainedOnes) {
  vmrd::testing::TempDir dir;
  const NetConfig config = make_config("compact", 3, 64);
  torch::manual_seed(1);
  Vmrn trained(config);
  torch::manual_seed(2);
  Vmrn averaged(config);
  torch::optim::SGD opt(trained->parameters(), sgd());
  save_checkpoint(dir / "with.pt", *trained, opt, {7, 0, 0, 1}, averaged.get());
  save_checkpoint(dir / "without.pt", *trained, opt, {7, 0, 0, 1});
  EXPECT_TRUE(has_averaged_weights(dir / "with.pt"));
  EXPECT_FALSE(has_averaged_weights(dir / "without.pt"));
  const auto same = [](VmrnImpl& a, VmrnImpl& b) {
    const auto pa = a.parameters(), pb = b.parameters();
    for (std::size_t k = 0; k < pa.size(); ++k)
      if (!torch::equal(pa[k], pb[k])) return false;
    return true;
  };
  ASSERT_FALSE(same(*trained, *averaged));
  const auto loaded = [&](const char* file, Weights which) {
    torch::manual_seed(3);
    Vmrn net(config);
    load_weights(dir / file, *net, which);
    return net;
  };
  EXPECT_TRUE(same(*loaded("with.pt", Weights::best), *averaged));
  EXPECT_TRUE(same(*loaded("with.pt", Weights::averaged), *averaged));
  EXPECT_TRUE(same(*loaded("with.pt", Weights::trained), *trained));
  EXPECT_TRUE(same(*loaded("without.pt", Weights::best), *trained));
  try {
    loaded("without.pt", Weights::averaged);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "without.pt").string() +
                  ": the checkpoint holds no averaged weights (a run without --ema)");
  }

  torch::manual_seed(4);
  Vmrn net(config), average(config);
  torch::optim::SGD net_opt(net->parameters(), sgd());
  EXPECT_EQ(load_checkpoint(dir / "with.pt", *net, net_opt, average.get()),
            (TrainState{7, 0, 0, 1}));
  EXPECT_TRUE(same(*net, *trained));
  EXPECT_TRUE(same(*average, *averaged));
  EXPECT_THROW(load_checkpoint(dir / "without.pt", *net, net_opt, average.get()),
               std::runtime_error);
  load_checkpoint(dir / "without.pt", *net, net_opt);  // a run without the average
}

TEST(Checkpoint, RefusesOtherFilesAndOtherConfigs) {
  vmrd::testing::TempDir dir;
  vmrd::testing::write_text(dir / "not.pt", "hello\n");
  try {
    read_checkpoint_config(dir / "not.pt");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "not.pt").string() + ": not a vmrn checkpoint");
  }
  Vmrn net(make_config("compact", 3, 64));
  torch::optim::SGD opt(net->parameters(), sgd());
  save_checkpoint(dir / "c.pt", *net, opt, {});
  EXPECT_FALSE(std::filesystem::exists(dir / "c.pt.tmp"));
  Vmrn other(make_config("compact", 4, 64));
  torch::optim::SGD other_opt(other->parameters(), sgd());
  EXPECT_THROW(load_checkpoint(dir / "c.pt", *other, other_opt), std::runtime_error);
}

}  // namespace
}  // namespace vmrn

// The training loop: the run folder's files, the warm-up and schedule, and a run stopped and
// resumed ending exactly where the uninterrupted run ends.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sample_tensors.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/checkpoint.hpp"
#include "vmrn/net/trainer.hpp"
#include "vmrn/net/weight_average.hpp"

namespace vmrn {
namespace {

std::vector<nlohmann::json> read_log(const std::filesystem::path& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// A run folder's options, as train() wrote them.
nlohmann::json train_json(const std::filesystem::path& run) {
  std::ifstream in(run / "train.json");
  return nlohmann::json::parse(in);
}

std::vector<at::Tensor> checkpoint_parameters(const std::filesystem::path& path) {
  Vmrn net(read_checkpoint_config(path));
  torch::optim::SGD opt(net->parameters(), torch::optim::SGDOptions(0.1).momentum(0.9));
  load_checkpoint(path, *net, opt);
  return net->parameters();
}

// What train() says when it refuses `bad` (run in dir / "refused"): its invalid_argument's
// message, or "no error".
std::string refusal(TrainOptions bad, const vmrd::testing::TempDir& dir) {
  bad.out = dir / "refused";
  try {
    train(bad);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// A run keeps its class names (classes.txt, the training tensors' list): what predictions on
// plain pictures name their detections by. A run folder without it (from before) falls back to
// the training tensors train.json names; without those either, the error says so.
TEST(Trainer, RunKeepsItsClassNames) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  TrainOptions o;
  o.data = dir / "t.h5";
  o.out = dir / "run";
  o.iterations = 1;
  o.batch_size = 2;
  o.threads = 1;
  train(o);
  const std::vector<std::string> classes = vmrd::TensorFile(dir / "t.h5").classes();
  EXPECT_EQ(vmrd::read_class_file(o.out / "classes.txt"), classes);
  EXPECT_EQ(run_classes(o.out), classes);
  std::filesystem::remove(o.out / "classes.txt");
  EXPECT_EQ(run_classes(o.out), classes);
  o.resume = true;  // a resume writes it again
  o.iterations = 2;
  train(o);
  EXPECT_EQ(vmrd::read_class_file(o.out / "classes.txt"), classes);
  std::filesystem::remove(o.out / "classes.txt");
  std::filesystem::rename(dir / "t.h5", dir / "moved.h5");
  try {
    run_classes(o.out);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(o.out.string() +
                          ": no classes.txt, and the class list of its training "
                          "tensors cannot be read (" +
                          std::filesystem::absolute(dir / "t.h5").string() + "): ",
                      0),
              0u)
        << m;
  }
}

TEST(Trainer, ResumedRunEndsExactlyWhereTheUninterruptedOneEnds) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  TrainOptions o;
  o.data = std::filesystem::relative(dir / "t.h5");  // relative: train.json makes it absolute
  ASSERT_TRUE(o.data.is_relative());
  o.out = dir / "whole";
  o.iterations = 4;
  o.batch_size = 2;
  o.checkpoint_every = 2;
  o.threads = 1;
  o.seed = 6;
  o.warmup = 1;
  o.lr_steps = {3};
  std::vector<std::int64_t> seen;
  o.progress = [&](const TrainProgress& p) { seen.push_back(p.iteration); };
  EXPECT_EQ(train(o).iterations, 4);
  EXPECT_EQ(seen, (std::vector<std::int64_t>{1, 2, 3, 4}));
  EXPECT_TRUE(std::filesystem::exists(o.out / "train.json"));
  // The data path is stored absolute, so that --resume works from any working directory.
  EXPECT_TRUE(std::filesystem::path(train_json(o.out).at("data").get<std::string>()).is_absolute());
  EXPECT_THROW(train(o), std::runtime_error);  // the folder holds a run

  TrainOptions first = o;
  first.out = dir / "split";
  first.iterations = 2;
  first.progress = nullptr;
  train(first);
  // Pretend the interrupted run went on past its checkpoint: those lines are dropped on resume.
  std::ofstream(first.out / "metrics.jsonl", std::ios::app)
      << R"({"iteration": 3, "loss": 99, "seconds": 1})"
      << "\n"
      << R"({"iteration": 4, "lo)";  // and was killed in the middle of a line
  TrainOptions resume = first;
  resume.iterations = 4;
  resume.resume = true;
  resume.lr = 123;  // ignored: a resumed run keeps its own options
  EXPECT_EQ(train(resume).iterations, 4);

  const auto whole = read_log(o.out / "metrics.jsonl");
  const auto split = read_log(first.out / "metrics.jsonl");
  ASSERT_EQ(whole.size(), 4u);
  ASSERT_EQ(split.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(split[k]["iteration"], whole[k]["iteration"]);
    EXPECT_EQ(split[k]["loss"], whole[k]["loss"]);
    EXPECT_EQ(split[k]["lr"], whole[k]["lr"]);
    EXPECT_EQ(split[k]["offline_pairs"], whole[k]["offline_pairs"]);
  }
  EXPECT_EQ(whole[0]["offline_pairs"], 0);  // the warm-up trains the detector only
  EXPECT_GT(whole[1]["offline_pairs"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(whole[2]["lr"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(whole[3]["lr"].get<double>(), 0.01 * 0.1);  // the step at iteration 3
  EXPECT_GE(split[3]["seconds"].get<double>(), split[1]["seconds"].get<double>());

  const auto a = checkpoint_parameters(o.out / "checkpoint.pt");
  const auto b = checkpoint_parameters(first.out / "checkpoint.pt");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_TRUE(torch::equal(a[k], b[k])) << "parameter " << k;
}

// With a validation file: the metrics after every epoch and at the end of each call, in
// val.jsonl, the curves redrawn; a resume drops the lines after its checkpoint.
TEST(Trainer, ValidatesEveryEpochAndAtTheEnd) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  const std::size_t images = vmrd::TensorFile(dir / "t.h5").size();
  ASSERT_EQ(images, 8u);
  TrainOptions o;
  o.data = dir / "t.h5";
  o.val = dir / "t.h5";
  o.out = dir / "run";
  o.iterations = 5;
  o.batch_size = 4;  // 2 iterations an epoch
  o.checkpoint_every = 100;
  o.threads = 1;
  o.seed = 2;
  std::vector<std::pair<std::int64_t, std::size_t>> seen;
  o.validated = [&](const ValidationResult& v) {
    seen.emplace_back(v.iteration, v.epoch);
    EXPECT_EQ(v.images, images);
  };
  train(o);
  // Epochs end at iterations 2 and 4; the call ends at 5, in the third epoch.
  EXPECT_EQ(seen, (std::vector<std::pair<std::int64_t, std::size_t>>{{2, 1}, {4, 2}, {5, 2}}));
  auto lines = read_log(o.out / "val.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  for (const char* key : {"iteration", "epoch", "seconds", "images", "mAP", "rel_accuracy",
                          "obj_recall", "obj_precision", "img_accuracy"})
    EXPECT_TRUE(lines[0].contains(key)) << key;
  EXPECT_EQ(lines[2]["iteration"], 5);
  EXPECT_EQ(lines[2]["images"], 8);
  EXPECT_EQ(lines[2]["weights"], "trained");  // no --ema
  const cv::Mat curves = cv::imread((o.out / "curves.png").string());
  EXPECT_FALSE(curves.empty());
  EXPECT_TRUE(std::filesystem::path(train_json(o.out).at("val").get<std::string>()).is_absolute());

  // A line past the checkpoint (iteration 5) is dropped on resume; the resumed call validates at
  // the end of the third epoch (6) only.
  std::ofstream(o.out / "val.jsonl", std::ios::app) << R"({"iteration": 7, "epoch": 3})"
                                                    << "\n";
  TrainOptions resume = o;
  resume.val.clear();  // the run's own validation file is kept
  resume.iterations = 6;
  resume.resume = true;
  seen.clear();
  train(resume);
  EXPECT_EQ(seen, (std::vector<std::pair<std::int64_t, std::size_t>>{{6, 3}}));
  lines = read_log(o.out / "val.jsonl");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[3]["iteration"], 6);
}

// --lr-decay-at: the rate falls at fractions of the iteration bound, or of the time bound.
TEST(Trainer, DecaysTheRateAtFractionsOfTheRun) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  TrainOptions o;
  o.data = dir / "t.h5";
  o.out = dir / "iters";
  o.iterations = 4;
  o.batch_size = 2;
  o.threads = 1;
  o.lr_decay_at = {0.5, 0.75};
  train(o);
  const auto lines = read_log(o.out / "metrics.jsonl");
  ASSERT_EQ(lines.size(), 4u);
  // Iteration k (1-based) runs with (k - 1) / 4 of the run done.
  EXPECT_DOUBLE_EQ(lines[0]["lr"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(lines[1]["lr"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(lines[2]["lr"].get<double>(), 0.01 * 0.1);
  EXPECT_DOUBLE_EQ(lines[3]["lr"].get<double>(), 0.01 * 0.1 * 0.1);
  {
    const nlohmann::json options = train_json(o.out);
    EXPECT_EQ(options.at("lr_decay_at"), nlohmann::json::parse("[0.5, 0.75]"));
    EXPECT_EQ(options.at("masks"), true);
    EXPECT_EQ(options.at("top_down"), true);
  }

  // Under a time bound (6 s): the first iterations start before half of it, the last after.
  o.out = dir / "minutes";
  o.iterations = 0;
  o.minutes = 0.1;
  o.lr_decay_at = {0.5};
  train(o);
  const auto timed = read_log(o.out / "metrics.jsonl");
  ASSERT_GE(timed.size(), 2u);
  EXPECT_DOUBLE_EQ(timed.front()["lr"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(timed.back()["lr"].get<double>(), 0.001);

  o.lr_decay_at = {0.7, 1.5};
  EXPECT_EQ(refusal(o, dir), "train: --lr-decay-at fractions are in (0, 1), not 1.5");
  o.lr_decay_at = {0.7};
  o.lr_steps = {100};
  EXPECT_EQ(refusal(o, dir), "train: --lr-steps and --lr-decay-at do not go together");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// One step on 4 images of the sample tensors in `dir`, without augmentation: the same batch and
// initial weights in every run of a test.
TrainOptions one_step(const vmrd::testing::TempDir& dir) {
  TrainOptions o;
  o.data = vmrd::testing::sample_tensors(dir);
  o.iterations = 1;
  o.batch_size = 4;
  o.threads = 1;
  o.seed = 3;
  o.augment = false;
  return o;
}

// Makes `run` look like a run folder from before some options: its train.json without `keys`.
void forget_options(const std::filesystem::path& run, const std::vector<std::string>& keys) {
  nlohmann::json options = train_json(run);
  for (const std::string& key : keys) ASSERT_EQ(options.erase(key), 1u) << key;
  std::ofstream(run / "train.json") << options.dump();
}

// --no-top-down: the checkpoint's config has no top-down path, and a resume keeps it so, as it
// does for a run folder from before the option (no "top_down" in train.json).
TEST(Trainer, NoTopDownRunsAndResumesWithoutThePath) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  for (const bool top_down : {true, false}) {
    SCOPED_TRACE(top_down ? "top-down" : "--no-top-down");
    o.out = dir / (top_down ? "on" : "off");
    o.top_down = top_down;
    o.iterations = 1;
    o.resume = false;
    train(o);
    EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").top_down, top_down);
    o.iterations = 2;
    o.resume = true;
    o.top_down = true;  // ignored: a resumed run keeps its own options
    EXPECT_EQ(train(o).iterations, 2);
    EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").top_down, top_down);
  }
  // An older run folder: train.json without "top_down", a checkpoint without the path.
  forget_options(dir / "off", {"top_down"});
  o.out = dir / "off";
  o.iterations = 3;
  EXPECT_EQ(train(o).iterations, 3);
  EXPECT_FALSE(read_checkpoint_config(o.out / "checkpoint.pt").top_down);
}

// --class-head: train.json and the checkpoint's config hold it and its detections' thresholds,
// each metrics line has the class head's loss and box count, a resume keeps the head, a run
// folder from before the option (no "class_head" in train.json) resumes without one, and one of
// the first class head (no thresholds) with the online data's. Thresholds out of range are
// refused.
TEST(Trainer, ClassHeadRunsLogsItsLossAndResumes) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  for (const bool head : {true, false}) {
    SCOPED_TRACE(head ? "--class-head" : "none");
    o.out = dir / (head ? "on" : "off");
    o.class_head = head;
    o.iterations = 1;
    o.resume = false;
    train(o);
    EXPECT_EQ(train_json(o.out).at("class_head"), head);
    EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").class_head, head);
    // The class head's detections: the config's unless given, kept in both files.
    EXPECT_EQ(train_json(o.out).at("class_score"), 0.05);
    EXPECT_EQ(train_json(o.out).at("class_max_detections"), 24);
    EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").class_score, 0.05);
    EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").class_max_detections, 24);
    o.iterations = 2;
    o.resume = true;
    o.class_head = !head;  // ignored: a resumed run keeps its own options
    EXPECT_EQ(train(o).iterations, 2);
    EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").class_head, head);
    const auto lines = read_log(o.out / "metrics.jsonl");
    ASSERT_EQ(lines.size(), 2u);
    for (const auto& line : lines) {
      EXPECT_EQ(line.contains("class"), head);
      if (head) {
        EXPECT_GT(line.at("class").get<double>(), 0.0);
        // At least the four images' ground-truth boxes.
        EXPECT_GE(line.at("class_boxes").get<std::int64_t>(), 4);
      }
    }
  }
  forget_options(dir / "off", {"class_head"});
  o.out = dir / "off";
  o.iterations = 3;
  EXPECT_EQ(train(o).iterations, 3);
  EXPECT_FALSE(read_checkpoint_config(o.out / "checkpoint.pt").class_head);
  // A class-head run from before its own detections trained it on the online data's (0.5, 10):
  // its train.json has no keys for them, and it resumes with those.
  o.out = dir / "first";
  o.class_head = true;
  o.class_score = 0.5;
  o.class_max_detections = 10;
  o.iterations = 1;
  o.resume = false;
  train(o);
  forget_options(o.out, {"class_score", "class_max_detections"});
  o.class_score.reset();
  o.class_max_detections.reset();
  o.iterations = 2;
  o.resume = true;
  EXPECT_EQ(train(o).iterations, 2);
  const NetConfig first = read_checkpoint_config(o.out / "checkpoint.pt");
  EXPECT_EQ(first.class_score, 0.5);
  EXPECT_EQ(first.class_max_detections, 10);
  // Values out of range are refused before anything is written.
  o.resume = false;
  o.class_score = 1.5;
  EXPECT_EQ(refusal(o, dir), "train: class_score is in [0, 1], not 1.5");
  o.class_score = -0.1;
  EXPECT_EQ(refusal(o, dir), "train: class_score is in [0, 1], not -0.1");
  o.class_score = 0.05;
  o.class_max_detections = 0;
  EXPECT_EQ(refusal(o, dir), "train: class_max_detections is at least 1, not 0");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// The class head's second stage (--class-head-maps, --class-head-convs), the relation context
// (--relation-context) and the thin default boxes (--thin-boxes): kept in train.json and the
// checkpoint's config, trained (the loss finite, the new parameters moved), kept on resume; a run
// folder from before them (no keys) resumes as the first class head with pairs judged alone; values
// out of range refused.
TEST(Trainer, SecondStageAndRelationContextAreKeptInTheRunAndChecked) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.class_head = true;
  o.out = dir / "staged";
  o.class_head_maps = 2;
  o.class_head_convs = 1;
  o.relation_context = 1;
  train(o);
  const auto stored = [](const std::filesystem::path& run) {
    const nlohmann::json j = train_json(run);
    const NetConfig c = read_checkpoint_config(run / "checkpoint.pt");
    return std::vector<int>{j.at("class_head_maps").get<int>(),
                            j.at("class_head_convs").get<int>(),
                            j.at("relation_context").get<int>(),
                            c.class_head_maps,
                            c.class_head_convs,
                            c.relation_context};
  };
  EXPECT_EQ(stored(o.out), (std::vector<int>{2, 1, 1, 2, 1, 1}));
  // The new layers' weights, by name, as the checkpoint holds them.
  const auto new_layers = [](const std::filesystem::path& path) {
    Vmrn net(read_checkpoint_config(path));
    torch::optim::SGD opt(net->parameters(), torch::optim::SGDOptions(0.1));
    load_checkpoint(path, *net, opt);
    std::vector<at::Tensor> weights;
    for (const auto& p : net->named_parameters())
      if (p.key() == "class_head.fc.0.weight" || p.key() == "relation.context.appearance.weight" ||
          p.key() == "relation.context_subject.weight")
        weights.push_back(p.value().clone());
    return weights;
  };
  const std::vector<at::Tensor> before = new_layers(o.out / "checkpoint.pt");
  ASSERT_EQ(before.size(), 3u);
  TrainOptions resumed = o;
  resumed.iterations = 2;
  resumed.resume = true;
  resumed.class_head_maps = 1;  // ignored: a resumed run keeps its own options
  resumed.relation_context = 0;
  EXPECT_EQ(train(resumed).iterations, 2);
  EXPECT_EQ(stored(o.out), (std::vector<int>{2, 1, 1, 2, 1, 1}));
  const std::vector<at::Tensor> after = new_layers(o.out / "checkpoint.pt");
  ASSERT_EQ(after.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_FALSE(torch::equal(before[k], after[k])) << k;
  for (const auto& line : read_log(o.out / "metrics.jsonl"))
    EXPECT_TRUE(std::isfinite(line.at("loss").get<double>()));

  o.out = dir / "older";
  o.class_head_maps = 1;
  o.class_head_convs = 0;
  o.relation_context = 0;
  train(o);
  forget_options(o.out, {"class_head_maps", "class_head_convs", "relation_context", "thin_boxes"});
  resumed.out = o.out;
  EXPECT_EQ(train(resumed).iterations, 2);
  const NetConfig old = read_checkpoint_config(o.out / "checkpoint.pt");
  EXPECT_EQ(std::vector<int>({old.class_head_maps, old.class_head_convs, old.relation_context}),
            (std::vector<int>{1, 0, 0}));

  // --thin-boxes: 3 and 4 join every map's aspect ratios (eight boxes a cell), kept on resume;
  // the older run has the config's.
  EXPECT_EQ(old.aspect_ratios, make_config("compact", 1).aspect_ratios);
  EXPECT_FALSE(train_json(dir / "staged").at("thin_boxes").get<bool>());
  o.out = dir / "thin";
  o.thin_boxes = true;
  train(o);
  EXPECT_TRUE(train_json(o.out).at("thin_boxes").get<bool>());
  const NetConfig thin = read_checkpoint_config(o.out / "checkpoint.pt");
  for (std::size_t k = 0; k < thin.aspect_ratios.size(); ++k) {
    EXPECT_EQ(thin.aspect_ratios[k], (std::vector<int>{2, 3, 4})) << k;
    EXPECT_EQ(thin.boxes_per_cell(k), 8);
  }
  resumed.out = o.out;
  resumed.thin_boxes = false;  // ignored
  EXPECT_EQ(train(resumed).iterations, 2);
  EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").aspect_ratios, thin.aspect_ratios);
  o.thin_boxes = false;

  o.class_head_maps = 3;
  EXPECT_EQ(refusal(o, dir), "train: --class-head-maps is in [1, 2], not 3");
  o.class_head_maps = 1;
  o.class_head_convs = 5;
  EXPECT_EQ(refusal(o, dir), "train: --class-head-convs is in [0, 4], not 5");
  o.class_head_convs = 0;
  o.relation_context = -1;
  EXPECT_EQ(refusal(o, dir), "train: --relation-context is in [0, 4], not -1");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// --match-iou and --negative-iou: train.json holds the values used (the config's when not
// given), the checkpoint's config has them, a resume keeps them, and a run folder from before
// the options (no keys in train.json) matches as SSD does. Values outside their ranges are
// refused before anything is written.
TEST(Trainer, MatchingThresholdsAreKeptInTheRunAndChecked) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  const auto stored = [](const std::filesystem::path& run) {
    const nlohmann::json j = train_json(run);
    const NetConfig c = read_checkpoint_config(run / "checkpoint.pt");
    return std::vector<double>{j.at("match_iou").get<double>(), j.at("negative_iou").get<double>(),
                               c.match_iou, c.negative_iou};
  };
  o.out = dir / "default";
  train(o);
  EXPECT_EQ(stored(o.out), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));

  o.out = dir / "lower";  // --match-iou alone: no neutral zone
  o.match_iou = 0.4;
  train(o);
  EXPECT_EQ(stored(o.out), (std::vector<double>{0.4, 0.4, 0.4, 0.4}));

  o.out = dir / "zone";
  o.match_iou = 0.5;
  o.negative_iou = 0.4;
  train(o);
  EXPECT_EQ(stored(o.out), (std::vector<double>{0.5, 0.4, 0.5, 0.4}));
  TrainOptions resumed = o;
  resumed.iterations = 2;
  resumed.resume = true;
  resumed.match_iou.reset();  // ignored: a resumed run keeps its own options
  resumed.negative_iou = 0.1;
  EXPECT_EQ(train(resumed).iterations, 2);
  EXPECT_EQ(stored(o.out), (std::vector<double>{0.5, 0.4, 0.5, 0.4}));

  // An older run folder: no keys in train.json.
  forget_options(dir / "default", {"match_iou", "negative_iou"});
  resumed.out = dir / "default";
  EXPECT_EQ(train(resumed).iterations, 2);
  const NetConfig old = read_checkpoint_config(dir / "default" / "checkpoint.pt");
  EXPECT_EQ(old.match_iou, 0.5);
  EXPECT_EQ(old.negative_iou, 0.5);

  o.negative_iou.reset();
  o.match_iou = 0.0;
  EXPECT_EQ(refusal(o, dir), "train: --match-iou is in (0, 1], not 0");
  o.match_iou = 1.5;
  EXPECT_EQ(refusal(o, dir), "train: --match-iou is in (0, 1], not 1.5");
  o.match_iou = 0.5;
  o.negative_iou = 0.6;
  EXPECT_EQ(refusal(o, dir), "train: --negative-iou is in [0, 0.5] (--match-iou), not 0.6");
  o.negative_iou = -0.1;
  EXPECT_EQ(refusal(o, dir), "train: --negative-iou is in [0, 0.5] (--match-iou), not -0.1");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// The backbone options (--stride4-convs, --stride8-convs, --stride16-convs, --stem and
// --stride8-channels): train.json holds the values used (compact's when not given), the
// checkpoint's config has them, and a resume keeps them. Older compact run folders resume with
// their own backbone: one from before every option (no keys in train.json) with 1, 1 and 0
// convolutions, the stem of 3x3 convolutions and 64 channels at stride 8; one from before
// --stride16-convs with 0 there; the last version's with that stem and 64 channels.
TEST(Trainer, BackboneOptionsAreKeptInTheRunAndChecked) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  // stride4_convs, stride8_convs, stride16_convs, patch_stem, stride8_channels.
  const auto set = [](TrainOptions& t, const std::vector<int>& v) {
    t.stride4_convs = v[0];
    t.stride8_convs = v[1];
    t.stride16_convs = v[2];
    t.patch_stem = v[3] == 1;
    t.stride8_channels = v[4];
  };
  const auto in_checkpoint = [](const std::filesystem::path& run) {
    const NetConfig c = read_checkpoint_config(run / "checkpoint.pt");
    return std::vector<int>{c.stride4_convs, c.stride8_convs, c.stride16_convs,
                            c.patch_stem ? 1 : 0, c.stride8_channels};
  };
  // ... and the same in train.json.
  const auto stored = [&](const std::filesystem::path& run) {
    const nlohmann::json j = train_json(run);
    const std::vector<int> in_config = in_checkpoint(run);
    EXPECT_EQ(
        (std::vector<int>{j.at("stride4_convs").get<int>(), j.at("stride8_convs").get<int>(),
                          j.at("stride16_convs").get<int>(), j.at("patch_stem").get<bool>() ? 1 : 0,
                          j.at("stride8_channels").get<int>()}),
        in_config)
        << run;
    return in_config;
  };
  const NetConfig compact = make_config("compact", 1);
  o.out = dir / "default";
  train(o);
  EXPECT_EQ(stored(o.out),
            (std::vector<int>{compact.stride4_convs, compact.stride8_convs, compact.stride16_convs,
                              compact.patch_stem ? 1 : 0, compact.stride8_channels}));
  EXPECT_EQ(stored(o.out), (std::vector<int>{0, 3, 2, 0, 64}));

  o.out = dir / "deeper";
  set(o, {2, 4, 3, 1, 40});
  train(o);
  EXPECT_EQ(stored(o.out), (std::vector<int>{2, 4, 3, 1, 40}));
  TrainOptions resumed = o;
  resumed.iterations = 2;
  resumed.resume = true;
  // Ignored: a resumed run keeps its own options.
  resumed.stride4_convs.reset();
  resumed.stride8_convs = 0;
  resumed.stride16_convs = 1;
  resumed.patch_stem = false;
  resumed.stride8_channels = 64;
  EXPECT_EQ(train(resumed).iterations, 2);
  EXPECT_EQ(stored(o.out), (std::vector<int>{2, 4, 3, 1, 40}));

  // Older compact run folders, trained with their backbone and their keys then taken out of
  // train.json.
  const std::vector<std::string> last_keys{"patch_stem", "stride8_channels"};
  std::vector<std::string> before16 = last_keys;
  before16.push_back("stride16_convs");
  std::vector<std::string> old = before16;
  old.insert(old.end(), {"stride4_convs", "stride8_convs"});
  for (const auto& [name, keys, expected] :
       {std::tuple{"old", old, std::vector<int>{1, 1, 0, 0, 64}},
        {"before16", before16, std::vector<int>{0, 3, 0, 0, 64}},
        {"last", last_keys, std::vector<int>{0, 3, 2, 0, 64}}}) {
    o.out = dir / name;
    set(o, expected);
    train(o);
    forget_options(o.out, keys);
    resumed.out = o.out;
    EXPECT_EQ(train(resumed).iterations, 2) << name;
    EXPECT_EQ(in_checkpoint(o.out), expected) << name;
  }

  o.stride4_convs = 17;
  EXPECT_EQ(refusal(o, dir), "train: --stride4-convs is in [0, 16], not 17");
  o.stride4_convs.reset();
  o.stride8_convs = -1;
  EXPECT_EQ(refusal(o, dir), "train: --stride8-convs is in [0, 16], not -1");
  o.stride8_convs.reset();
  o.stride16_convs = 17;
  EXPECT_EQ(refusal(o, dir), "train: --stride16-convs is in [0, 16], not 17");
  o.stride16_convs.reset();
  o.stride8_channels = 0;
  EXPECT_EQ(refusal(o, dir), "train: --stride8-channels is in [1, 512], not 0");
  o.stride8_channels = 513;
  EXPECT_EQ(refusal(o, dir), "train: --stride8-channels is in [1, 512], not 513");
  o.stride8_channels.reset();
  o.patch_stem.reset();
  o.config = "vgg16";
  o.stride8_convs = 3;
  EXPECT_EQ(refusal(o, dir), "train: --stride8-convs is for compact (vgg16 has its own layers)");
  o.stride8_convs.reset();
  o.stride16_convs = 0;
  EXPECT_EQ(refusal(o, dir), "train: --stride16-convs is for compact (vgg16 has its own layers)");
  o.stride16_convs.reset();
  o.patch_stem = false;
  EXPECT_EQ(refusal(o, dir), "train: --stem is for compact (vgg16 has its own layers)");
  o.patch_stem.reset();
  o.stride8_channels = 64;
  EXPECT_EQ(refusal(o, dir), "train: --stride8-channels is for compact (vgg16 has its own layers)");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// An augmentation option with the value `set(o, true)` gives to runs from before it, and
// another, `set(o, false)`: train.json holds each as `stored[older]`, and the option reaches the
// augmentation (the same seed gives other images, so other losses). A run stopped after one step
// and resumed with the other value keeps its own and ends with the losses of the uninterrupted
// run; so does a run folder from before the option (`key` removed), which resumes with the older
// value.
void expect_augmentation_option_kept(const char* key,
                                     const std::function<void(TrainOptions&, bool older)>& set,
                                     const nlohmann::json (&stored)[2]) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.augment = true;
  const auto losses = [](const std::filesystem::path& run) {
    std::vector<double> v;
    for (const nlohmann::json& line : read_log(run / "metrics.jsonl"))
      v.push_back(line.at("loss").get<double>());
    return v;
  };
  std::vector<double> whole[2];
  for (const bool older : {true, false}) {
    SCOPED_TRACE(older ? "the older value" : "the other value");
    set(o, older);
    o.iterations = 3;
    o.resume = false;
    o.out = dir / (older ? "older" : "other");
    train(o);
    EXPECT_EQ(train_json(o.out).at(key), stored[older]);
    whole[older] = losses(o.out);
    ASSERT_EQ(whole[older].size(), 3u);

    o.out = dir / (older ? "older-folder" : "other-split");
    o.iterations = 1;
    train(o);
    if (older) forget_options(o.out, {key});
    set(o, !older);  // ignored: a resumed run keeps its own options
    o.iterations = 3;
    o.resume = true;
    EXPECT_EQ(train(o).iterations, 3);
    EXPECT_EQ(losses(o.out), whole[older]);
  }
  EXPECT_NE(whole[true], whole[false]);
}

// --no-rotate (runs from before it turned their images).
TEST(Trainer, NoRotateIsKeptInTheRunAndResumes) {
  expect_augmentation_option_kept("rotate", [](TrainOptions& o, bool older) { o.rotate = older; },
                                  {false, true});
}

// --max-expand 1, no zoom-out (runs from before it zoomed out up to twice each side).
TEST(Trainer, MaxExpandIsKeptInTheRunAndResumes) {
  expect_augmentation_option_kept(
      "max_expand", [](TrainOptions& o, bool older) { o.max_expand = older ? 2.0 : 1.0; },
      {1.0, 2.0});
}

// --max-expand is in [1, 4], and is refused before anything is written.
TEST(Trainer, MaxExpandOutOfRangeIsRefused) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.max_expand = 0.5;
  EXPECT_EQ(refusal(o, dir), "train: --max-expand is in [1, 4], not 0.5");
  o.max_expand = 4.5;
  EXPECT_EQ(refusal(o, dir), "train: --max-expand is in [1, 4], not 4.5");
  o.max_expand = std::nan("");
  EXPECT_EQ(refusal(o, dir), "train: --max-expand is in [1, 4], not nan");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// The weights of `run`'s checkpoint: the trained ones or the averaged ones.
std::vector<at::Tensor> weights_of(const std::filesystem::path& run, Weights which) {
  Vmrn net(read_checkpoint_config(run / "checkpoint.pt"));
  load_weights(run / "checkpoint.pt", *net, which);
  return net->parameters();
}

std::vector<double> losses_of(const std::filesystem::path& run) {
  std::vector<double> v;
  for (const nlohmann::json& line : read_log(run / "metrics.jsonl"))
    v.push_back(line.at("loss").get<double>());
  return v;
}

// --ema: the run trains exactly as without it; the checkpoint keeps, beside the trained weights,
// their average with the ramped decay, updated after every step from the initial weights; a
// resumed run continues the average exactly, and a folder from before the option resumes without
// one.
TEST(Trainer, EmaAveragesTheWeightsOfEveryStepAndResumesExactly) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.augment = true;
  // The trained weights after 0, 1, 2 and 3 steps (the runs take the same steps).
  std::vector<std::vector<at::Tensor>> steps;
  {
    o.out = dir / "plain1";
    train(o);
    const NetConfig config = read_checkpoint_config(o.out / "checkpoint.pt");
    torch::manual_seed(o.seed);  // what train() draws the initial weights with
    Vmrn initial(config);
    steps.push_back(initial->parameters());
    steps.push_back(weights_of(o.out, Weights::trained));
  }
  o.iterations = 2;
  o.out = dir / "plain2";
  train(o);
  steps.push_back(weights_of(o.out, Weights::trained));
  o.iterations = 3;
  o.out = dir / "plain3";
  train(o);
  steps.push_back(weights_of(o.out, Weights::trained));
  EXPECT_EQ(train_json(o.out).at("ema"), 0.0);
  EXPECT_FALSE(has_averaged_weights(o.out / "checkpoint.pt"));

  o.ema = 0.2;
  o.out = dir / "ema";
  o.val = o.data;  // validation scores the average, and changes no step
  bool averaged_validation = false;
  o.validated = [&](const ValidationResult& v) { averaged_validation = v.averaged; };
  train(o);
  o.val.clear();
  o.validated = nullptr;
  EXPECT_TRUE(averaged_validation);
  EXPECT_EQ(read_log(o.out / "val.jsonl").back().at("weights"), "averaged");
  EXPECT_EQ(train_json(o.out).at("ema"), 0.2);
  EXPECT_EQ(losses_of(o.out), losses_of(dir / "plain3"));  // the average does not train
  const auto trained = weights_of(o.out, Weights::trained);
  const auto averaged = weights_of(o.out, Weights::best);
  ASSERT_EQ(trained.size(), steps[3].size());
  // The average, step by step: decays min(0.2, 1/10), min(0.2, 2/11), min(0.2, 3/12).
  std::vector<at::Tensor> want;
  for (const at::Tensor& p : steps[0]) want.push_back(p.clone());
  for (int step = 1; step <= 3; ++step) {
    const double d = average_decay(0.2, step - 1);
    for (std::size_t k = 0; k < want.size(); ++k) want[k].mul_(d).add_(steps[step][k], 1 - d);
  }
  bool moved = false;
  for (std::size_t k = 0; k < trained.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_TRUE(torch::equal(trained[k], steps[3][k]));
    EXPECT_TRUE(torch::allclose(averaged[k], want[k], 1e-5, 1e-7));
    moved = moved || !torch::equal(averaged[k], trained[k]);
  }
  EXPECT_TRUE(moved);

  // Stopped after one step and resumed (with another decay, ignored: the run keeps its own).
  o.out = dir / "ema-split";
  o.iterations = 1;
  train(o);
  o.ema = 0.9;
  o.iterations = 3;
  o.resume = true;
  train(o);
  EXPECT_EQ(losses_of(o.out), losses_of(dir / "ema"));
  const auto resumed = weights_of(o.out, Weights::averaged);
  for (std::size_t k = 0; k < resumed.size(); ++k)
    EXPECT_TRUE(torch::equal(resumed[k], averaged[k])) << "parameter " << k;

  // A folder from before --ema: resumed without an average, whatever the options say.
  o.out = dir / "older";
  o.ema = 0;
  o.iterations = 1;
  o.resume = false;
  train(o);
  forget_options(o.out, {"ema"});
  o.ema = 0.5;
  o.iterations = 3;
  o.resume = true;
  train(o);
  EXPECT_FALSE(has_averaged_weights(o.out / "checkpoint.pt"));
  EXPECT_EQ(losses_of(o.out), losses_of(dir / "plain3"));
}

// --lambda X and --lambda pairs: train.json and the checkpoint's config hold them, the loss of
// each step follows them, a resume keeps them, a run folder from before the options (no keys in
// train.json) resumes with 0.5, and a lambda outside [0, 1] is refused before anything is
// written.
TEST(Trainer, LambdaIsKeptInTheRunAndChecked) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.iterations = 2;
  // The online weight of each logged step, from its losses: (loss / 0.5 - detection) is the
  // relation term, lambda * online + (1 - lambda) * offline.
  const auto check_steps = [](const std::filesystem::path& run, bool by_pairs, double lambda) {
    for (const auto& line : read_log(run / "metrics.jsonl")) {
      const double on = line.at("online_pairs").get<double>(),
                   off = line.at("offline_pairs").get<double>();
      ASSERT_GT(off, 0);
      const double w = by_pairs ? on / (on + off) : lambda;
      EXPECT_NEAR(line.at("loss").get<double>(),
                  0.5 * line.at("detection").get<double>() +
                      0.5 * (w * line.at("online").get<double>() +
                             (1 - w) * line.at("offline").get<double>()),
                  1e-4)
          << line.dump();
    }
  };
  for (const auto& [name, by_pairs, lambda] :
       {std::tuple{"pairs", true, 0.5}, {"quarter", false, 0.25}, {"default", false, 0.5}}) {
    SCOPED_TRACE(name);
    o.out = dir / name;
    o.lambda_by_pairs = by_pairs;
    o.lambda = lambda;
    o.iterations = 2;
    o.resume = false;
    train(o);
    EXPECT_EQ(train_json(o.out).at("lambda_by_pairs"), by_pairs);
    EXPECT_EQ(train_json(o.out).at("lambda"), lambda);
    const NetConfig c = read_checkpoint_config(o.out / "checkpoint.pt");
    EXPECT_EQ(c.lambda_by_pairs, by_pairs);
    EXPECT_EQ(c.lambda, lambda);
    check_steps(o.out, by_pairs, lambda);
    // Resumed with other values, ignored: the run keeps its own.
    o.lambda_by_pairs = !by_pairs;
    o.lambda = 0.75;
    o.iterations = 3;
    o.resume = true;
    EXPECT_EQ(train(o).iterations, 3);
    EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").lambda_by_pairs, by_pairs);
    EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").lambda, lambda);
    check_steps(o.out, by_pairs, lambda);
  }
  // The untrained detector finds nothing at 0.5: no online pair, so by pairs the offline data
  // has the whole relation weight and the losses differ from the halves'.
  const auto pairs = read_log(dir / "pairs" / "metrics.jsonl"),
             halves = read_log(dir / "default" / "metrics.jsonl");
  EXPECT_EQ(pairs.front().at("online_pairs"), 0);
  EXPECT_EQ(pairs.front().at("detection"), halves.front().at("detection"));
  EXPECT_NE(pairs.front().at("loss"), halves.front().at("loss"));
  // An older folder (trained with 0.5, the only weights then): resumed with 0.5, whatever the
  // options say.
  o.out = dir / "older";
  o.lambda_by_pairs = false;
  o.lambda = 0.5;
  o.iterations = 1;
  o.resume = false;
  train(o);
  forget_options(o.out, {"lambda", "lambda_by_pairs"});
  o.lambda_by_pairs = true;
  o.lambda = 0.75;
  o.iterations = 2;
  o.resume = true;
  EXPECT_EQ(train(o).iterations, 2);
  EXPECT_FALSE(read_checkpoint_config(o.out / "checkpoint.pt").lambda_by_pairs);
  EXPECT_EQ(read_checkpoint_config(o.out / "checkpoint.pt").lambda, 0.5);
  // Out of range.
  o.resume = false;
  o.lambda_by_pairs = false;
  o.lambda = 1.5;
  EXPECT_EQ(refusal(o, dir), "train: --lambda is in [0, 1] (or pairs), not 1.5");
  o.lambda = std::nan("");
  EXPECT_EQ(refusal(o, dir), "train: --lambda is in [0, 1] (or pairs), not nan");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// --mu and --negatives-per-positive: train.json holds the values used (the paper's 0.5 and the
// config's 3 when not given), the checkpoint's config has them, they reach the first step's
// losses, a resume keeps them, and a run folder from before the options (no keys in train.json)
// resumes with 0.5 and 3. Values outside their ranges are refused before anything is written.
TEST(Trainer, LossWeightAndHardNegativesAreKeptInTheRunAndChecked) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  const auto stored = [](const std::filesystem::path& run) {
    const nlohmann::json j = train_json(run);
    const NetConfig c = read_checkpoint_config(run / "checkpoint.pt");
    return std::tuple{j.at("mu").get<double>(), j.at("negatives_per_positive").get<int>(), c.mu,
                      c.negatives_per_positive};
  };
  const auto first = [](const std::filesystem::path& run) {
    return read_log(run / "metrics.jsonl").front();
  };
  o.out = dir / "default";
  train(o);
  EXPECT_EQ(stored(o.out), std::tuple(0.5, 3, 0.5, 3));

  // The detector's term only: the step's loss is its detection loss. The same first batch and
  // weights, so the detection loss is the default run's.
  o.out = dir / "detector";
  o.mu = 1;
  train(o);
  EXPECT_EQ(stored(o.out), std::tuple(1.0, 3, 1.0, 3));
  EXPECT_EQ(first(o.out).at("loss"), first(o.out).at("detection"));
  EXPECT_EQ(first(o.out).at("detection"), first(dir / "default").at("detection"));
  EXPECT_NE(first(dir / "default").at("loss"), first(dir / "default").at("detection"));

  // One negative a positive: fewer background boxes in the confidence loss, whose positive part
  // is the same, so it is lower.
  o.out = dir / "fewer";
  o.mu = 0.75;
  o.negatives_per_positive = 1;
  train(o);
  EXPECT_EQ(stored(o.out), std::tuple(0.75, 1, 0.75, 1));
  EXPECT_LT(first(o.out).at("conf").get<double>(), first(dir / "default").at("conf").get<double>());
  EXPECT_EQ(first(o.out).at("loc"), first(dir / "default").at("loc"));

  // Resumed with other values, ignored: a resumed run keeps its own options.
  TrainOptions resumed = o;
  resumed.iterations = 2;
  resumed.resume = true;
  resumed.mu = 0.25;
  resumed.negatives_per_positive = 5;
  EXPECT_EQ(train(resumed).iterations, 2);
  EXPECT_EQ(stored(o.out), std::tuple(0.75, 1, 0.75, 1));

  // An older run folder (trained with 0.5 and 3, the only values then): no keys in train.json.
  forget_options(dir / "default", {"mu", "negatives_per_positive"});
  resumed.out = dir / "default";
  EXPECT_EQ(train(resumed).iterations, 2);
  const NetConfig old = read_checkpoint_config(dir / "default" / "checkpoint.pt");
  EXPECT_EQ(old.mu, 0.5);
  EXPECT_EQ(old.negatives_per_positive, 3);

  o.negatives_per_positive.reset();
  o.mu = 1.5;
  EXPECT_EQ(refusal(o, dir), "train: --mu is in [0, 1], not 1.5");
  o.mu = std::nan("");
  EXPECT_EQ(refusal(o, dir), "train: --mu is in [0, 1], not nan");
  o.mu = 0.5;
  o.negatives_per_positive = 0;
  EXPECT_EQ(refusal(o, dir), "train: --negatives-per-positive is at least 1, not 0");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// --ema is in [0, 1), and is refused before anything is written.
TEST(Trainer, EmaOutOfRangeIsRefused) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.ema = 1;
  EXPECT_EQ(refusal(o, dir), "train: --ema is in [0, 1), not 1");
  o.ema = -0.5;
  EXPECT_EQ(refusal(o, dir), "train: --ema is in [0, 1), not -0.5");
  o.ema = std::nan("");
  EXPECT_EQ(refusal(o, dir), "train: --ema is in [0, 1), not nan");
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
}

// A train.json that does not parse, holds a value of the wrong type, a max_expand the
// augmentation cannot use, an ema outside [0, 1), a lambda or mu outside [0, 1] or fewer than one
// negative per positive, is refused on resume with the file's path, and the run is left as it was.
TEST(Trainer, BadTrainJsonIsRefusedWithItsPath) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.out = dir / "run";
  train(o);
  const std::filesystem::path path = o.out / "train.json";
  const auto resume_error = [&] {
    TrainOptions resumed = o;
    resumed.iterations = 2;
    resumed.resume = true;
    try {
      train(resumed);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Each key hand-edited alone in the run's own train.json.
  const nlohmann::json options = train_json(o.out);
  for (const auto& [key, bad, message] :
       {std::tuple{"max_expand", nlohmann::json(0.5), "max_expand is in [1, 4], not 0.5"},
        {"ema", nlohmann::json(1), "ema is in [0, 1), not 1"},
        {"lambda", nlohmann::json(2), "lambda is in [0, 1], not 2"},
        {"mu", nlohmann::json(-0.25), "mu is in [0, 1], not -0.25"},
        {"negatives_per_positive", nlohmann::json(0),
         "negatives_per_positive is at least 1, not 0"},
        {"assignment", nlohmann::json("nearest"), "assignment is iou or atss, not 'nearest'"},
        {"atss_top_k", nlohmann::json(65), "atss_top_k is in [1, 64], not 65"},
        {"lr", nlohmann::json(0), "lr is a positive number, not 0"},
        {"relation_lr_scale", nlohmann::json(-1), "relation_lr_scale is a positive number, not -1"},
        {"patch_stem", nlohmann::json("yes"),
         "[json.exception.type_error.302] type must be boolean, but is string"}}) {
    nlohmann::json edited = options;
    edited[key] = bad;
    std::ofstream(path) << edited.dump();
    EXPECT_EQ(resume_error(), path.string() + ": " + message) << key;
  }
  std::ofstream(path) << "{\"data\": ";
  EXPECT_EQ(resume_error().rfind(path.string() + ": [json.exception.parse_error.101]", 0), 0u)
      << resume_error();
  EXPECT_EQ(vmrd::read_file(path), "{\"data\": ");  // not rewritten
  std::ifstream log(o.out / "metrics.jsonl");
  std::string line;
  int lines = 0;
  while (std::getline(log, line)) ++lines;
  EXPECT_EQ(lines, 1);  // no step taken
}

// --relation-lr: the relation head moves `scale` times as far in the first step (the same
// gradient: same seed, same batch), the rest of the network exactly as far.
TEST(Trainer, TheRelationHeadCanHaveItsOwnRate) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.weight_decay = 0;  // so that the step is the gradient's alone
  const auto deltas = [&](double scale, const std::string& name) {
    TrainOptions run = o;
    run.out = dir / name;
    run.relation_lr_scale = scale;
    train(run);
    const NetConfig config = read_checkpoint_config(run.out / "checkpoint.pt");
    torch::manual_seed(o.seed);
    Vmrn initial(config), trained(config);
    load_weights(run.out / "checkpoint.pt", *trained);
    std::vector<std::pair<std::string, at::Tensor>> out;
    for (const auto& p : trained->named_parameters())
      out.emplace_back(p.key(), p.value() - initial->named_parameters()[p.key()]);
    return out;
  };
  const auto one = deltas(1, "one"), ten = deltas(10, "ten");
  ASSERT_EQ(one.size(), ten.size());
  // Tolerance: a float32 weight near 1 (the normalisation gains) moves in steps of 1.2e-7.
  double head = 0;  // the largest step of the head at the base rate
  for (std::size_t k = 0; k < one.size(); ++k) {
    SCOPED_TRACE(one[k].first);
    if (one[k].first.rfind("relation.", 0) == 0) {
      head = std::max(head, one[k].second.abs().max().item<double>());
      EXPECT_TRUE(torch::allclose(ten[k].second, one[k].second * 10, 1e-3, 1e-6));
    } else {
      EXPECT_TRUE(torch::allclose(ten[k].second, one[k].second, 1e-3, 1e-6));
    }
  }
  EXPECT_GT(head, 1e-4);  // so that a head moving 1 or 100 times as far would fail
  EXPECT_EQ(train_json(dir / "ten").at("relation_lr_scale"), 10.0);
  // The two parameter groups go through the checkpoint: the run resumes.
  TrainOptions more = o;
  more.out = dir / "ten";
  more.iterations = 2;
  more.resume = true;
  EXPECT_EQ(train(more).iterations, 2);

  o.relation_lr_scale = 0;
  EXPECT_EQ(refusal(o, dir), "train: --relation-lr is a positive number, not 0");
  o.relation_lr_scale = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(o, dir), "train: --relation-lr is a positive number, not inf");
  o.relation_lr_scale = 1;
  // The rate itself: torch's optimisers would throw only after train.json is written.
  for (const auto& [lr, shown] :
       {std::pair{0.0, "0"}, {-0.01, "-0.01"}, {std::numeric_limits<double>::quiet_NaN(), "nan"}}) {
    o.lr = lr;
    EXPECT_EQ(refusal(o, dir), std::string("train: --lr is a positive number, not ") + shown);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));
  // A time bound of nan would never end the run.
  o.lr = 0.01;
  o.minutes = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(o, dir), "train: --minutes is a positive number (or 0: no bound), not nan");
  o.minutes = -1;
  EXPECT_EQ(refusal(o, dir), "train: --minutes is a positive number (or 0: no bound), not -1");
}

// AdamW's first step moves every weight with a gradient by the rate (m / sqrt(v) is the sign of
// the gradient), whatever the gradient's size, and decays the weights apart from the gradient;
// its moments go through the checkpoint.
TEST(Trainer, AdamStepsByTheRateAndResumes) {
  vmrd::testing::TempDir dir;
  TrainOptions o = one_step(dir);
  o.optimizer = "adam";
  o.lr = 1e-3;
  o.weight_decay = 0;
  const auto run = [&](const std::string& name, double decay, std::int64_t iterations,
                       bool resume = false) {
    TrainOptions r = o;
    r.out = dir / name;
    r.weight_decay = decay;
    r.iterations = iterations;
    r.resume = resume;
    train(r);
    Vmrn net(read_checkpoint_config(r.out / "checkpoint.pt"));
    load_weights(r.out / "checkpoint.pt", *net);
    return net;
  };
  Vmrn plain = run("plain", 0, 1), decayed = run("decayed", 0.5, 1);
  torch::manual_seed(o.seed);
  Vmrn initial(read_checkpoint_config(dir / "plain" / "checkpoint.pt"));
  const auto before = initial->named_parameters();
  const auto after = plain->named_parameters(), after_decay = decayed->named_parameters();
  ASSERT_EQ(before.size(), after.size());
  // Weights without a gradient (units no pair activates) stay; the rest move by the rate, less
  // only where the gradient is within a few orders of magnitude of eps (1e-8).
  std::int64_t moved = 0, at_rate = 0;
  for (const auto& p : after) {
    SCOPED_TRACE(p.key());
    const at::Tensor step = (p.value() - before[p.key()]).abs();
    // At most the rate, give or take float32's spacing near the weight (1.2e-7 near 1).
    EXPECT_LE(step.max().item<double>(), 1e-3 + 3e-7);
    moved += step.gt(1e-7).sum().item<std::int64_t>();
    at_rate += (step - 1e-3).abs().lt(1e-5).sum().item<std::int64_t>();
    // Decoupled decay: the decayed run differs by lr * decay * w, the gradient step being the same.
    EXPECT_TRUE(torch::allclose(after_decay[p.key()] - p.value(), -1e-3 * 0.5 * before[p.key()],
                                1e-3, 3e-7));
  }
  EXPECT_GT(at_rate, moved * 95 / 100) << at_rate << " of " << moved;
  EXPECT_GT(moved, 1000000);  // of 3.3 million
  EXPECT_EQ(train_json(dir / "plain").at("optimizer"), "adam");
  // Two steps in one call, or one and one more after a resume: the same weights.
  Vmrn whole = run("whole", 0, 2);
  run("split", 0, 1);
  Vmrn split = run("split", 0, 2, true);
  const auto w = whole->parameters(), s = split->parameters();
  ASSERT_EQ(w.size(), s.size());
  for (std::size_t k = 0; k < w.size(); ++k) EXPECT_TRUE(torch::equal(w[k], s[k])) << k;

  o.optimizer = "rmsprop";
  EXPECT_EQ(refusal(o, dir), "train: the optimiser is sgd or adam, not 'rmsprop'");
}

TEST(Trainer, RefusesRunsWithoutBoundOrToResumeNothing) {
  vmrd::testing::TempDir dir;
  TrainOptions o;
  o.data = dir / "missing.h5";
  o.out = dir / "run";
  EXPECT_THROW(train(o), std::invalid_argument);
  o.iterations = 1;
  o.resume = true;
  EXPECT_THROW(train(o), std::runtime_error);
  o.resume = false;
  o.rel_data = "sometimes";
  EXPECT_THROW(train(o), std::invalid_argument);
  o.rel_data = "both";
  o.device = "gpu";
  try {
    vmrd::testing::sample_tensors(dir);
    o.data = dir / "t.h5";
    train(o);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "device 'gpu': use auto, cpu, cuda or cuda:N");
  }
}

}  // namespace
// check(): the one list of the options' checks; each bad value alone is refused with its message.
TEST(TrainerCheck, RefusesEachBadValueWithItsMessage) {
  TrainOptions good;
  good.iterations = 1;
  EXPECT_NO_THROW(check(good));
  const double nan = std::nan("");
  using Set = std::function<void(TrainOptions&)>;
  const std::vector<std::pair<Set, std::string>> cases{
      {[](TrainOptions& o) { o.iterations = 0; }, "give a number of iterations or of minutes"},
      {[&](TrainOptions& o) { o.minutes = nan; },
       "--minutes is a positive number (or 0: no bound), not nan"},
      {[](TrainOptions& o) { o.batch_size = 0; }, "batch size 0"},
      {[](TrainOptions& o) {
         o.lr_decay_at = {0.5, 1};
       },
       "--lr-decay-at fractions are in (0, 1), not 1"},
      {[](TrainOptions& o) { o.optimizer = "rmsprop"; },
       "the optimiser is sgd or adam, not 'rmsprop'"},
      {[](TrainOptions& o) { o.max_expand = 0.5; }, "--max-expand is in [1, 4], not 0.5"},
      {[](TrainOptions& o) { o.ema = 1; }, "--ema is in [0, 1), not 1"},
      {[](TrainOptions& o) { o.ema = -0.5; }, "--ema is in [0, 1), not -0.5"},
      {[](TrainOptions& o) { o.lambda = 1.5; }, "--lambda is in [0, 1] (or pairs), not 1.5"},
      {[](TrainOptions& o) { o.mu = -0.25; }, "--mu is in [0, 1], not -0.25"},
      {[](TrainOptions& o) { o.lr = 0; }, "--lr is a positive number, not 0"},
      {[](TrainOptions& o) { o.relation_lr_scale = -1; },
       "--relation-lr is a positive number, not -1"},
      {[](TrainOptions& o) {
         o.lr_steps = {2};
         o.lr_decay_at = {0.5};
       },
       "--lr-steps and --lr-decay-at do not go together"},
      {[](TrainOptions& o) { o.rel_data = "sometimes"; },
       "rel_data is online, offline or both, not 'sometimes'"},
      {[](TrainOptions& o) { o.negatives_per_positive = 0; },
       "--negatives-per-positive is at least 1, not 0"},
      {[](TrainOptions& o) { o.assignment = "nearest"; }, "--assign is iou or atss, not 'nearest'"},
      {[](TrainOptions& o) { o.atss_top_k = 0; }, "--atss-top-k is in [1, 64], not 0"},
      {[](TrainOptions& o) { o.class_score = 1.5; }, "class_score is in [0, 1], not 1.5"},
      {[](TrainOptions& o) { o.class_max_detections = 0; },
       "class_max_detections is at least 1, not 0"},
      {[](TrainOptions& o) { o.match_iou = 0; }, "--match-iou is in (0, 1], not 0"},
      {[](TrainOptions& o) { o.match_iou = 1.5; }, "--match-iou is in (0, 1], not 1.5"},
      {[](TrainOptions& o) { o.negative_iou = 0.6; },
       "--negative-iou is in [0, 0.5] (--match-iou), not 0.6"},
      {[](TrainOptions& o) {
         o.match_iou = 0.4;
         o.negative_iou = 0.45;
       },
       "--negative-iou is in [0, 0.4] (--match-iou), not 0.45"},
      {[](TrainOptions& o) { o.negative_iou = -0.1; },
       "--negative-iou is in [0, 0.5] (--match-iou), not -0.1"},
      {[](TrainOptions& o) { o.stride4_convs = 17; }, "--stride4-convs is in [0, 16], not 17"},
      {[](TrainOptions& o) { o.stride8_convs = -1; }, "--stride8-convs is in [0, 16], not -1"},
      {[](TrainOptions& o) { o.stride16_convs = 17; }, "--stride16-convs is in [0, 16], not 17"},
      {[](TrainOptions& o) { o.stride8_channels = 0; }, "--stride8-channels is in [1, 512], not 0"},
      {[](TrainOptions& o) {
         o.config = "vgg16";
         o.stride4_convs = 1;
       },
       "--stride4-convs is for compact (vgg16 has its own layers)"},
      {[](TrainOptions& o) {
         o.config = "vgg16";
         o.patch_stem = false;
       },
       "--stem is for compact (vgg16 has its own layers)"},
      {[](TrainOptions& o) {
         o.config = "vgg16";
         o.stride8_channels = 64;
       },
       "--stride8-channels is for compact (vgg16 has its own layers)"}};
  for (const auto& [set, message] : cases) {
    TrainOptions bad = good;
    set(bad);
    try {
      check(bad);
      ADD_FAILURE() << "no error: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(e.what(), "train: " + message);
    }
  }
  // The edges that are in range.
  for (const Set& set : std::vector<Set>{
           [](TrainOptions& o) { o.ema = 0.999; }, [](TrainOptions& o) { o.match_iou = 1; },
           [](TrainOptions& o) { o.negative_iou = 0.5; }, [](TrainOptions& o) { o.minutes = 1; }}) {
    TrainOptions edge = good;
    set(edge);
    EXPECT_NO_THROW(check(edge));
  }
}

}  // namespace vmrn

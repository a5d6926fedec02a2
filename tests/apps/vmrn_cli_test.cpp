// The vmrn program: `vmrn train` on the bundled sample's tensors, its files, resume and refusals.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace vmrd {
namespace {

using testing::q;
using testing::vmrn;

namespace fs = std::filesystem;

using Result = testing::CommandResult;

std::size_t lines(const fs::path& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

// The bundled sample's tensors at 64 pixels, in dir / "t.h5".
void small_tensors(const testing::TempDir& dir) {
  TensorExportOptions options;
  options.size = 64;
  export_tensors(testing::test_data_dir() / "sample", dir / "t.h5", options);
}

// One training step on small_tensors(dir) into dir / name, with `flags` added.
Result train_one_step(const testing::TempDir& dir, const std::string& name,
                      const std::string& flags) {
  return vmrn("train --data " + q(dir / "t.h5") + " --out " + q(dir / name) +
              " --batch 2 --threads 1 --iters 1" + flags);
}

// The train.json of a one-step run that has to succeed.
nlohmann::json trained_options(const testing::TempDir& dir, const std::string& name,
                               const std::string& flags) {
  const Result r = train_one_step(dir, name, flags);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(vmrd::read_file(dir / name / "train.json"));
}

// What a one-step run that has to be refused (exit 2, no run folder) prints on stderr.
std::string refused(const testing::TempDir& dir, const std::string& name,
                    const std::string& flags) {
  const Result r = train_one_step(dir, name, flags);
  EXPECT_EQ(r.exit_code, 2) << flags;
  EXPECT_FALSE(fs::exists(dir / name)) << flags;
  return r.err;
}

TEST(VmrnCli, TrainWritesTheRunAndResumes) {
  testing::TempDir dir;
  small_tensors(dir);
  const std::string common =
      "train --data " + q(dir / "t.h5") + " --out " + q(dir / "run") + " --batch 2 --threads 1";
  const Result first = vmrn(common + " --iters 2 --seed 3");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out.rfind("trained to iteration 2 in ", 0), 0u) << first.out;
  EXPECT_EQ(first.err, "");  // no progress lines when not on a terminal
  EXPECT_TRUE(fs::exists(dir / "run" / "checkpoint.pt"));
  EXPECT_TRUE(fs::exists(dir / "run" / "train.json"));
  EXPECT_EQ(lines(dir / "run" / "metrics.jsonl"), 2u);

  const Result again = vmrn(common + " --iters 2");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.err,
            (dir / "run").string() + ": holds a run already (use --resume, or another folder)\n");

  const Result resumed = vmrn(common + " --iters 3 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.out.rfind("trained to iteration 3 in ", 0), 0u) << resumed.out;
  EXPECT_EQ(lines(dir / "run" / "metrics.jsonl"), 3u);
}

// adam (the default) brings AdamW's rate and weight decay unless --lr is given; --optimizer sgd
// the paper's.
TEST(VmrnCli, TrainOptimiserDefaults) {
  testing::TempDir dir;
  small_tensors(dir);
  const nlohmann::json sgd = trained_options(dir, "sgd", " --optimizer sgd"),
                       adam = trained_options(dir, "adam", ""),
                       fast = trained_options(dir, "fast", " --optimizer adam --lr 0.003"),
                       sgd_fast = trained_options(dir, "sgd-fast", " --optimizer sgd --lr 0.02");
  EXPECT_EQ(sgd.at("optimizer"), "sgd");
  EXPECT_EQ(sgd.at("lr"), 0.01);
  EXPECT_EQ(sgd.at("weight_decay"), 0.0005);
  EXPECT_EQ(adam.at("optimizer"), "adam");
  EXPECT_EQ(adam.at("lr"), 0.001);
  EXPECT_EQ(adam.at("weight_decay"), 0.01);
  EXPECT_EQ(fast.at("lr"), 0.003);
  EXPECT_EQ(sgd_fast.at("lr"), 0.02);
  EXPECT_EQ(sgd_fast.at("weight_decay"), 0.0005);
  const Result r = vmrn("train --data " + q(dir / "t.h5") + " --out " + q(dir / "no") +
                        " --iters 1 --optimizer rmsprop");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--optimizer: rmsprop not in {sgd,adam}"), std::string::npos) << r.err;
}

TEST(VmrnCli, PredictWritesAPredictionsFileThatVmrdEvalReads) {
  testing::TempDir dir;
  small_tensors(dir);
  const fs::path sample = testing::test_data_dir() / "sample";
  const Result trained = vmrn("train --data " + q(dir / "t.h5") + " --out " + q(dir / "run") +
                              " --batch 2 --threads 1 --iters 1");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  const Result r = vmrn("predict --model " + q(dir / "run") + " --data " + q(sample) +
                        " --split trainval -o " + q(dir / "pred.json") + " --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> ids = read_image_set(image_set_path(sample, "trainval"));
  EXPECT_EQ(r.out, "predicted " + std::to_string(ids.size()) + " images to " +
                       (dir / "pred.json").string() + "\n");
  const vmrn::Predictions p = vmrn::read_predictions(dir / "pred.json");
  ASSERT_EQ(p.images.size(), ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    EXPECT_EQ(p.images[k].id, ids[k]);
    EXPECT_TRUE(p.images[k].gt_relations.has_value());
  }
  EXPECT_EQ(p.relation_score_threshold, 0.5);
  const std::string eval = std::string(VMRD_EXE) + " eval " + q(sample) +
                           " --split trainval --pred " + q(dir / "pred.json") + " --json >" +
                           (dir / "eval.json").string() + " 2>&1";
  EXPECT_EQ(std::system(eval.c_str()), 0) << read_file(dir / "eval.json");
  // Rel. is computed (a number, not null) because the file has gt_relations.
  const std::string metrics = read_file(dir / "eval.json");
  EXPECT_NE(metrics.find("\"rel_accuracy\":"), std::string::npos) << metrics;
  EXPECT_EQ(metrics.find("\"rel_accuracy\":null"), std::string::npos) << metrics;
  // A run folder without a checkpoint.
  fs::create_directories(dir / "empty");
  const Result bad = vmrn("predict --model " + q(dir / "empty") + " --data " + q(sample) + " -o " +
                          q(dir / "p2.json"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, (dir / "empty" / "checkpoint.pt").string() + ": not a vmrn checkpoint\n");
}

// predict --images: a folder of plain pictures (no dataset), the detections named by the run's
// classes, the pictures of the scenes with --pictures; a picture that cannot be read is named on
// stderr, the others are predicted, and the exit code is 1.
TEST(VmrnCli, PredictOnPlainPictures) {
  testing::TempDir dir;
  small_tensors(dir);
  const fs::path sample = testing::test_data_dir() / "sample";
  ASSERT_EQ(train_one_step(dir, "run", "").exit_code, 0);
  fs::create_directories(dir / "pictures");
  for (const std::string id : {"00001", "00002"})
    fs::copy_file(sample / "JPEGImages" / (id + ".jpg"), dir / "pictures" / (id + ".jpg"));
  const std::string base = "predict --model " + q(dir / "run") + " --threads 1";
  Result r = vmrn(base + " --images " + q(dir / "pictures") + " -o " + q(dir / "pred.json") +
                  " --pictures " + q(dir / "drawn"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "predicted 2 pictures to " + (dir / "pred.json").string() + "\n");
  const vmrn::Predictions p = vmrn::read_predictions(dir / "pred.json");
  ASSERT_EQ(p.images.size(), 2u);
  EXPECT_EQ(p.images[0].id, "00001");
  EXPECT_FALSE(p.images[0].gt_relations.has_value());
  const std::vector<std::string> classes = vmrd::load_class_list(sample);
  for (const vmrn::Detection& d : p.images[1].detections)
    EXPECT_NE(std::find(classes.begin(), classes.end(), d.label), classes.end()) << d.label;
  EXPECT_TRUE(fs::exists(dir / "drawn" / "00001.png"));
  EXPECT_TRUE(fs::exists(dir / "drawn" / "00002.png"));

  write_file_atomic(dir / "pictures" / "broken.png", "not a png");
  r = vmrn(base + " --images " + q(dir / "pictures") + " -o " + q(dir / "pred2.json"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "vmrn predict: " + (dir / "pictures" / "broken.png").string() +
                       ": cannot decode it as a JPEG or PNG picture\n");
  EXPECT_EQ(r.out, "predicted 2 pictures to " + (dir / "pred2.json").string() + " (1 not read)\n");
  EXPECT_EQ(vmrn::read_predictions(dir / "pred2.json").images.size(), 2u);

  fs::create_directories(dir / "nothing");
  r = vmrn(base + " --images " + q(dir / "nothing") + " -o " + q(dir / "pred3.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "nothing").string() +
                       ": no picture could be read (no .jpg, .jpeg or .png file)\n");
  EXPECT_FALSE(fs::exists(dir / "pred3.json"));
  r = vmrn(base + " -o " + q(dir / "pred4.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--data or --images is required"), std::string::npos) << r.err;
  r = vmrn(base + " --data " + q(sample) + " --images " + q(dir / "pictures") + " -o " +
           q(dir / "pred5.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--data excludes --images"), std::string::npos) << r.err;
}

// --scores objectness scores a trained run's detections by objectness (class-agnostic NMS): the
// same images give other detections, the same ground-truth relations; another value is refused.
TEST(VmrnCli, PredictScores) {
  testing::TempDir dir;
  small_tensors(dir);
  const fs::path sample = testing::test_data_dir() / "sample";
  ASSERT_EQ(train_one_step(dir, "run", "").exit_code, 0);
  const std::string base =
      "predict --model " + q(dir / "run") + " --data " + q(sample) + " --threads 1 -o ";
  ASSERT_EQ(vmrn(base + q(dir / "class.json")).exit_code, 0);
  ASSERT_EQ(vmrn(base + q(dir / "same.json") + " --scores class").exit_code, 0);
  const Result r = vmrn(base + q(dir / "objects.json") + " --scores objectness");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "class.json"), read_file(dir / "same.json"));
  const vmrn::Predictions a = vmrn::read_predictions(dir / "class.json");
  const vmrn::Predictions b = vmrn::read_predictions(dir / "objects.json");
  ASSERT_EQ(a.images.size(), b.images.size());
  EXPECT_NE(a.images[0].detections, b.images[0].detections);
  EXPECT_EQ(a.images[0].gt_relations, b.images[0].gt_relations);
  const Result bad = vmrn(base + q(dir / "x.json") + " --scores area");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--scores: area not in {class,objectness}"), std::string::npos) << bad.err;
}

// vmrn pick: the objects, what rests on what and the pick order of one picture, as text, as JSON
// (the same scene) and as a picture; --target by number or class; errors with exit 2.
TEST(VmrnCli, PickPrintsTheObjectsTheTreeAndThePickOrder) {
  testing::TempDir dir;
  small_tensors(dir);
  const fs::path sample = testing::test_data_dir() / "sample";
  ASSERT_EQ(train_one_step(dir, "run", "").exit_code, 0);
  const fs::path picture = sample / "JPEGImages" / "00001.jpg";
  // An untrained network's scores are low: keep every detection, so there is a scene to order.
  const std::string base =
      "pick --model " + q(dir / "run") + " " + q(picture) + " --threads 1 --threshold 0";
  Result r = vmrn(base + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("picture"), "00001.jpg");
  const std::size_t n = j.at("objects").size();
  ASSERT_GT(n, 1u);
  std::size_t in_layers = 0;
  for (const auto& layer : j.at("layers")) in_layers += layer.size();
  EXPECT_EQ(in_layers, n);
  EXPECT_EQ(j.at("sequence").size(), n);
  EXPECT_EQ(j.at("first"), j.at("sequence").at(0));
  EXPECT_EQ(j.at("objects").at(0).at("index"), 1);
  for (const auto& s : j.at("supports")) {
    EXPECT_GE(s.at("child").get<int>(), 1);
    EXPECT_LE(s.at("parent").get<std::size_t>(), n);
  }

  r = vmrn(base + " --picture " + q(dir / "scene.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(
      r.out.rfind("00001.jpg: " + std::to_string(n) + " objects (detections of score >= 0)\n", 0),
      0u)
      << r.out;
  EXPECT_NE(r.out.find("\npick order (the objects of a layer in any order):\n  layer 1: "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\npick first: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nwrote " + (dir / "scene.png").string() + "\n"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "scene.png"));

  const std::string label = j.at("objects").at(0).at("label");
  r = vmrn(base + " --target " + label);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nto pick 1 (" + label + "): "), std::string::npos) << r.out;
  r = vmrn(base + " --target 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nto pick 1 (" + label + "): "), std::string::npos) << r.out;

  r = vmrn(base + " --target 999");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--target 999: the picture has " + std::to_string(n) + " objects (1 to " +
                       std::to_string(n) + ")\n");
  r = vmrn(base + " --target unicorn");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--target unicorn: no unicorn was detected\n");
  r = vmrn(base + " --picture " + q(dir / "scene.jpg"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            (dir / "scene.jpg").string() + ": the picture is a PNG file: name it FILE.png\n");
  write_file_atomic(dir / "broken.jpg", "not a picture");
  r = vmrn("pick --model " + q(dir / "run") + " " + q(dir / "broken.jpg") + " --threads 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "broken.jpg").string() + ": cannot decode it as a JPEG or PNG picture\n");
}

// The main job's chain on the bundled sample: train with validation, predict, report, bench.
TEST(VmrnCli, TrainWithValidationThenReportAndBench) {
  testing::TempDir dir;
  small_tensors(dir);
  const fs::path sample = testing::test_data_dir() / "sample";
  const fs::path run = dir / "run";
  const Result trained = vmrn("train --data " + q(dir / "t.h5") + " --val " + q(dir / "t.h5") +
                              " --out " + q(run) + " --batch 4 --threads 1 --iters 4");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  // 8 images, batch 4: epochs end at iterations 2 and 4, the last also the end of the call.
  EXPECT_EQ(
      trained.out.rfind("validation at iteration 2 (epoch 1, 8 images, averaged weights): mAP ", 0),
      0u)
      << trained.out;
  EXPECT_NE(
      trained.out.find("\nvalidation at iteration 4 (epoch 2, 8 images, averaged weights): mAP "),
      std::string::npos)
      << trained.out;
  EXPECT_EQ(lines(run / "val.jsonl"), 2u);
  EXPECT_TRUE(fs::exists(run / "curves.png"));

  const Result predicted = vmrn("predict --model " + q(run) + " --data " + q(sample) +
                                " --split trainval -o " + q(run / "pred.json") + " --threads 1");
  ASSERT_EQ(predicted.exit_code, 0) << predicted.err;
  const Result report = vmrn("report --run " + q(run) + " --data " + q(sample) +
                             " --split trainval --pred " + q(run / "pred.json") + " --images 2");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::size_t images = read_image_set(image_set_path(sample, "trainval")).size();
  EXPECT_EQ(report.out, "wrote " + (run / "report.md").string() + " (" + std::to_string(images) +
                            " images scored, 2 pictured)\n");
  const std::string md = read_file(run / "report.md");
  EXPECT_NE(md.find("| Model | mAP (%) | Rel. (%) | Obj. Rec. (%) | Obj. Prec. (%) | Img. (%) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("\n| compact | "), std::string::npos) << md;
  EXPECT_NE(md.find("![training curves](curves.png)"), std::string::npos) << md;
  const Result missing = vmrn("report --run " + q(dir / "nowhere") + " --data " + q(sample) +
                              " --pred " + q(run / "pred.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, (dir / "nowhere").string() + ": no such run folder\n");

  const Result bench = vmrn("bench --model " + q(run) + " --data " + q(dir / "t.h5") +
                            " --runs 2 --objects 2,5 --threads 1");
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  EXPECT_EQ(
      bench.out.rfind(run.string() + " (compact) at 64x64\nbatch 1, cpu, 1 threads, image ", 0), 0u)
      << bench.out;
  EXPECT_NE(bench.out.find("objects  features ms  detector ms  OP2L+head ms  total ms  OP2L+head "
                           "share\n      2  "),
            std::string::npos)
      << bench.out;
  EXPECT_NE(bench.out.find("\nat 5 objects: "), std::string::npos) << bench.out;
  const Result untrained = vmrn("bench --config compact --runs 1 --objects 3 --threads 1");
  ASSERT_EQ(untrained.exit_code, 0) << untrained.err;
  EXPECT_EQ(untrained.out.rfind("untrained compact at 300x300\n", 0), 0u) << untrained.out;
  const Result neither = vmrn("bench");
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_NE(neither.err.find("--model or --config is required"), std::string::npos) << neither.err;
  const Result device = vmrn("bench --config compact --device tpu");
  EXPECT_EQ(device.exit_code, 2);
  EXPECT_EQ(device.err, "device 'tpu': use auto, cpu, cuda or cuda:N\n");
}

// --match-iou and --negative-iou reach train.json; values outside their ranges exit with 2.
TEST(VmrnCli, TrainMatchingThresholds) {
  testing::TempDir dir;
  small_tensors(dir);
  const nlohmann::json j = trained_options(dir, "zone", " --match-iou 0.45 --negative-iou 0.3");
  EXPECT_EQ(j.at("match_iou"), 0.45);
  EXPECT_EQ(j.at("negative_iou"), 0.3);
  EXPECT_EQ(refused(dir, "above", " --negative-iou 0.6"),
            "train: --negative-iou is in [0, 0.5] (--match-iou), not 0.6\n");
  // The ranges of the trainer's check(): --match-iou is in (0, 1], --negative-iou in [0, 1] (and
  // at most --match-iou, above).
  for (const auto& [flag, value, range] : {std::tuple{"--match-iou", "1.5", "(0, 1]"},
                                           {"--match-iou", "0", "(0, 1]"},
                                           {"--negative-iou", "1.5", "[0, 1]"}}) {
    const std::string err = refused(dir, "range", std::string(" ") + flag + " " + value);
    EXPECT_EQ(err.rfind(std::string("vmrn train: ") + flag + ": a number in " + range + ", not '" +
                            value + "'\n",
                        0),
              0u)
        << err;
  }
}

// --mu and --negatives-per-positive reach train.json; values outside their ranges exit with 2.
TEST(VmrnCli, TrainLossWeightAndHardNegatives) {
  testing::TempDir dir;
  small_tensors(dir);
  const nlohmann::json j = trained_options(dir, "weights", " --mu 0.75 --negatives-per-positive 2");
  EXPECT_EQ(j.at("mu"), 0.75);
  EXPECT_EQ(j.at("negatives_per_positive"), 2);
  const nlohmann::json defaults = trained_options(dir, "defaults", "");
  EXPECT_EQ(defaults.at("mu"), 0.5);
  EXPECT_EQ(defaults.at("negatives_per_positive"), 3);
  EXPECT_EQ(
      refused(dir, "mu", " --mu 1.5").rfind("vmrn train: --mu: a number in [0, 1], not '1.5'\n", 0),
      0u);
  EXPECT_EQ(
      refused(dir, "negatives", " --negatives-per-positive 0")
          .rfind("vmrn train: --negatives-per-positive: a whole number of at least 1, not '0'\n",
                 0),
      0u);
  EXPECT_EQ(
      refused(dir, "half", " --negatives-per-positive 2.5")
          .rfind("vmrn train: --negatives-per-positive: a whole number of at least 1, not '2.5'\n",
                 0),
      0u);
}

// --assign and --atss-top-k reach train.json (the defaults: atss, 9); others exit with 2.
TEST(VmrnCli, TrainAssignment) {
  testing::TempDir dir;
  small_tensors(dir);
  const nlohmann::json j = trained_options(dir, "iou", " --assign iou");
  EXPECT_EQ(j.at("assignment"), "iou");
  const nlohmann::json k = trained_options(dir, "atss", " --assign atss --atss-top-k 4");
  EXPECT_EQ(k.at("assignment"), "atss");
  EXPECT_EQ(k.at("atss_top_k"), 4);
  const nlohmann::json defaults = trained_options(dir, "defaults", "");
  EXPECT_EQ(defaults.at("assignment"), "atss");
  EXPECT_EQ(defaults.at("atss_top_k"), 9);
  const std::string nearest = refused(dir, "nearest", " --assign nearest");
  EXPECT_NE(nearest.find("--assign: nearest not in {iou,atss}"), std::string::npos) << nearest;
  EXPECT_EQ(refused(dir, "k", " --assign atss --atss-top-k 0")
                .rfind("vmrn train: --atss-top-k: a whole number in [1, 64], not '0'\n", 0),
            0u);
}

// --class-head-maps, --class-head-convs, --relation-context and --thin-boxes reach train.json
// (the defaults: 1, 0, 0, off); out of range or beside --no-class-head exits with 2.
TEST(VmrnCli, TrainSecondStageAndRelationContext) {
  testing::TempDir dir;
  small_tensors(dir);
  const nlohmann::json j = trained_options(
      dir, "staged", " --class-head-maps 2 --class-head-convs 1 --relation-context 2 --thin-boxes");
  EXPECT_EQ(j.at("thin_boxes"), true);
  EXPECT_EQ(j.at("class_head_maps"), 2);
  EXPECT_EQ(j.at("class_head_convs"), 1);
  EXPECT_EQ(j.at("relation_context"), 2);
  const nlohmann::json defaults = trained_options(dir, "defaults", "");
  EXPECT_EQ(defaults.at("class_head_maps"), 1);
  EXPECT_EQ(defaults.at("class_head_convs"), 0);
  EXPECT_EQ(defaults.at("relation_context"), 0);
  EXPECT_EQ(defaults.at("thin_boxes"), false);
  EXPECT_EQ(refused(dir, "maps", " --class-head-maps 3")
                .rfind("vmrn train: --class-head-maps: a whole number in [1, 2], not '3'\n", 0),
            0u);
  EXPECT_EQ(refused(dir, "convs", " --class-head-convs 5")
                .rfind("vmrn train: --class-head-convs: a whole number in [0, 4], not '5'\n", 0),
            0u);
  EXPECT_EQ(refused(dir, "context", " --relation-context 9")
                .rfind("vmrn train: --relation-context: a whole number in [0, 4], not '9'\n", 0),
            0u);
  const std::string both = refused(dir, "both", " --no-class-head --class-head-convs 1");
  EXPECT_EQ(both.rfind("vmrn train: --no-class-head excludes --class-head-convs\n", 0), 0u) << both;
}

TEST(VmrnCli, TrainBackboneDepth) {
  testing::TempDir dir;
  small_tensors(dir);
  const nlohmann::json j =
      trained_options(dir, "deeper", " --stride4-convs 0 --stride8-convs 2 --stride16-convs 1");
  EXPECT_EQ(j.at("stride4_convs"), 0);
  EXPECT_EQ(j.at("stride8_convs"), 2);
  EXPECT_EQ(j.at("stride16_convs"), 1);
  EXPECT_EQ(refused(dir, "vgg", " --config vgg16 --stride8-convs 2"),
            "train: --stride8-convs is for compact (vgg16 has its own layers)\n");
  for (const std::string flag : {"--stride4-convs", "--stride8-convs", "--stride16-convs"}) {
    const std::string err = refused(dir, "range", " " + flag + " 17");
    EXPECT_EQ(err.rfind("vmrn train: " + flag + ": a whole number in [0, 16], not '17'\n", 0), 0u)
        << err;
  }
}

TEST(VmrnCli, TrainStemAndStride8Channels) {
  testing::TempDir dir;
  small_tensors(dir);
  nlohmann::json j = trained_options(dir, "default", "");
  EXPECT_EQ(j.at("patch_stem"), false);
  EXPECT_EQ(j.at("stride8_channels"), 64);
  j = trained_options(dir, "wider", " --stem patch --stride8-channels 96");
  EXPECT_EQ(j.at("patch_stem"), true);
  EXPECT_EQ(j.at("stride8_channels"), 96);
  EXPECT_EQ(trained_options(dir, "convs", " --stem convs").at("patch_stem"), false);
  EXPECT_EQ(refused(dir, "vgg", " --config vgg16 --stem convs"),
            "train: --stem is for compact (vgg16 has its own layers)\n");
  EXPECT_EQ(refused(dir, "vgg", " --config vgg16 --stride8-channels 64"),
            "train: --stride8-channels is for compact (vgg16 has its own layers)\n");
  std::string err = refused(dir, "range", " --stride8-channels 0");
  EXPECT_EQ(err.rfind("vmrn train: --stride8-channels: a whole number in [1, 512], not '0'\n", 0),
            0u)
      << err;
  err = refused(dir, "stem", " --stem pixels");
  EXPECT_NE(err.find("--stem"), std::string::npos) << err;
}

// --rotate reaches train.json (quarter turns; by default, and with --no-rotate, the images keep
// their up), and goes with the augmentation, so not with --no-augment.
TEST(VmrnCli, TrainRotate) {
  testing::TempDir dir;
  small_tensors(dir);
  EXPECT_EQ(trained_options(dir, "default", "").at("rotate"), false);
  const nlohmann::json j = trained_options(dir, "upright", " --no-rotate");
  EXPECT_EQ(j.at("rotate"), false);
  EXPECT_EQ(j.at("augment"), true);
  EXPECT_EQ(trained_options(dir, "turned", " --rotate").at("rotate"), true);
  std::string err = refused(dir, "both", " --no-augment --no-rotate");
  EXPECT_EQ(err.rfind("vmrn train: --no-augment excludes --no-rotate\n", 0), 0u) << err;
  err = refused(dir, "either", " --rotate --no-rotate");
  EXPECT_EQ(err.rfind("vmrn train: --rotate excludes --no-rotate\n", 0), 0u) << err;
}

// --max-expand reaches train.json (2 by default; 1: no zoom-out), is in [1, 4], and goes with the
// augmentation, so not with --no-augment.
TEST(VmrnCli, TrainMaxExpand) {
  testing::TempDir dir;
  small_tensors(dir);
  EXPECT_EQ(trained_options(dir, "default", "").at("max_expand"), 2.0);
  EXPECT_EQ(trained_options(dir, "none", " --max-expand 1").at("max_expand"), 1.0);
  EXPECT_EQ(trained_options(dir, "more", " --max-expand 1.25").at("max_expand"), 1.25);
  std::string err = refused(dir, "both", " --no-augment --max-expand 1");
  EXPECT_EQ(err.rfind("vmrn train: --no-augment excludes --max-expand\n", 0), 0u) << err;
  for (const std::string value : {"0.5", "4.5"}) {
    err = refused(dir, "range", " --max-expand " + value);
    EXPECT_EQ(err.rfind("vmrn train: --max-expand: a number in [1, 4], not '" + value + "'\n", 0),
              0u)
        << err;
  }
}

TEST(VmrnCli, TrainEma) {
  testing::TempDir dir;
  small_tensors(dir);
  EXPECT_EQ(trained_options(dir, "default", "").at("ema"), 0.999);
  EXPECT_EQ(trained_options(dir, "none", " --ema 0").at("ema"), 0.0);
  EXPECT_EQ(trained_options(dir, "ema", " --ema 0.99").at("ema"), 0.99);
  // 1 passes the command's check; train() refuses it (the average would never move).
  // [0, 1), as the trainer's check(): 1 is refused by the command line itself.
  for (const std::string value : {"1", "1.5"}) {
    const std::string err = refused(dir, "range", " --ema " + value);
    EXPECT_EQ(err.rfind("vmrn train: --ema: a number in [0, 1), not '" + value + "'\n", 0), 0u)
        << err;
  }
}

// The class head: on by default (and with --class-head), train.json and the run's metrics say
// so; off with --no-class-head.
TEST(VmrnCli, TrainClassHead) {
  testing::TempDir dir;
  small_tensors(dir);
  EXPECT_EQ(trained_options(dir, "default", "").at("class_head"), true);
  EXPECT_NE(read_file(dir / "default" / "metrics.jsonl").find("\"class_boxes\""),
            std::string::npos);
  EXPECT_EQ(trained_options(dir, "head", " --class-head").at("class_head"), true);
  EXPECT_EQ(trained_options(dir, "none", " --no-class-head").at("class_head"), false);
  EXPECT_EQ(read_file(dir / "none" / "metrics.jsonl").find("\"class_boxes\""), std::string::npos);
  const std::string err = refused(dir, "both", " --class-head --no-class-head");
  EXPECT_EQ(err.rfind("vmrn train: --no-class-head excludes --class-head\n", 0), 0u) << err;
}

// --lambda: pairs by default, a number in [0, 1], or pairs; anything else is refused.
TEST(VmrnCli, TrainLambda) {
  testing::TempDir dir;
  small_tensors(dir);
  const nlohmann::json plain = trained_options(dir, "default", "");
  EXPECT_EQ(plain.at("lambda_by_pairs"), true);
  const nlohmann::json half = trained_options(dir, "half", " --lambda 0.5");
  EXPECT_EQ(half.at("lambda"), 0.5);
  EXPECT_EQ(half.at("lambda_by_pairs"), false);
  EXPECT_EQ(trained_options(dir, "quarter", " --lambda 0.25").at("lambda"), 0.25);
  EXPECT_EQ(trained_options(dir, "one", " --lambda 1").at("lambda"), 1.0);
  const nlohmann::json pairs = trained_options(dir, "pairs", " --lambda pairs");
  EXPECT_EQ(pairs.at("lambda_by_pairs"), true);
  EXPECT_EQ(pairs.at("lambda"), 0.5);
  for (const std::string value : {"1.5", "-0.1", "half", "0.5x", "nan", "Pairs"}) {
    const std::string err = refused(dir, "bad", " --lambda " + value);
    EXPECT_EQ(
        err.rfind("vmrn train: --lambda: a number in [0, 1] or pairs, not '" + value + "'\n", 0),
        0u)
        << err;
  }
}

// --class-score and --class-max-detections: the class head's training boxes, kept in train.json
// (the trainer's tests follow them into the checkpoint's config); refused out of range or
// with --no-class-head.
TEST(VmrnCli, TrainClassHeadBoxes) {
  testing::TempDir dir;
  small_tensors(dir);
  const nlohmann::json plain = trained_options(dir, "default", " --class-head");
  EXPECT_EQ(plain.at("class_score"), 0.05);
  EXPECT_EQ(plain.at("class_max_detections"), 24);
  const nlohmann::json set =
      trained_options(dir, "set", " --class-head --class-score 0.3 --class-max-detections 12");
  EXPECT_EQ(set.at("class_score"), 0.3);
  EXPECT_EQ(set.at("class_max_detections"), 12);
  for (const auto& [flags, message] :
       {std::pair{" --class-head --class-score 1.5",
                  "--class-score: a number in [0, 1], not '1.5'"},
        {" --class-head --class-score nan", "--class-score: a number in [0, 1], not 'nan'"},
        {" --class-head --class-score 0.3x", "--class-score: a number in [0, 1], not '0.3x'"},
        {" --class-head --class-max-detections 0",
         "--class-max-detections: a whole number of at least 1, not '0'"},
        {" --class-head --class-max-detections 2.5",
         "--class-max-detections: a whole number of at least 1, not '2.5'"},
        {" --no-class-head --class-score 0.3", "--no-class-head excludes --class-score"},
        {" --no-class-head --class-max-detections 12",
         "--no-class-head excludes --class-max-detections"}}) {
    const std::string err = refused(dir, "bad", flags);
    EXPECT_EQ(err.rfind("vmrn train: " + std::string(message) + "\n", 0), 0u) << flags << err;
  }
}

// predict --weights: the averaged weights by default when the run kept them, the trained ones on
// request; a run without them has only the trained ones.
TEST(VmrnCli, PredictWeights) {
  testing::TempDir dir;
  small_tensors(dir);
  const fs::path sample = testing::test_data_dir() / "sample";
  ASSERT_EQ(train_one_step(dir, "ema", " --ema 0.5").exit_code, 0);
  ASSERT_EQ(train_one_step(dir, "plain", " --ema 0").exit_code, 0);
  const auto predict = [&](const std::string& run, const std::string& flags,
                           const std::string& name) {
    return vmrn("predict --model " + q(dir / run) + " --data " + q(sample) + " -o " +
                q(dir / name) + " --threads 1" + flags);
  };
  for (const auto& [run, flags, name] : {std::tuple{"ema", "", "best.json"},
                                         {"ema", " --weights averaged", "averaged.json"},
                                         {"ema", " --weights trained", "trained.json"},
                                         {"plain", "", "plain.json"},
                                         {"plain", " --weights trained", "plain-trained.json"}}) {
    const Result r = predict(run, flags, name);
    EXPECT_EQ(r.exit_code, 0) << flags << r.err;
  }
  EXPECT_EQ(read_file(dir / "best.json"), read_file(dir / "averaged.json"));
  EXPECT_NE(read_file(dir / "best.json"), read_file(dir / "trained.json"));
  EXPECT_EQ(read_file(dir / "plain.json"), read_file(dir / "plain-trained.json"));
  // The trained weights are the same run's with or without the average.
  EXPECT_EQ(read_file(dir / "trained.json"), read_file(dir / "plain.json"));
  const Result r = predict("plain", " --weights averaged", "none.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "plain" / "checkpoint.pt").string() +
                       ": the checkpoint holds no averaged weights (a run without --ema)\n");
  EXPECT_FALSE(fs::exists(dir / "none.json"));
  EXPECT_EQ(predict("plain", " --weights newest", "bad.json").exit_code, 2);
}

// predict --flip and bench --flip: another predictions file that vmrd eval reads, and the bench
// table says it timed both passes.
TEST(VmrnCli, PredictAndBenchFlip) {
  testing::TempDir dir;
  small_tensors(dir);
  const fs::path sample = testing::test_data_dir() / "sample";
  ASSERT_EQ(train_one_step(dir, "run", "").exit_code, 0);
  for (const auto& [flags, name] : {std::pair{"", "plain.json"}, {" --flip", "flip.json"}}) {
    const Result r = vmrn("predict --model " + q(dir / "run") + " --data " + q(sample) +
                          " --split trainval -o " + q(dir / name) + " --threads 1" + flags);
    ASSERT_EQ(r.exit_code, 0) << flags << r.err;
  }
  EXPECT_NE(read_file(dir / "plain.json"), read_file(dir / "flip.json"));
  EXPECT_EQ(vmrn::read_predictions(dir / "flip.json").images.size(),
            vmrn::read_predictions(dir / "plain.json").images.size());
  const std::string eval = std::string(VMRD_EXE) + " eval " + q(sample) +
                           " --split trainval --pred " + q(dir / "flip.json") + " > " +
                           q(dir / "eval.txt") + " 2>&1";
  EXPECT_EQ(std::system(eval.c_str()), 0) << read_file(dir / "eval.txt");
  const Result bench = vmrn("bench --model " + q(dir / "run") + " --runs 1 --objects 2 --flip" +
                            " --threads 1 --data " + q(dir / "t.h5"));
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  EXPECT_NE(bench.out.find(", flipped pass too (--flip)\n"), std::string::npos) << bench.out;
  EXPECT_EQ(vmrn("predict --model " + q(dir / "run") + " --data " + q(sample) + " -o " +
                 q(dir / "x.json") + " --flip 2")
                .exit_code,
            2);
}

// Every number option of train, predict, bench and report refuses a value out of its range with
// what it takes (apps/common/cli_checks.hpp), exit 2, before anything is written.
TEST(VmrnCli, NumberOptionsRefuseWithWhatTheyTake) {
  testing::TempDir dir;
  small_tensors(dir);
  const std::string train =
      "train --data " + q(dir / "t.h5") + " --out " + q(dir / "run") + " --iters 1";
  const std::string predict =
      "predict --model " + q(dir.path()) + " --data " + q(dir.path()) + " -o " + q(dir / "p.json");
  const std::string report =
      "report --run " + q(dir.path()) + " --data " + q(dir.path()) + " --pred " + q(dir / "p.json");
  for (const auto& [command, flags, message] :
       {std::tuple{train, " --batch 0", "train: --batch: a whole number of at least 1, not '0'"},
        {train, " --batch 2.5", "train: --batch: a whole number of at least 1, not '2.5'"},
        {train, " --threads 0", "train: --threads: a whole number of at least 1, not '0'"},
        {train, " --seed -1",
         "train: --seed: a whole number in [0, 18446744073709551615], not '-1'"},
        {train, " --lr 0", "train: --lr: a positive number, not '0'"},
        {train, " --lr inf", "train: --lr: a positive number, not 'inf'"},
        {train, " --relation-lr -2", "train: --relation-lr: a positive number, not '-2'"},
        {train, " --warmup -1", "train: --warmup: a whole number of at least 0, not '-1'"},
        {train, " --checkpoint-every 0",
         "train: --checkpoint-every: a whole number of at least 1, not '0'"},
        {"train --data " + q(dir / "t.h5") + " --out " + q(dir / "run") + " --iters 0", "",
         "train: --iters: a whole number of at least 1, not '0'"},
        {"train --data " + q(dir / "t.h5") + " --out " + q(dir / "run") + " --minutes 0", "",
         "train: --minutes: a positive number, not '0'"},
        {predict, " --threads 0", "predict: --threads: a whole number of at least 1, not '0'"},
        {predict, " --rel-threshold 2", "predict: --rel-threshold: a number in [0, 1], not '2'"},
        {std::string("bench --config compact"), " --runs 0",
         "bench: --runs: a whole number of at least 1, not '0'"},
        {std::string("bench --config compact"), " --threads -1",
         "bench: --threads: a whole number of at least 1, not '-1'"},
        {std::string("bench --config compact"), " --objects 2,1",
         "bench: --objects: a whole number in [2, 100], not '1'"},
        {report, " --rel-threshold 1.5", "report: --rel-threshold: a number in [0, 1], not '1.5'"},
        {report, " --images -1", "report: --images: a whole number of at least 0, not '-1'"}}) {
    const Result r = vmrn(command + flags);
    EXPECT_EQ(r.exit_code, 2) << command << flags;
    EXPECT_EQ(r.err.rfind("vmrn " + std::string(message) + "\n", 0), 0u) << flags << r.err;
    EXPECT_FALSE(fs::exists(dir / "run")) << flags;
    EXPECT_FALSE(fs::exists(dir / "p.json")) << flags;
  }
}

TEST(VmrnCli, UsageErrorsExitWithTwo) {
  testing::TempDir dir;
  testing::write_text(dir / "t.h5", "not hdf5\n");
  const std::string base = "train --data " + q(dir / "t.h5") + " --out " + q(dir / "run");
  Result r = vmrn(base);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--iters or --minutes is required"), std::string::npos) << r.err;
  r = vmrn(base + " --iters 2 --minutes 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
  r = vmrn(base + " --iters 2 --config resnet");
  EXPECT_EQ(r.exit_code, 2);
  r = vmrn(base + " --iters 2 --rel-data sometimes");
  EXPECT_EQ(r.exit_code, 2);
  r = vmrn(base + " --iters 1");  // parses, but the file is not a tensor file
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("t.h5"), std::string::npos) << r.err;
}

// vmrn compare: the logs of two run folders in one picture and a table of their last validations;
// each refusal names what is wrong, exits 2 and writes no picture.
TEST(VmrnCli, CompareDrawsRunsAndTabulatesTheirLastValidations) {
  const testing::TempDir dir;
  for (const char* name : {"a", "b", "empty"}) fs::create_directories(dir / "exp" / name);
  testing::write_text(dir / "exp/a/metrics.jsonl",
                      "{\"iteration\": 1, \"detection\": 9, \"seconds\": 30}\n"
                      "{\"iteration\": 2, \"detection\": 8, \"seconds\": 60}\n");
  testing::write_text(dir / "exp/a/val.jsonl",
                      "{\"iteration\": 2, \"mAP\": 0.5, \"rel_accuracy\": 0.75, \"obj_recall\": "
                      "0.25, \"obj_precision\": 0.125, \"img_accuracy\": 0.0625, \"weights\": "
                      "\"averaged\"}\n");
  testing::write_text(dir / "exp/b/metrics.jsonl",
                      "{\"iteration\": 5, \"detection\": 7, \"seconds\": 600}\n");
  const fs::path png = dir / "cmp.png";
  const std::string runs = q(dir / "exp/a") + " " + q(dir / "exp/b");
  const std::string table =
      "run  iterations  minutes  validated at    mAP   Rel.  Obj. Rec.  Obj. Prec.  Img.  "
      "weights\n"
      "a             2      1.0             2  50.00  75.00      25.00       12.50  6.25  "
      "averaged\n"
      "b             5     10.0             -      -      -          -           -     -  -\n";
  for (const std::string axis : {"iteration", "minutes"}) {
    const Result r = vmrn("compare " + runs + " -o " + q(png) + " --x " + axis);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, table + "wrote " + png.string() + " (2 runs, by " + axis + ")\n");
    // A PNG of the documented width (its IHDR chunk: the width, big-endian, at byte 16).
    const std::string bytes = read_file(png);
    ASSERT_GT(bytes.size(), 24u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    EXPECT_EQ(bytes.substr(16, 4), std::string("\0\0\x07\x08", 4));  // 1800
    fs::remove(png);
  }
  EXPECT_EQ(vmrn("compare " + runs + " -o " + q(png)).out,
            table + "wrote " + png.string() + " (2 runs, by iteration)\n");  // the default axis
  fs::remove(png);

  std::string eight;
  for (int k = 0; k < 8; ++k) eight += " " + q(dir / "exp/a");
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {runs + " " + q(dir / "exp/none") + " -o " + q(png),
            (dir / "exp/none").string() + ": no such run folder\n"},
           {q(dir / "exp/empty") + " -o " + q(png),
            (dir / "exp/empty/metrics.jsonl").string() + ": cannot open\n"},
           {runs + " -o " + q(dir / "cmp.jpg"),
            (dir / "cmp.jpg").string() + ": the picture is a PNG file: name it FILE.png\n"},
           {eight + " -o " + q(png), "compare: at most 7 runs, a colour each, not 8\n"},
           {runs + " -o " + q(png) + " --x hours",
            "vmrn compare: --x: hours not in {iteration,minutes}\nRun 'vmrn compare --help' for "
            "usage.\n"}}) {
    const Result r = vmrn("compare " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, message) << args;
    EXPECT_FALSE(fs::exists(png)) << args;
    EXPECT_FALSE(fs::exists(dir / "cmp.jpg")) << args;
  }
}

}  // namespace
}  // namespace vmrd

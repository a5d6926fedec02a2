// The training loop: the run folder's files, the warm-up and schedule, and a run stopped and
// resumed ending exactly where the uninterrupted run ends.
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/temp_dir.hpp"
#include "vmrd/tensors.hpp"
#include "vmrn/checkpoint.hpp"
#include "vmrn/trainer.hpp"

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

std::vector<at::Tensor> checkpoint_parameters(const std::filesystem::path& path) {
  Vmrn net(read_checkpoint_config(path));
  torch::optim::SGD opt(net->parameters(), torch::optim::SGDOptions(0.1).momentum(0.9));
  load_checkpoint(path, *net, opt);
  return net->parameters();
}

TEST(Trainer, ResumedRunEndsExactlyWhereTheUninterruptedOneEnds) {
  vmrd::testing::TempDir dir;
  vmrd::TensorExportOptions tensors;
  tensors.size = 64;
  vmrd::export_tensors(vmrd::testing::test_data_dir() / "sample", dir / "t.h5", tensors);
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
  {
    // The data path is stored absolute, so that --resume works from any working directory.
    std::ifstream in(o.out / "train.json");
    const nlohmann::json options = nlohmann::json::parse(in);
    EXPECT_TRUE(std::filesystem::path(options.at("data").get<std::string>()).is_absolute());
  }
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
  vmrd::TensorExportOptions tensors;
  tensors.size = 64;
  vmrd::export_tensors(vmrd::testing::test_data_dir() / "sample", dir / "t.h5", tensors);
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
  const cv::Mat curves = cv::imread((o.out / "curves.png").string());
  EXPECT_FALSE(curves.empty());
  {
    std::ifstream in(o.out / "train.json");
    const nlohmann::json options = nlohmann::json::parse(in);
    EXPECT_TRUE(std::filesystem::path(options.at("val").get<std::string>()).is_absolute());
  }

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
    vmrd::TensorExportOptions tensors;
    tensors.size = 64;
    vmrd::export_tensors(vmrd::testing::test_data_dir() / "sample", dir / "t.h5", tensors);
    o.data = dir / "t.h5";
    train(o);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "device 'gpu': use auto, cpu, cuda or cuda:N");
  }
}

}  // namespace
}  // namespace vmrn

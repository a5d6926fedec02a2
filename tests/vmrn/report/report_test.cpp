// The run report on the worked example of docs/evaluation.md (tests/data/eval-example): the
// paper's table with the numbers the page gives, metrics.json, the curves and the pictures; a
// missing image, a run without logs, and the errors.
#include "vmrn/report/report.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/temp_dir.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrn/report/curves.hpp"

namespace vmrn {
namespace {

namespace fs = std::filesystem;
using vmrd::testing::TempDir;
using vmrd::testing::write_text;

// A copy of the worked example and a run folder beside it.
struct Example {
  TempDir dir;
  fs::path data = dir / "data";
  fs::path run = dir / "run";
  fs::path predictions = dir / "data" / "predictions.json";

  Example() {
    fs::copy(vmrd::testing::test_data_dir() / "eval-example", data, fs::copy_options::recursive);
    fs::create_directories(run);
  }

  void write_logs() const {
    write_text(run / "train.json",
               R"({"data": "/somewhere/train.h5", "config": "compact", "seed": 7, "batch_size": 8,
 "augment": true, "rotate": false, "lr": 0.001, "momentum": 0.9, "weight_decay": 0.0005,
 "max_expand": 1.5, "ema": 0.999, "lr_steps": [3],
 "lr_decay_at": [], "gamma": 0.1, "warmup": 1, "relation_grad": false, "rel_data": "offline",
 "masks": true, "geometry": false, "top_down": true, "match_iou": 0.5, "negative_iou": 0.4,
 "stride4_convs": 0, "stride8_convs": 3, "stride16_convs": 2, "patch_stem": true,
 "stride8_channels": 96, "relation_lr_scale": 10, "mu": 0.75,
 "checkpoint_every": 2, "device": "cpu"})");
    write_text(run / "metrics.jsonl",
               "{\"iteration\": 1, \"lr\": 0.001, \"loss\": 11, \"detection\": 22, \"loc\": 2, "
               "\"conf\": 20, \"online\": 0, \"offline\": 0, \"online_pairs\": 0, "
               "\"offline_pairs\": 0, \"seconds\": 20.5, \"images_per_second\": 4}\n"
               "{\"iteration\": 2, \"lr\": 0.001, \"loss\": 10, \"detection\": 19, \"loc\": 2, "
               "\"conf\": 17, \"online\": 0, \"offline\": 1, \"online_pairs\": 0, "
               "\"offline_pairs\": 12, \"seconds\": 3700, \"images_per_second\": 6}\n"
               "{\"iteration\": 3, \"lr\": 0.0001, \"loss\": 9, \"detection\": 17, \"loc\": 2, "
               "\"conf\": 15, \"online\": 0, \"offline\": 1, \"online_pairs\": 0, "
               "\"offline_pairs\": 12, \"seconds\": 3725.4, \"images_per_second\": 8}\n"
               "{\"iteration\": 4, \"lr\": 0.0");  // torn
  }

  ReportOptions options() const {
    ReportOptions o;
    o.run = run;
    o.data = data;
    o.split = "test";
    o.predictions = predictions;
    return o;
  }
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Report, WorkedExample) {
  Example ex;
  ex.write_logs();
  const ReportResult r = write_report(ex.options());
  EXPECT_EQ(r.report, ex.run / "report.md");
  const std::string md = vmrd::read_file(r.report);

  EXPECT_EQ(md.rfind("# VMRN run report\n", 0), 0u) << md;
  // docs/evaluation.md: mAP 75.00, Rel. 83.33, Obj. Rec. 16.67, Obj. Prec. 16.67, Img. 0.00.
  EXPECT_TRUE(contains(md,
                       "| Model | mAP (%) | Rel. (%) | Obj. Rec. (%) | Obj. Prec. (%) | "
                       "Img. (%) |\n"))
      << md;
  EXPECT_TRUE(contains(md, "| compact | 75.0 | 83.3 | 16.7 | 16.7 | 0.0 |\n")) << md;
  EXPECT_TRUE(contains(md, "Relation score threshold: 0.5 (the predictions file's)")) << md;
  EXPECT_TRUE(contains(md, "Pairs on detections: 1 right, 5 wrong, of 6 ground-truth pairs")) << md;
  EXPECT_TRUE(contains(md, "Pairs on ground-truth boxes (Rel.): 5 right of 6.")) << md;
  EXPECT_TRUE(contains(md, "| 4 | 1 | 0 | 0.0 |\n")) << md;  // Img. by number of objects
  EXPECT_TRUE(contains(md, "| box | 1 | 1 | 0.0 |\n")) << md;
  EXPECT_TRUE(contains(md, "| notebook | 1 | 1 | 100.0 |\n")) << md;
  EXPECT_TRUE(contains(md, "| knife | 1 | 1 | 100.0 |\n")) << md;
  EXPECT_TRUE(contains(md, "| cup | 1 | 2 | 100.0 |\n")) << md;
  EXPECT_FALSE(contains(md, "| banana |")) << md;  // no ground truth
  EXPECT_TRUE(contains(md, "27 classes without ground truth in the split not shown.")) << md;
  // The training table, from train.json and the log (the torn line skipped).
  EXPECT_TRUE(contains(md, "| config | compact |\n")) << md;
  EXPECT_TRUE(contains(md, "| iterations | 3 |\n")) << md;
  EXPECT_TRUE(contains(md, "| training time | 1:02:05 (h:mm:ss) |\n")) << md;
  EXPECT_TRUE(contains(md, "| images/s | 6.00 (mean over the 3 iterations logged) |\n")) << md;
  EXPECT_TRUE(contains(md, "| learning rate | 0.001, x 0.1 at iterations 3; last 0.0001 |\n"))
      << md;
  EXPECT_TRUE(contains(md, "| optimiser | SGD (Nesterov) |\n")) << md;  // no "optimizer"
  EXPECT_TRUE(contains(md, "| momentum (Nesterov) | 0.9 |\n")) << md;
  EXPECT_TRUE(
      contains(md, "| weights: moving average | decay 0.999 (validation and predict use it) |\n"))
      << md;
  EXPECT_TRUE(contains(md, "| rel_data | offline |\n")) << md;
  EXPECT_TRUE(contains(md, "| relation_grad | false |\n")) << md;
  EXPECT_TRUE(contains(md, "| top-down path | true |\n")) << md;
  EXPECT_TRUE(contains(md, "| augmentation | true |\n")) << md;
  EXPECT_TRUE(contains(md, "| augmentation: quarter turns | false |\n")) << md;
  EXPECT_TRUE(contains(md, "| augmentation: zoom-out | up to 1.5x each side, half the images |\n"))
      << md;
  EXPECT_TRUE(contains(md, "| backbone: stem | one 4x4 convolution of stride 4 |\n")) << md;
  EXPECT_TRUE(contains(md, "| backbone: channels at stride 8 | 96 |\n")) << md;
  EXPECT_TRUE(contains(md, "| backbone: convolutions after the stride-4 one | 0 |\n")) << md;
  EXPECT_TRUE(contains(md, "| backbone: convolutions after the stride-8 one | 3 |\n")) << md;
  EXPECT_TRUE(contains(md, "| backbone: convolutions after the stride-16 one | 2 |\n")) << md;
  EXPECT_TRUE(contains(md, "| default boxes: positive from IoU | 0.5 |\n")) << md;
  EXPECT_TRUE(contains(md, "| default boxes: negatives below IoU | 0.4 |\n")) << md;
  // No negatives_per_positive: a run from before the option, which mined 3.
  EXPECT_TRUE(contains(md, "| default boxes: hard negatives per positive | 3 |\n")) << md;
  EXPECT_TRUE(contains(md, "| loss: detection weight (mu) | 0.75 |\n")) << md;
  EXPECT_TRUE(contains(md, "| relation head: spatial masks | true |\n")) << md;
  EXPECT_TRUE(contains(md, "| relation head: pair geometry | false |\n")) << md;
  EXPECT_TRUE(contains(md, "| relation head: rate x | 10 |\n")) << md;
  EXPECT_TRUE(contains(md, "| final loss: online relation | n/a |\n")) << md;  // never positive
  EXPECT_TRUE(contains(md, "| final loss: offline relation | 1 |\n")) << md;
  EXPECT_FALSE(contains(md, "final loss: class head")) << md;  // no --class-head
  EXPECT_FALSE(contains(md, "lambda")) << md;  // offline data only: it has the whole weight
  EXPECT_TRUE(contains(md, "![training curves](curves.png)")) << md;
  EXPECT_TRUE(contains(md, "![00001](report/00001.png)")) << md;

  // The metrics, as vmrd eval --json gives them.
  ASSERT_TRUE(r.metrics.map.has_value());
  EXPECT_EQ(*r.metrics.map, 0.7500000000000002);
  const nlohmann::json j =
      nlohmann::json::parse(vmrd::read_file(ex.run / "report" / "metrics.json"));
  EXPECT_EQ(j.at("mAP").get<double>(), *r.metrics.map);
  EXPECT_EQ(j.at("rel_accuracy").get<double>(), 5.0 / 6.0);
  EXPECT_EQ(j.at("obj_recall").get<double>(), 1.0 / 6.0);

  // The pictures and the curves.
  ASSERT_EQ(r.pictures.size(), 1u);
  EXPECT_EQ(r.pictures[0], ex.run / "report" / "00001.png");
  const cv::Mat picture = cv::imread(r.pictures[0].string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(picture.empty());
  EXPECT_GT(picture.cols, 640);  // the image and the panel beside it
  EXPECT_GE(picture.rows, 480);
  const cv::Mat curves = cv::imread((ex.run / "curves.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(curves.empty());
  EXPECT_EQ(curves.cols, kCurvesWidth);
  EXPECT_EQ(curves.rows, kCurvesHeight);

  // The same inputs give the same report.
  const std::string before = vmrd::read_file(r.pictures[0]);
  write_report(ex.options());
  EXPECT_EQ(vmrd::read_file(r.report), md);
  EXPECT_EQ(vmrd::read_file(r.pictures[0]), before);
}

TEST(Report, RelationThresholdOverridesTheFile) {
  Example ex;
  ReportOptions o = ex.options();
  o.relation_threshold = 0.3;  // keeps the knife (0.40): it matches, and its pairs are right
  const ReportResult r = write_report(o);
  EXPECT_EQ(r.metrics.tp, 3u);
  EXPECT_EQ(r.metrics.fp, 7u);
  const std::string md = vmrd::read_file(r.report);
  EXPECT_TRUE(contains(md, "| 75.0 | 83.3 | 50.0 | 30.0 | 0.0 |\n")) << md;
  EXPECT_TRUE(contains(md, "Relation score threshold: 0.3 (given for the report)")) << md;
}

TEST(Report, ScheduleByFractionsOfTheRun) {
  Example ex;
  write_text(ex.run / "train.json",
             R"({"config": "compact", "lr": 0.01, "lr_steps": [], "lr_decay_at": [0.7, 0.9],
 "gamma": 0.1})");
  const std::string md = vmrd::read_file(write_report(ex.options()).report);
  EXPECT_TRUE(contains(md, "| learning rate | 0.01, x 0.1 at fractions 0.7, 0.9 of the run |\n"))
      << md;
}

// A compact run from before --stem and --stride8-channels had the stem of 3x3 convolutions and 64
// channels at stride 8; vgg16 has neither row.
TEST(Report, BackboneOfAnOlderCompactRun) {
  Example ex;
  write_text(ex.run / "train.json", R"({"config": "compact", "stride8_convs": 1})");
  std::string md = vmrd::read_file(write_report(ex.options()).report);
  EXPECT_TRUE(contains(md, "| backbone: stem | 3x3 convolutions of stride 2 |\n")) << md;
  EXPECT_TRUE(contains(md, "| backbone: channels at stride 8 | 64 |\n")) << md;
  EXPECT_TRUE(contains(md, "| backbone: convolutions after the stride-8 one | 1 |\n")) << md;
  write_text(ex.run / "train.json", R"({"config": "vgg16", "patch_stem": false})");
  md = vmrd::read_file(write_report(ex.options()).report);
  EXPECT_FALSE(contains(md, "backbone:")) << md;
}

// A run from before --no-rotate turned its images, and one from before --max-expand zoomed out
// up to twice each side; --max-expand 1 zooms out never; a run without augmentation did
// neither, so it has no rows for them.
TEST(Report, QuarterTurnsAndZoomOutOfAnOlderRun) {
  Example ex;
  write_text(ex.run / "train.json", R"({"config": "compact", "augment": true})");
  std::string md = vmrd::read_file(write_report(ex.options()).report);
  EXPECT_TRUE(contains(md, "| augmentation: quarter turns | true |\n")) << md;
  EXPECT_TRUE(contains(md, "| augmentation: zoom-out | up to 2x each side, half the images |\n"))
      << md;
  write_text(ex.run / "train.json", R"({"config": "compact", "augment": true, "max_expand": 1})");
  md = vmrd::read_file(write_report(ex.options()).report);
  EXPECT_TRUE(contains(md, "| augmentation: zoom-out | none |\n")) << md;
  write_text(ex.run / "train.json", R"({"config": "compact", "augment": false, "rotate": true})");
  md = vmrd::read_file(write_report(ex.options()).report);
  EXPECT_TRUE(contains(md, "| augmentation | false |\n")) << md;
  EXPECT_FALSE(contains(md, "quarter turns")) << md;
  EXPECT_FALSE(contains(md, "zoom-out")) << md;
}

TEST(Report, AdamRun) {
  Example ex;
  write_text(ex.run / "train.json",
             R"({"config": "compact", "optimizer": "adam", "lr": 0.001, "momentum": 0.9,
 "weight_decay": 0.01, "lr_steps": [], "lr_decay_at": [0.7, 0.9], "gamma": 0.1})");
  const std::string md = vmrd::read_file(write_report(ex.options()).report);
  EXPECT_TRUE(contains(md, "| optimiser | AdamW (decoupled weight decay) |\n")) << md;
  EXPECT_TRUE(contains(md, "| beta1 (beta2 0.999) | 0.9 |\n")) << md;
  EXPECT_TRUE(contains(md, "| weight decay | 0.01 |\n")) << md;
  EXPECT_FALSE(contains(md, "Nesterov")) << md;
  // A run from before --ema kept no average.
  EXPECT_TRUE(contains(md, "| weights: moving average | none |\n")) << md;
}

// A run with --class-head logs the class head's loss ("class"): its final value is a row.
TEST(Report, ClassHeadLoss) {
  Example ex;
  write_text(ex.run / "metrics.jsonl",
             "{\"iteration\": 1, \"loss\": 11, \"detection\": 22, \"class\": 3, "
             "\"seconds\": 1}\n"
             "{\"iteration\": 2, \"loss\": 10, \"detection\": 19, \"class\": 3, "
             "\"seconds\": 2}\n");
  const std::string md = vmrd::read_file(write_report(ex.options()).report);
  EXPECT_TRUE(
      contains(md, "| final loss: offline relation | n/a |\n| final loss: class head | 3 |\n"))
      << md;
}

// The relation loss's weights, where it has both kinds of data: --lambda X, --lambda pairs, and
// 0.5 for runs from before the option.
TEST(Report, RelationLossWeights) {
  Example ex;
  const std::string head = R"({"config": "compact", "lr": 0.001, "rel_data": "both")";
  for (const auto& [tail, row] : {std::pair{std::string("}"), std::string("0.5")},
                                  {R"(, "lambda": 0.25, "lambda_by_pairs": false})", "0.25"},
                                  {R"(, "lambda": 0.5, "lambda_by_pairs": true})",
                                   "by pairs (each batch's share of online pairs)"}}) {
    write_text(ex.run / "train.json", head + tail);
    const std::string md = vmrd::read_file(write_report(ex.options()).report);
    EXPECT_TRUE(contains(
        md, "| rel_data | both |\n| relation loss: online weight (lambda) | " + row + " |\n"))
        << md;
  }
}

TEST(Report, RunWithoutLogsAndImageMissing) {
  Example ex;
  fs::remove(ex.data / "JPEGImages" / "00001.jpg");
  const ReportResult r = write_report(ex.options());
  const std::string md = vmrd::read_file(r.report);
  EXPECT_TRUE(contains(md, "| run | 75.0 | 83.3 | 16.7 | 16.7 | 0.0 |\n")) << md;  // the folder
  EXPECT_TRUE(contains(md, "No curves: the run has no metrics.jsonl.")) << md;
  EXPECT_FALSE(fs::exists(ex.run / "curves.png"));
  // The picture is drawn over a grey canvas of the annotation's size.
  ASSERT_EQ(r.pictures.size(), 1u);
  const cv::Mat picture = cv::imread(r.pictures[0].string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(picture.empty());
  EXPECT_GT(picture.cols, 640);
  EXPECT_EQ(picture.at<cv::Vec3b>(2, 2), cv::Vec3b(190, 190, 190));
}

TEST(Report, NoPicturesAskedFor) {
  Example ex;
  ReportOptions o = ex.options();
  o.images = 0;
  const ReportResult r = write_report(o);
  EXPECT_TRUE(r.pictures.empty());
  EXPECT_FALSE(fs::exists(ex.run / "report" / "00001.png"));
  EXPECT_TRUE(contains(vmrd::read_file(r.report), "No pictures asked for.")) << r.report;
  EXPECT_TRUE(fs::exists(ex.run / "report" / "metrics.json"));
}

TEST(Report, Errors) {
  Example ex;
  ReportOptions o = ex.options();
  o.run = ex.dir / "no-run";
  try {
    write_report(o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), o.run.string() + ": no such run folder");
  }
  EXPECT_FALSE(fs::exists(o.run));

  o = ex.options();
  o.predictions = ex.dir / "missing.json";
  EXPECT_THROW(write_report(o), vmrd::ParseError);
  o = ex.options();
  o.split = "nosuchsplit";
  EXPECT_THROW(write_report(o), vmrd::ParseError);
  o = ex.options();
  o.data = ex.dir / "nodata";
  EXPECT_THROW(write_report(o), vmrd::ParseError);
  EXPECT_FALSE(fs::exists(ex.run / "report.md"));

  write_text(ex.run / "train.json", "{\"config\": ");
  EXPECT_THROW(write_report(ex.options()), std::runtime_error);
}

}  // namespace
}  // namespace vmrn

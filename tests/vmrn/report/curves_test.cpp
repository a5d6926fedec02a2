// The training curves: the run folder's logs read back exactly (torn and foreign lines skipped),
// and a picture of the documented size for any log, the same bytes for the same log.
#include "vmrn/report/curves.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/temp_dir.hpp"

namespace vmrn {
namespace {

using vmrd::testing::TempDir;
using vmrd::testing::write_text;

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

bool all_white(const cv::Mat& img) {
  return cv::countNonZero(img.reshape(1) != 255) == 0;
}

void expect_picture(const cv::Mat& img) {
  EXPECT_EQ(img.cols, kCurvesWidth);
  EXPECT_EQ(img.rows, kCurvesHeight);
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_FALSE(all_white(img));
  // White background: the corners are untouched.
  EXPECT_EQ(img.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(img.at<cv::Vec3b>(kCurvesHeight - 1, kCurvesWidth - 1), cv::Vec3b(255, 255, 255));
}

// A log of n iterations with the relation losses 0 before they start, and validations every
// `every` iterations (none when 0).
TrainingLog synthetic_log(int n, int every) {
  TrainingLog log;
  for (int i = 1; i <= n; ++i) {
    LossPoint p;
    p.iteration = i;
    p.seconds = 0.5 * i;
    p.lr = 1e-3;
    p.detection = 20 * std::exp(-i / 300.0) + 3 + std::sin(i * 0.7);
    p.offline = i > n / 4 ? 0.4 + 0.6 * std::exp(-i / 500.0) : 0;
    p.online = i > n / 2 && i % 5 != 0 ? 0.8 : 0;
    p.loss = 0.5 * p.detection + 0.25 * p.online + 0.25 * p.offline;
    p.images_per_second = 8;
    log.losses.push_back(p);
  }
  for (int i = every; every > 0 && i <= n; i += every) {
    ValPoint v;
    v.iteration = i;
    v.epoch = i / every;
    v.map = 0.5 * i / n;
    if (i > every) v.rel = 0.6;
    v.obj_recall = 0.3;
    v.obj_precision = 0.35;
    v.img = 0.1;
    log.validation.push_back(v);
  }
  return log;
}

TEST(Curves, ReadsLogsSkippingTornAndForeignLines) {
  TempDir dir;
  write_text(
      dir / "metrics.jsonl",
      "{\"iteration\": 1, \"lr\": 0.001, \"loss\": 12.5, \"detection\": 20.25, \"loc\": 3, "
      "\"conf\": 17, \"online\": 0, \"offline\": 1.125, \"online_pairs\": 0, "
      "\"offline_pairs\": 24, \"seconds\": 1.5, \"images_per_second\": 5.25}\n"
      "{\"lr\": 0.001, \"loss\": 1}\n"  // no iteration: skipped
      "\n"
      "[1, 2, 3]\n"  // not an object: skipped
      "{\"iteration\": 2, \"lr\": 0.0005, \"loss\": 10, \"detection\": 18, \"online\": 0.75, "
      "\"offline\": 1, \"online_pairs\": 6, \"offline_pairs\": 20, \"seconds\": 3.25, "
      "\"images_per_second\": 6.5, \"class\": 0.625, \"class_boxes\": 40}\n"
      "{\"iteration\": 3, \"lr\": 0.0005, \"lo");  // torn
  write_text(dir / "val.jsonl",
             "{\"iteration\": 2, \"epoch\": 1, \"seconds\": 4.5, \"images\": 30, \"mAP\": null, "
             "\"rel_accuracy\": 0.625, \"obj_recall\": 0.25, \"obj_precision\": 0.5, "
             "\"img_accuracy\": 0.125}\n"
             "{\"epoch\": 2}\n"
             "{\"iteration\": 4, \"epoch\": 2, \"seconds\": 9, \"images\": 30, \"mAP\": 0.375, "
             "\"rel_accuracy\": null, \"obj_recall\": 0.5, \"obj_precision\": 0.75, "
             "\"img_accuracy\": 0.25, \"weights\": \"averaged\"}\n"
             "{\"iteration\": 6, \"epo");

  const TrainingLog log = read_training_log(dir.path());
  ASSERT_EQ(log.losses.size(), 2u);
  const LossPoint& a = log.losses[0];
  EXPECT_EQ(a.iteration, 1);
  EXPECT_EQ(a.lr, 0.001);
  EXPECT_EQ(a.loss, 12.5);
  EXPECT_EQ(a.detection, 20.25);
  EXPECT_EQ(a.online, 0.0);
  EXPECT_EQ(a.offline, 1.125);
  EXPECT_EQ(a.online_pairs, 0);
  EXPECT_EQ(a.offline_pairs, 24);
  EXPECT_EQ(a.seconds, 1.5);
  EXPECT_EQ(a.images_per_second, 5.25);
  EXPECT_EQ(a.cls, 0.0);  // no "class": a run without --class-head
  const LossPoint b{.iteration = 2,
                    .seconds = 3.25,
                    .lr = 0.0005,
                    .loss = 10,
                    .detection = 18,
                    .online = 0.75,
                    .offline = 1,
                    .cls = 0.625,
                    .online_pairs = 6,
                    .offline_pairs = 20,
                    .images_per_second = 6.5};
  EXPECT_EQ(log.losses[1], b);

  ASSERT_EQ(log.validation.size(), 2u);
  const ValPoint& v = log.validation[0];
  EXPECT_EQ(v.iteration, 2);
  EXPECT_EQ(v.epoch, 1);
  EXPECT_EQ(v.seconds, 4.5);
  EXPECT_EQ(v.images, 30);
  EXPECT_FALSE(v.map.has_value());
  ASSERT_TRUE(v.rel.has_value());
  EXPECT_EQ(*v.rel, 0.625);
  EXPECT_EQ(v.obj_recall, 0.25);
  EXPECT_EQ(v.obj_precision, 0.5);
  EXPECT_EQ(v.img, 0.125);
  EXPECT_FALSE(v.averaged);  // no "weights": a run from before --ema
  const ValPoint w{.iteration = 4,
                   .epoch = 2,
                   .seconds = 9,
                   .images = 30,
                   .map = 0.375,
                   .rel = std::nullopt,
                   .obj_recall = 0.5,
                   .obj_precision = 0.75,
                   .img = 0.25,
                   .averaged = true};
  EXPECT_EQ(log.validation[1], w);
}

TEST(Curves, MissingValidationLogIsNoValidation) {
  TempDir dir;
  write_text(dir / "metrics.jsonl", "{\"iteration\": 1, \"loss\": 2}\n");
  const TrainingLog log = read_training_log(dir.path());
  ASSERT_EQ(log.losses.size(), 1u);
  EXPECT_EQ(log.losses[0].loss, 2.0);
  EXPECT_EQ(log.losses[0].detection, 0.0);  // missing numbers read as 0
  EXPECT_TRUE(log.validation.empty());
}

TEST(Curves, MissingMetricsLogIsAnError) {
  TempDir dir;
  try {
    read_training_log(dir.path());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "metrics.jsonl").string() + ": cannot open");
  }
}

TEST(Curves, MovingAverageIsBiasCorrectedAndSkipsNonPositive) {
  const std::vector<double> ema = exponential_moving_average({0, 4, -1, 2, 0}, 0.5);
  ASSERT_EQ(ema.size(), 2u);
  EXPECT_DOUBLE_EQ(ema[0], 4.0);  // the first value is itself
  // m1 = 2, m2 = 0.5 * 2 + 0.5 * 2 = 2; weight 1 - 0.25 = 0.75.
  EXPECT_DOUBLE_EQ(ema[1], 2.0 / 0.75);
  EXPECT_TRUE(exponential_moving_average({}, 0.02).empty());
  EXPECT_THROW(exponential_moving_average({1}, 0), std::invalid_argument);
  EXPECT_THROW(exponential_moving_average({1}, 1.5), std::invalid_argument);

  const TrainingLog log = synthetic_log(10, 0);
  const FinalLosses f = final_losses(log);
  ASSERT_TRUE(f.loss && f.detection && f.offline && f.online);
  EXPECT_DOUBLE_EQ(*f.online, 0.8);  // constant where positive
  TrainingLog no_relations = log;
  for (LossPoint& p : no_relations.losses) p.online = p.offline = 0;
  EXPECT_FALSE(final_losses(no_relations).online.has_value());
  EXPECT_FALSE(final_losses(no_relations).offline.has_value());
  EXPECT_FALSE(final_losses(TrainingLog{}).loss.has_value());
  EXPECT_FALSE(f.cls.has_value());  // no class head
  TrainingLog head = log;
  for (LossPoint& p : head.losses) p.cls = 0.25;
  ASSERT_TRUE(final_losses(head).cls.has_value());
  EXPECT_DOUBLE_EQ(*final_losses(head).cls, 0.25);
}

TEST(Curves, PlotHasDocumentedSizeAndIsDeterministic) {
  const TrainingLog log = synthetic_log(1000, 100);
  const cv::Mat a = plot_training_curves(log);
  expect_picture(a);
  EXPECT_TRUE(same_bytes(a, plot_training_curves(log)));
  // The two panels differ from a log without validation only on the right.
  TrainingLog no_val = log;
  no_val.validation.clear();
  const cv::Mat b = plot_training_curves(no_val);
  expect_picture(b);
  EXPECT_TRUE(
      same_bytes(a(cv::Rect(0, 0, 590, kCurvesHeight)), b(cv::Rect(0, 0, 590, kCurvesHeight))));
  EXPECT_FALSE(same_bytes(a, b));
  // Validation of averaged weights says so in the subtitle, above the plot only.
  TrainingLog averaged = log;
  averaged.validation.back().averaged = true;
  const cv::Mat c = plot_training_curves(averaged);
  EXPECT_FALSE(same_bytes(a(cv::Rect(600, 40, 600, 20)), c(cv::Rect(600, 40, 600, 20))));
  EXPECT_TRUE(same_bytes(a(cv::Rect(0, 60, kCurvesWidth, kCurvesHeight - 60)),
                         c(cv::Rect(0, 60, kCurvesWidth, kCurvesHeight - 60))));
}

// The class head's loss (runs with --class-head) is a fifth line and a fifth legend entry in the
// left panel; the right panel is the same.
TEST(Curves, PlotsTheClassHeadsLossWhereTheLogHasIt) {
  const TrainingLog log = synthetic_log(1000, 100);
  TrainingLog head = log;
  for (LossPoint& p : head.losses) p.cls = 0.3 + 0.2 / static_cast<double>(p.iteration);
  const cv::Mat a = plot_training_curves(log), b = plot_training_curves(head);
  expect_picture(b);
  EXPECT_TRUE(same_bytes(b, plot_training_curves(head)));
  EXPECT_FALSE(same_bytes(a(cv::Rect(0, 60, 590, 380)), b(cv::Rect(0, 60, 590, 380))));  // line
  EXPECT_FALSE(same_bytes(a(cv::Rect(0, kCurvesHeight - 40, 590, 40)),
                          b(cv::Rect(0, kCurvesHeight - 40, 590, 40))));  // legend
  EXPECT_TRUE(
      same_bytes(a(cv::Rect(610, 0, 590, kCurvesHeight)), b(cv::Rect(610, 0, 590, kCurvesHeight))));
  // The sky blue of its line is in the left panel, and only with the head.
  const auto sky = [](const cv::Mat& m) {
    int n = 0;
    for (int y = 60; y < kCurvesHeight - 60; ++y)
      for (int x = 0; x < 590; ++x) n += m.at<cv::Vec3b>(y, x) == cv::Vec3b(233, 180, 86);
    return n;
  };
  EXPECT_EQ(sky(a), 0);
  EXPECT_GT(sky(b), 100);
}

TEST(Curves, PlotsEmptyTinyAndDegenerateLogs) {
  expect_picture(plot_training_curves(TrainingLog{}));
  expect_picture(plot_training_curves(synthetic_log(1, 1)));
  expect_picture(plot_training_curves(synthetic_log(2, 1)));

  TrainingLog zeros = synthetic_log(50, 0);  // all losses 0 or negative: nothing drawn, no crash
  for (LossPoint& p : zeros.losses) p.loss = p.detection = p.online = p.offline = 0;
  zeros.losses[3].detection = -1;
  expect_picture(plot_training_curves(zeros));

  TrainingLog extreme = synthetic_log(20, 5);  // tiny, huge and non-finite values
  extreme.losses[0].loss = 1e-300;
  extreme.losses[1].loss = 1e300;
  extreme.losses[2].detection = std::nan("");
  extreme.losses[3].offline = HUGE_VAL;
  extreme.validation[0].obj_recall = 7;  // outside [0, 1]: drawn at the edge
  expect_picture(plot_training_curves(extreme));

  TrainingLog same_iteration;  // several points at one iteration
  for (int k = 0; k < 3; ++k)
    same_iteration.losses.push_back({.iteration = 5, .loss = 2, .detection = 3});
  expect_picture(plot_training_curves(same_iteration));
}

TEST(Curves, WritesPngOfThePicture) {
  TempDir dir;
  std::string lines;
  for (const LossPoint& p : synthetic_log(30, 0).losses) {
    lines += "{\"iteration\": " + std::to_string(p.iteration) +
             ", \"loss\": " + std::to_string(p.loss) +
             ", \"detection\": " + std::to_string(p.detection) +
             ", \"online\": " + std::to_string(p.online) +
             ", \"offline\": " + std::to_string(p.offline) + ", \"seconds\": 1}\n";
  }
  write_text(dir / "metrics.jsonl", lines);
  write_training_curves(dir.path());
  const cv::Mat png = cv::imread((dir / "curves.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, kCurvesWidth);
  EXPECT_EQ(png.rows, kCurvesHeight);
  EXPECT_EQ(png.type(), CV_8UC3);
  EXPECT_TRUE(same_bytes(png, plot_training_curves(read_training_log(dir.path()))));
}

// ---- comparing runs ----

// Pixels of exactly `colour` in `region` of img.
int count_colour(const cv::Mat& img, const cv::Rect& region, const cv::Vec3b& colour) {
  int n = 0;
  for (int y = region.y; y < region.y + region.height; ++y)
    for (int x = region.x; x < region.x + region.width; ++x) n += img.at<cv::Vec3b>(y, x) == colour;
  return n;
}

const cv::Vec3b kFirstRun(178, 114, 0);  // blue, then vermillion: the first two runs' colours
const cv::Vec3b kSecondRun(0, 94, 213);

TEST(Curves, ComparisonAxisIsTheIterationOrTheMinutesOfTheIterationsLine) {
  TrainingLog log;
  for (int i : {1, 2, 4, 5})
    log.losses.push_back({.iteration = i, .seconds = 30.0 * i, .loss = 1, .detection = 1});
  for (int i : {0, 2, 3, 9}) log.validation.push_back({.iteration = i, .seconds = 7});
  EXPECT_EQ(losses_x(log, CompareAxis::iteration), (std::vector<double>{1, 2, 4, 5}));
  EXPECT_EQ(losses_x(log, CompareAxis::minutes), (std::vector<double>{0.5, 1, 2, 2.5}));
  EXPECT_EQ(validation_x(log, CompareAxis::iteration), (std::vector<double>{0, 2, 3, 9}));
  // At the time of the last line at or before the iteration (a validation's own "seconds" is
  // how long it took, not when); before any line, 0.
  EXPECT_EQ(validation_x(log, CompareAxis::minutes), (std::vector<double>{0, 1, 1, 2.5}));
  EXPECT_TRUE(validation_x(TrainingLog{}, CompareAxis::minutes).empty());
}

TEST(Curves, RunNamesAreFolderNamesUnlessTwoShareOne) {
  EXPECT_EQ(run_names({"exp/run60p", "exp/s2b8/", "s3b8"}),
            (std::vector<std::string>{"run60p", "s2b8", "s3b8"}));
  EXPECT_EQ(run_names({"a/run", "b/run", "c/other"}),
            (std::vector<std::string>{"a/run", "b/run", "other"}));
  EXPECT_TRUE(run_names({}).empty());
  // "." and ".." are named by the folder they mean.
  const std::filesystem::path here = std::filesystem::current_path();
  EXPECT_EQ(run_names({"."}), (std::vector<std::string>{here.filename().string()}));
  EXPECT_EQ(run_names({here / "x" / ".."}), (std::vector<std::string>{here.filename().string()}));
}

TEST(Curves, ComparisonTableGivesEachRunsLastValidation) {
  TrainingLog a;
  a.losses = {{.iteration = 1, .seconds = 6}, {.iteration = 6418, .seconds = 3601.5}};
  a.validation = {{.iteration = 625, .map = 0.5},
                  {.iteration = 6418,
                   .map = 0.8961559354805883,
                   .rel = 0.9319727891156463,
                   .obj_recall = 0.47278911564625853,
                   .obj_precision = 0.7942857142857143,
                   .img = 0.47,
                   .averaged = true}};
  TrainingLog b;  // no validation
  b.losses = {{.iteration = 30, .seconds = 78}};
  TrainingLog c;  // a validation without mAP and Rel., of the trained weights
  c.losses = {{.iteration = 10, .seconds = 1}};
  c.validation = {{.iteration = 10, .obj_recall = 1, .obj_precision = 0.125, .img = 0}};
  EXPECT_EQ(comparison_table({{"run60p", a}, {"b", b}, {"a-longer-name", c}, {"empty", {}}}),
            "run            iterations  minutes  validated at    mAP   Rel.  Obj. Rec.  "
            "Obj. Prec.   Img.  weights\n"
            "run60p               6418     60.0          6418  89.62  93.20      47.28       "
            "79.43  47.00  averaged\n"
            "b                      30      1.3             -      -      -          -           "
            "-      -  -\n"
            "a-longer-name          10      0.0            10      -      -     100.00       "
            "12.50   0.00  trained\n"
            "empty                   -        -             -      -      -          -           "
            "-      -  -\n");
}

TEST(Curves, ComparisonDrawsEachRunInItsColourAndIsDeterministic) {
  const TrainingLog first = synthetic_log(1000, 100);
  TrainingLog second = synthetic_log(600, 200);  // shorter, its loss above the first's
  for (LossPoint& p : second.losses) p.detection *= 1.5;
  const cv::Mat a =
      plot_run_comparison({{"first", first}, {"second", second}}, CompareAxis::iteration);
  // Two rows of panels and one legend row.
  EXPECT_EQ(a.cols, kComparisonWidth);
  EXPECT_EQ(a.rows, 2 * kComparisonPanelHeight + 14 + kComparisonLegendRow);
  EXPECT_EQ(a.type(), CV_8UC3);
  EXPECT_TRUE(same_bytes(
      a, plot_run_comparison({{"first", first}, {"second", second}}, CompareAxis::iteration)));
  // Each run's colour is in the loss panel (top left) and the mAP panel (top middle).
  const cv::Rect loss_panel(66, 66, 510, 314), map_panel(600 + 66, 66, 510, 314);
  for (const cv::Rect& panel : {loss_panel, map_panel}) {
    EXPECT_GT(count_colour(a, panel, kFirstRun), 50);
    EXPECT_GT(count_colour(a, panel, kSecondRun), 50);
  }
  // Without the second run's validations its colour leaves the metric panels only.
  TrainingLog unvalidated = second;
  unvalidated.validation.clear();
  const cv::Mat b =
      plot_run_comparison({{"first", first}, {"second", unvalidated}}, CompareAxis::iteration);
  EXPECT_GT(count_colour(b, loss_panel, kSecondRun), 50);
  EXPECT_EQ(count_colour(b, map_panel, kSecondRun), 0);
  EXPECT_GT(count_colour(b, map_panel, kFirstRun), 50);
  EXPECT_TRUE(same_bytes(a(loss_panel), b(loss_panel)));
  // By minutes the curves move (the synthetic runs log half a second an iteration).
  const cv::Mat c =
      plot_run_comparison({{"first", first}, {"second", second}}, CompareAxis::minutes);
  EXPECT_EQ(c.size(), a.size());
  EXPECT_FALSE(same_bytes(a(map_panel), c(map_panel)));
  // A single run, runs without any log, without validations, and with times that are not
  // finite (left out on the minutes axis): still a picture.
  TrainingLog odd = synthetic_log(50, 10);
  odd.losses[0].seconds = std::nan("");
  odd.losses[9].seconds = HUGE_VAL;
  for (const auto& runs :
       {std::vector<NamedLog>{{"one", first}}, std::vector<NamedLog>{{"none", {}}, {"nothing", {}}},
        std::vector<NamedLog>{{"unvalidated", unvalidated}},
        std::vector<NamedLog>{{"odd", odd}, {"first", first}}}) {
    const cv::Mat d = plot_run_comparison(runs, CompareAxis::minutes);
    EXPECT_EQ(d.cols, kComparisonWidth);
    EXPECT_EQ(d.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
  }
}

TEST(Curves, ComparisonLegendTakesTheRowsItsNamesNeed) {
  std::vector<NamedLog> runs;
  for (int k = 0; k < 7; ++k)
    runs.push_back({"experiments/ablation-" + std::to_string(k) + "/no-rel-grad-online", {}});
  const cv::Mat img = plot_run_comparison(runs, CompareAxis::iteration);
  EXPECT_EQ(img.rows, 2 * kComparisonPanelHeight + 14 + 2 * kComparisonLegendRow);
  for (NamedLog& run : runs) run.name = run.name.substr(12, 10);  // "ablation-k"
  EXPECT_EQ(plot_run_comparison(runs, CompareAxis::iteration).rows,
            2 * kComparisonPanelHeight + 14 + kComparisonLegendRow);
  // A name longer than 48 characters is shortened from the left: the picture is the same as with
  // its last 45 characters after "...".
  const std::string long_name(60, 'x');
  const cv::Mat shortened = plot_run_comparison({{long_name, {}}}, CompareAxis::iteration);
  EXPECT_TRUE(same_bytes(shortened, plot_run_comparison({{"..." + std::string(45, 'x'), {}}},
                                                        CompareAxis::iteration)));
}

TEST(Curves, ComparisonRefusesNoRunAndMoreThanItHasColours) {
  for (std::size_t n : {std::size_t{0}, kMaxComparedRuns + 1}) {
    try {
      plot_run_comparison(std::vector<NamedLog>(n), CompareAxis::iteration);
      FAIL() << n << " runs drawn";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), n == 0 ? "compare: no run to compare"
                                              : "compare: at most 7 runs, a colour each, not 8");
    }
  }
  EXPECT_NO_THROW(
      plot_run_comparison(std::vector<NamedLog>(kMaxComparedRuns), CompareAxis::iteration));
}

}  // namespace
}  // namespace vmrn

// The training curves of a run folder (no libtorch): its logs read back, and their picture.
//
// A run folder (trainer.hpp) holds metrics.jsonl, one JSON object a line per training iteration,
// and, when validation was asked for, val.jsonl, one a line per validation. A run killed while
// appending can leave a torn last line: the reader skips every line that is not a JSON object
// with an "iteration" number, wherever it is, and reads the rest.
//
// The picture (curves.png) is 1200 x 500 pixels, two panels side by side:
// - left, the training losses against the iteration on a log10 axis: the total loss, the
//   detection loss, the online and offline relation losses and, where the log has it (runs with
//   --class-head), the class head's loss, each drawn thin and light as logged and thick as a
//   bias-corrected exponential moving average (alpha kLossEmaAlpha).
//   Values that are not positive (the relation losses are 0 before they start, and when an
//   iteration has no pairs) are left out of the line and of its average;
// - right, the validation metrics (mAP, Rel., Obj. Rec., Obj. Prec., Img.) against the
//   iteration, 0 to 1, one line with markers each; absent mAP and Rel. values are left out.
// Both panels share the iteration axis, from 0 to the first tick (1, 2 or 5 x 10^k apart) at or
// after the last iteration logged. The colours are the Okabe-Ito palette, told apart by
// colour-blind readers; the validation lines also differ by marker. The same log gives the same
// picture, bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace vmrn {

// One line of metrics.jsonl. A number missing from the line reads as 0.
struct LossPoint {
  std::int64_t iteration = 0;
  double seconds = 0;  // since the run began (resumed runs included)
  double lr = 0, loss = 0, detection = 0, online = 0, offline = 0;
  double cls = 0;  // "class": the class head's loss (0 without --class-head)
  std::int64_t online_pairs = 0, offline_pairs = 0;
  double images_per_second = 0;  // over the iteration
  bool operator==(const LossPoint&) const = default;
};

// One line of val.jsonl: fractions, as `vmrd eval --json`. A number missing from the line reads
// as 0; a missing or null mAP or rel_accuracy is absent; averaged when "weights" is "averaged"
// (runs from before --ema have no "weights": their trained weights).
struct ValPoint {
  std::int64_t iteration = 0, epoch = 0;
  double seconds = 0;
  std::int64_t images = 0;
  std::optional<double> map = std::nullopt, rel = std::nullopt;
  double obj_recall = 0, obj_precision = 0, img = 0;
  bool averaged = false;
  bool operator==(const ValPoint&) const = default;
};

struct TrainingLog {
  std::vector<LossPoint> losses;     // in file order
  std::vector<ValPoint> validation;  // in file order; empty without val.jsonl
  bool operator==(const TrainingLog&) const = default;
};

// The smoothing of the loss curves and of the report's final losses.
constexpr double kLossEmaAlpha = 0.02;

// Reads RUN/metrics.jsonl and RUN/val.jsonl (a missing val.jsonl gives no validation). Lines that
// do not parse as a JSON object, or lack a numeric "iteration", are skipped. Throws
// std::runtime_error("RUN/metrics.jsonl: cannot open") when metrics.jsonl cannot be opened.
TrainingLog read_training_log(const std::filesystem::path& run);

// The bias-corrected exponential moving average of the positive finite values of `values`, in
// order (others are skipped, and give no output): m_t = alpha v_t + (1 - alpha) m_{t-1} from
// m_0 = 0, reported as m_t / (1 - (1 - alpha)^t), so that the first value is itself. Returns one
// number per value kept. Throws std::invalid_argument unless 0 < alpha <= 1.
std::vector<double> exponential_moving_average(const std::vector<double>& values, double alpha);

// The last value of each loss's exponential_moving_average over the whole log (with alpha 0.02,
// the last 100 iterations carry 87% of the weight); absent when the loss is never positive.
struct FinalLosses {
  std::optional<double> loss = std::nullopt, detection = std::nullopt, online = std::nullopt,
                        offline = std::nullopt, cls = std::nullopt;
};
FinalLosses final_losses(const TrainingLog& log, double alpha = kLossEmaAlpha);

// The picture described above: 8-bit BGR, kCurvesWidth x kCurvesHeight, white background. Any
// log can be drawn: with no loss the left panel says so; with no validation the right panel says
// "no validation (--val)"; a series of one point is a dot.
constexpr int kCurvesWidth = 1200;
constexpr int kCurvesHeight = 500;
cv::Mat plot_training_curves(const TrainingLog& log);

// read_training_log(run), then plot_training_curves, written as PNG to RUN/curves.png
// atomically (vmrd::write_png). Throws as read_training_log does, and std::runtime_error
// naming the file when it cannot be written.
void write_training_curves(const std::filesystem::path& run);

// ---- comparing runs (vmrn compare)
// ---------------------------------------------------------------

// A run's log and the name it is shown under.
struct NamedLog {
  std::string name;
  TrainingLog log;
};

// What the comparison's horizontal axis counts: the training iteration, or the minutes since the
// run began (metrics.jsonl's "seconds", which a resumed run carries on; a validation is placed at
// the time of its iteration's line, the last line at or before it, else 0).
enum class CompareAxis { iteration, minutes };

// Where the points of a run lie on `axis`: one value per loss line (losses_x) or per validation
// (validation_x), in file order.
std::vector<double> losses_x(const TrainingLog& log, CompareAxis axis);
std::vector<double> validation_x(const TrainingLog& log, CompareAxis axis);

// The names runs are shown under: each folder's name (its path's last component, a trailing
// separator ignored; for "." or "..", the name of the folder it means); where two runs would
// share a name, every run of that name is shown by its path as given.
std::vector<std::string> run_names(const std::vector<std::filesystem::path>& runs);

// At most this many runs in one comparison: one colour of the palette each.
constexpr std::size_t kMaxComparedRuns = 7;

// The comparison picture: kComparisonWidth pixels wide, six panels of 600 x kComparisonPanelHeight
// in two rows of three: the detection loss of each run (its bias-corrected moving average, alpha
// kLossEmaAlpha, on a log10 axis), then mAP, Rel., Obj. Rec., Obj. Prec. and Img. of each run's
// validations, 0 to 1, a line with markers; below them a legend of the runs, as many rows as their
// names need (kComparisonLegendRow pixels each; a name of more than 48 characters is shortened
// from the left): 2 x kComparisonPanelHeight + 14 + kComparisonLegendRow x rows pixels high.
// Each run keeps its colour (and marker) in every panel, in the order given.
// Every panel shares the axis, from 0 to the first tick at or after the last point of any run.
// A run without validations is absent from the metric panels, which say "no validation (--val)"
// when no run has any. The same logs give the same picture, bit for bit. Throws
// std::invalid_argument("compare: ...") for no run or more than kMaxComparedRuns.
constexpr int kComparisonWidth = 1800;
constexpr int kComparisonPanelHeight = 440;
constexpr int kComparisonLegendRow = 30;
cv::Mat plot_run_comparison(const std::vector<NamedLog>& runs, CompareAxis axis);

// A table of the runs, one line each, columns aligned: the name, the last iteration logged and
// its minutes, then the last validation's iteration, its mAP, Rel., Obj. Rec., Obj. Prec. and
// Img. in percent (two decimals, as vmrd eval prints them) and its weights ("averaged" or
// "trained"); "-" where the run has no validation or no mAP / Rel. value. Ends with a newline.
std::string comparison_table(const std::vector<NamedLog>& runs);

}  // namespace vmrn

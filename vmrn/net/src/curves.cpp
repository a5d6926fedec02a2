// The training curves: the run folder's logs read line by line (torn lines skipped), and drawn
// with integer (sub-pixel fixed-point) geometry in a fixed order, so the same log gives the same
// bytes.
#include "vmrn/curves.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "vmrd/render.hpp"

namespace vmrn {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// --- reading ------------------------------------------------------------------------------------

double number(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

std::int64_t integer(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return 0;
  if (it->is_number_integer()) return it->get<std::int64_t>();
  const double v = it->get<double>();
  constexpr double kLimit = 9.0e18;
  return static_cast<std::int64_t>(std::llround(std::clamp(v, -kLimit, kLimit)));
}

std::optional<double> optional_number(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

// Calls `take` for each line of `path` that is a JSON object with a numeric "iteration".
void for_each_entry(std::ifstream& in, const std::function<void(const json&)>& take) {
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const json entry = json::parse(line, nullptr, false);
    if (entry.is_discarded() || !entry.is_object()) continue;
    const auto it = entry.find("iteration");
    if (it == entry.end() || !it->is_number()) continue;
    take(entry);
  }
}

// --- drawing ------------------------------------------------------------------------------------

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kShift = 3;  // sub-pixel bits of the line coordinates
constexpr double kSub = 1 << kShift;
constexpr int kPanelWidth = kCurvesWidth / 2;
constexpr int kXTicks = 8;  // at most this many steps on the iteration axis

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kMuted(110, 110, 110);
const cv::Scalar kFrame(150, 150, 150);
const cv::Scalar kGrid(222, 222, 222);
const cv::Scalar kMinorGrid(241, 241, 241);
const cv::Scalar kRule(210, 210, 210);

// The Okabe-Ito palette (BGR).
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kOrange(0, 159, 230);
const cv::Scalar kGreen(115, 158, 0);
const cv::Scalar kBlue(178, 114, 0);
const cv::Scalar kVermillion(0, 94, 213);
const cv::Scalar kPurple(167, 121, 204);
const cv::Scalar kSkyBlue(233, 180, 86);

cv::Scalar lighten(const cv::Scalar& c, double towards_white) {
  cv::Scalar out;
  for (int k = 0; k < 3; ++k) out[k] = std::round(c[k] + (255 - c[k]) * towards_white);
  return out;
}

int iround(double v) {
  return static_cast<int>(std::lround(v));
}

cv::Point fixed(double x, double y) {
  return {iround(x * kSub), iround(y * kSub)};
}

cv::Size text_size(const std::string& s, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, thickness, &baseline);
}

void text(cv::Mat& img, const std::string& s, cv::Point org, double scale, const cv::Scalar& color,
          int thickness = 1) {
  cv::putText(img, s, org, kFont, scale, color, thickness, cv::LINE_AA);
}

// Text centred horizontally on x, its baseline at y.
void centred_text(cv::Mat& img, const std::string& s, int x, int y, double scale,
                  const cv::Scalar& color, int thickness = 1) {
  text(img, s, {x - text_size(s, scale, thickness).width / 2, y}, scale, color, thickness);
}

std::string format(const char* pattern, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, pattern, v);
  return buf;
}

// An iteration as a tick label: 20000 as "20k".
std::string iteration_label(std::int64_t v) {
  if (v >= 10000 && v % 1000 == 0) return std::to_string(v / 1000) + "k";
  return std::to_string(v);
}

// 10^k as a tick label: 0.01, 0.1, 1, 10, 100, else 1e-5 or 1e5.
std::string decade_label(int k) {
  if (k >= 0 && k <= 4) return "1" + std::string(static_cast<std::size_t>(k), '0');
  if (k < 0 && k >= -4) return "0." + std::string(static_cast<std::size_t>(-k - 1), '0') + "1";
  return "1e" + std::to_string(k);
}

// The smallest of 1, 2, 5 x 10^k (at least 1) that makes at most about `ticks` steps of `range`.
std::int64_t nice_step(std::int64_t range, int ticks) {
  std::int64_t step = 1;
  for (;;) {
    for (std::int64_t m : {1, 2, 5}) {
      if (range <= m * step * ticks) return m * step;
    }
    if (step > std::numeric_limits<std::int64_t>::max() / 100) return step * 10;
    step *= 10;
  }
}

// A plot area and the data range it shows, kInset pixels inside its frame on every side (so that
// markers at the ends of the range stay inside).
constexpr double kInset = 8;
struct Frame {
  cv::Rect area;  // pixels
  double x0 = 0, x1 = 1;
  double y0 = 0, y1 = 1;  // log10 of the value on a log axis
  bool log = false;

  double px(double x) const {
    const double p = area.x + kInset + (x - x0) / (x1 - x0) * (area.width - 1 - 2 * kInset);
    return std::clamp(p, static_cast<double>(area.x), static_cast<double>(area.x + area.width - 1));
  }
  double py(double y) const {
    const double v = log ? std::log10(y) : y;
    const double p =
        area.y + area.height - 1 - kInset - (v - y0) / (y1 - y0) * (area.height - 1 - 2 * kInset);
    return std::clamp(p, static_cast<double>(area.y),
                      static_cast<double>(area.y + area.height - 1));
  }
  cv::Point at(double x, double y) const { return fixed(px(x), py(y)); }
};

// The plot area of the panel starting at x = left.
cv::Rect plot_area(int left) {
  return {left + 66, 66, kPanelWidth - 66 - 24, kCurvesHeight - 66 - 94};
}

void draw_titles(cv::Mat& img, int left, const std::string& title, const std::string& subtitle) {
  centred_text(img, title, left + kPanelWidth / 2, 30, 0.68, kInk, 2);
  if (!subtitle.empty()) centred_text(img, subtitle, left + kPanelWidth / 2, 52, 0.42, kMuted);
}

// The iteration axis: gridlines and labels at nice values, and its name.
void draw_x_axis(cv::Mat& img, const Frame& f) {
  const auto range = static_cast<std::int64_t>(f.x1 - f.x0);
  const std::int64_t step = nice_step(std::max<std::int64_t>(range, 1), kXTicks);
  const int bottom = f.area.y + f.area.height - 1;
  for (std::int64_t v = 0; static_cast<double>(v) <= f.x1; v += step) {
    const int x = iround(f.px(static_cast<double>(v)));
    cv::line(img, {x, f.area.y}, {x, bottom}, kGrid, 1, cv::LINE_AA);
    cv::line(img, {x, bottom}, {x, bottom + 5}, kFrame, 1, cv::LINE_AA);
    centred_text(img, iteration_label(v), x, bottom + 22, 0.42, kInk);
    if (v > std::numeric_limits<std::int64_t>::max() - step) break;
  }
  centred_text(img, "iteration", f.area.x + f.area.width / 2, bottom + 44, 0.46, kMuted);
}

void draw_y_label(cv::Mat& img, const Frame& f, double y, const std::string& label) {
  const int py = iround(f.py(y));
  cv::line(img, {f.area.x - 5, py}, {f.area.x, py}, kFrame, 1, cv::LINE_AA);
  const cv::Size s = text_size(label, 0.42, 1);
  text(img, label, {f.area.x - 9 - s.width, py + s.height / 2}, 0.42, kInk);
}

void draw_frame(cv::Mat& img, const Frame& f) {
  cv::rectangle(img, f.area, kFrame, 1, cv::LINE_8);
}

// Marker shapes of the validation lines.
enum class Marker { circle, square, triangle, diamond, down_triangle };

void draw_marker(cv::Mat& img, cv::Point centre, Marker marker, double r, const cv::Scalar& color) {
  const double cx = centre.x / kSub, cy = centre.y / kSub;
  for (int pass = 0; pass < 2; ++pass) {
    const double s = pass == 0 ? r + 1.5 : r;  // a white ring first, so markers stand apart
    const cv::Scalar& c = pass == 0 ? kWhite : color;
    std::vector<cv::Point> poly;
    switch (marker) {
      case Marker::circle:
        cv::circle(img, centre, iround(s * kSub), c, cv::FILLED, cv::LINE_AA, kShift);
        continue;
      case Marker::square:
        poly = {fixed(cx - s * 0.9, cy - s * 0.9), fixed(cx + s * 0.9, cy - s * 0.9),
                fixed(cx + s * 0.9, cy + s * 0.9), fixed(cx - s * 0.9, cy + s * 0.9)};
        break;
      case Marker::triangle:
        poly = {fixed(cx, cy - s * 1.2), fixed(cx + s * 1.1, cy + s * 0.8),
                fixed(cx - s * 1.1, cy + s * 0.8)};
        break;
      case Marker::diamond:
        poly = {fixed(cx, cy - s * 1.25), fixed(cx + s * 1.1, cy), fixed(cx, cy + s * 1.25),
                fixed(cx - s * 1.1, cy)};
        break;
      case Marker::down_triangle:
        poly = {fixed(cx - s * 1.1, cy - s * 0.8), fixed(cx + s * 1.1, cy - s * 0.8),
                fixed(cx, cy + s * 1.2)};
        break;
    }
    cv::fillConvexPoly(img, poly, c, cv::LINE_AA, kShift);
  }
}

struct LegendEntry {
  std::string label;
  cv::Scalar color;
  std::optional<Marker> marker;
};

// One row of entries centred in the panel, baseline at y.
void draw_legend(cv::Mat& img, int left, int y, const std::vector<LegendEntry>& entries) {
  constexpr int kSwatch = 26, kGap = 6, kSpacing = 20;
  constexpr double kScale = 0.44;
  int width = 0;
  for (const LegendEntry& e : entries)
    width += kSwatch + kGap + text_size(e.label, kScale, 1).width;
  width += kSpacing * static_cast<int>(entries.empty() ? 0 : entries.size() - 1);
  int x = left + (kPanelWidth - width) / 2;
  for (const LegendEntry& e : entries) {
    const double my = y - 5;
    cv::line(img, fixed(x, my), fixed(x + kSwatch, my), e.color, 3, cv::LINE_AA, kShift);
    if (e.marker) draw_marker(img, fixed(x + kSwatch / 2.0, my), *e.marker, 4, e.color);
    x += kSwatch + kGap;
    text(img, e.label, {x, y}, kScale, kInk);
    x += text_size(e.label, kScale, 1).width + kSpacing;
  }
}

// A series: the points (iteration, value) to draw, in order.
struct Series {
  std::vector<double> x, y;
};

void draw_polyline(cv::Mat& img, const Frame& f, const Series& s, const cv::Scalar& color,
                   int thickness) {
  if (s.x.empty()) return;
  if (s.x.size() == 1) {
    cv::circle(img, f.at(s.x[0], s.y[0]), iround((thickness + 1.5) * kSub), color, cv::FILLED,
               cv::LINE_AA, kShift);
    return;
  }
  std::vector<cv::Point> points;
  points.reserve(s.x.size());
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    const cv::Point p = f.at(s.x[k], s.y[k]);
    if (points.empty() || p != points.back()) points.push_back(p);
  }
  if (points.size() == 1) points.push_back(points.back());
  cv::polylines(img, points, false, color, thickness, cv::LINE_AA, kShift);
}

void draw_message(cv::Mat& img, int left, const std::string& message) {
  centred_text(img, message, left + kPanelWidth / 2, kCurvesHeight / 2, 0.6, kMuted);
}

// --- the two panels -----------------------------------------------------------------------------

struct LossSeries {
  std::string label;
  cv::Scalar color;
  double LossPoint::*value;
};

// The class head's loss last: drawn (and in the legend) only where the log has it, so that the
// pictures of runs without the head are as they were.
const std::array<LossSeries, 5> kLossSeries = {{
    {"total", kBlack, &LossPoint::loss},
    {"detection", kBlue, &LossPoint::detection},
    {"online rel.", kVermillion, &LossPoint::online},
    {"offline rel.", kGreen, &LossPoint::offline},
    {"class head", kSkyBlue, &LossPoint::cls},
}};

void draw_losses(cv::Mat& img, const TrainingLog& log, double x_max) {
  const int left = 0;
  draw_titles(img, left, "Training losses",
              "log scale; thin: as logged, thick: moving average (alpha " +
                  format("%g", kLossEmaAlpha) + ")");
  const bool class_head = std::any_of(log.losses.begin(), log.losses.end(),
                                      [](const LossPoint& p) { return p.cls > 0; });
  const std::size_t series = kLossSeries.size() - (class_head ? 0 : 1);
  std::array<Series, kLossSeries.size()> raw, smooth;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t s = 0; s < series; ++s) {
    std::vector<double> values;
    values.reserve(log.losses.size());
    for (const LossPoint& p : log.losses) {
      const double v = p.*kLossSeries[s].value;
      values.push_back(v);
      if (v > 0 && std::isfinite(v)) {
        raw[s].x.push_back(static_cast<double>(p.iteration));
        raw[s].y.push_back(v);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    smooth[s].x = raw[s].x;
    smooth[s].y = exponential_moving_average(values, kLossEmaAlpha);
  }
  Frame f;
  f.area = plot_area(left);
  f.x1 = x_max;
  f.log = true;
  int top = 1, bottom = -1;
  if (hi > 0) {
    top = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    bottom = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    if (top <= bottom) top = bottom + 1;
    bottom = std::max(bottom, top - 8);  // tinier values are drawn at the bottom
  }
  f.y0 = bottom;
  f.y1 = top;
  // Gridlines: minor ones at 2..9 x 10^k where the decades are tall enough.
  const double decade = (f.area.height - 1) / (f.y1 - f.y0);  // pixels
  for (int k = bottom; k < top; ++k) {
    if (decade < 36) break;
    for (int m = 2; m <= 9; ++m) {
      const int y = iround(f.py(m * std::pow(10.0, k)));
      cv::line(img, {f.area.x, y}, {f.area.x + f.area.width - 1, y}, kMinorGrid, 1, cv::LINE_AA);
    }
  }
  for (int k = bottom; k <= top; ++k) {
    const double v = std::pow(10.0, k);
    const int y = iround(f.py(v));
    cv::line(img, {f.area.x, y}, {f.area.x + f.area.width - 1, y}, kGrid, 1, cv::LINE_AA);
    draw_y_label(img, f, v, decade_label(k));
  }
  draw_x_axis(img, f);
  draw_frame(img, f);
  if (log.losses.empty()) {
    draw_message(img, left, "no training iterations logged");
  } else if (hi <= 0) {
    draw_message(img, left, "no positive losses logged");
  }
  // The light lines as logged first, then the averages over them; the total last, on top.
  for (std::size_t s = series; s-- > 0;) {
    draw_polyline(img, f, raw[s], lighten(kLossSeries[s].color, 0.68), 1);
  }
  for (std::size_t s = series; s-- > 0;) {
    draw_polyline(img, f, smooth[s], kLossSeries[s].color, 2);
  }
  std::vector<LegendEntry> legend;
  for (std::size_t s = 0; s < series; ++s)
    legend.push_back({kLossSeries[s].label, kLossSeries[s].color, std::nullopt});
  draw_legend(img, left, kCurvesHeight - 16, legend);
}

struct ValSeries {
  std::string label;
  cv::Scalar color;
  Marker marker;
  std::function<std::optional<double>(const ValPoint&)> value;
};

const std::vector<ValSeries>& val_series() {
  static const std::vector<ValSeries> series = {
      {"mAP", kBlue, Marker::circle, [](const ValPoint& p) { return p.map; }},
      {"Rel.", kVermillion, Marker::square, [](const ValPoint& p) { return p.rel; }},
      {"Obj. Rec.", kGreen, Marker::triangle,
       [](const ValPoint& p) { return std::optional<double>(p.obj_recall); }},
      {"Obj. Prec.", kPurple, Marker::diamond,
       [](const ValPoint& p) { return std::optional<double>(p.obj_precision); }},
      {"Img.", kOrange, Marker::down_triangle,
       [](const ValPoint& p) { return std::optional<double>(p.img); }},
  };
  return series;
}

void draw_validation(cv::Mat& img, const TrainingLog& log, double x_max) {
  const int left = kPanelWidth;
  if (log.validation.empty()) {
    draw_titles(img, left, "Validation", "");
    draw_message(img, left, "no validation (--val)");
    return;
  }
  const ValPoint& last = log.validation.back();
  std::string subtitle = "latest, iteration " + std::to_string(last.iteration) +
                         (last.averaged ? " (averaged weights):" : ":");
  if (last.map) subtitle += " mAP " + format("%.3f", *last.map) + ",";
  if (last.rel) subtitle += " Rel. " + format("%.3f", *last.rel) + ",";
  subtitle += " Img. " + format("%.3f", last.img);
  draw_titles(img, left, "Validation", subtitle);
  Frame f;
  f.area = plot_area(left);
  f.x1 = x_max;
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    const int y = iround(f.py(v));
    cv::line(img, {f.area.x, y}, {f.area.x + f.area.width - 1, y}, kGrid, 1, cv::LINE_AA);
    draw_y_label(img, f, v, format("%.1f", v));
  }
  draw_x_axis(img, f);
  draw_frame(img, f);
  const std::vector<ValSeries>& series = val_series();
  std::vector<Series> points(series.size());
  for (std::size_t s = 0; s < series.size(); ++s) {
    for (const ValPoint& p : log.validation) {
      const std::optional<double> v = series[s].value(p);
      if (!v || !std::isfinite(*v)) continue;
      points[s].x.push_back(static_cast<double>(p.iteration));
      points[s].y.push_back(*v);
    }
  }
  for (std::size_t s = series.size(); s-- > 0;) {
    if (points[s].x.size() > 1) draw_polyline(img, f, points[s], series[s].color, 2);
  }
  for (std::size_t s = series.size(); s-- > 0;) {
    for (std::size_t k = 0; k < points[s].x.size(); ++k) {
      draw_marker(img, f.at(points[s].x[k], points[s].y[k]), series[s].marker, 4, series[s].color);
    }
  }
  std::vector<LegendEntry> legend;
  for (const ValSeries& s : series) legend.push_back({s.label, s.color, s.marker});
  draw_legend(img, left, kCurvesHeight - 16, legend);
}

}  // namespace

TrainingLog read_training_log(const fs::path& run) {
  TrainingLog log;
  const fs::path metrics = run / "metrics.jsonl";
  std::ifstream in(metrics);
  if (!in) throw std::runtime_error(metrics.string() + ": cannot open");
  for_each_entry(in, [&](const json& j) {
    LossPoint p;
    p.iteration = integer(j, "iteration");
    p.seconds = number(j, "seconds");
    p.lr = number(j, "lr");
    p.loss = number(j, "loss");
    p.detection = number(j, "detection");
    p.online = number(j, "online");
    p.offline = number(j, "offline");
    p.cls = number(j, "class");
    p.online_pairs = integer(j, "online_pairs");
    p.offline_pairs = integer(j, "offline_pairs");
    p.images_per_second = number(j, "images_per_second");
    log.losses.push_back(p);
  });
  std::ifstream val(run / "val.jsonl");
  if (val) {
    for_each_entry(val, [&](const json& j) {
      ValPoint p;
      p.iteration = integer(j, "iteration");
      p.epoch = integer(j, "epoch");
      p.seconds = number(j, "seconds");
      p.images = integer(j, "images");
      p.map = optional_number(j, "mAP");
      p.rel = optional_number(j, "rel_accuracy");
      p.obj_recall = number(j, "obj_recall");
      p.obj_precision = number(j, "obj_precision");
      p.img = number(j, "img_accuracy");
      const auto weights = j.find("weights");
      p.averaged = weights != j.end() && weights->is_string() && *weights == "averaged";
      log.validation.push_back(p);
    });
  }
  return log;
}

std::vector<double> exponential_moving_average(const std::vector<double>& values, double alpha) {
  if (!(alpha > 0 && alpha <= 1)) {
    throw std::invalid_argument("exponential_moving_average: alpha must be in (0, 1]");
  }
  std::vector<double> out;
  double m = 0, weight = 0;  // weight = 1 - (1 - alpha)^t
  for (double v : values) {
    if (!(v > 0) || !std::isfinite(v)) continue;
    m = alpha * v + (1 - alpha) * m;
    weight = alpha + (1 - alpha) * weight;
    out.push_back(m / weight);
  }
  return out;
}

FinalLosses final_losses(const TrainingLog& log, double alpha) {
  const auto last = [&](double LossPoint::*member) -> std::optional<double> {
    std::vector<double> values;
    values.reserve(log.losses.size());
    for (const LossPoint& p : log.losses) values.push_back(p.*member);
    const std::vector<double> ema = exponential_moving_average(values, alpha);
    if (ema.empty()) return std::nullopt;
    return ema.back();
  };
  return {last(&LossPoint::loss), last(&LossPoint::detection), last(&LossPoint::online),
          last(&LossPoint::offline), last(&LossPoint::cls)};
}

cv::Mat plot_training_curves(const TrainingLog& log) {
  cv::Mat img(kCurvesHeight, kCurvesWidth, CV_8UC3, kWhite);
  std::int64_t x_max = 1;
  for (const LossPoint& p : log.losses) x_max = std::max(x_max, p.iteration);
  for (const ValPoint& p : log.validation) x_max = std::max(x_max, p.iteration);
  const std::int64_t step = nice_step(x_max, kXTicks);  // the axis ends at a tick
  if (x_max % step != 0 && x_max <= std::numeric_limits<std::int64_t>::max() - step) {
    x_max += step - x_max % step;
  }
  draw_losses(img, log, static_cast<double>(x_max));
  draw_validation(img, log, static_cast<double>(x_max));
  cv::line(img, {kPanelWidth, 16}, {kPanelWidth, kCurvesHeight - 16}, kRule, 1, cv::LINE_8);
  return img;
}

void write_training_curves(const fs::path& run) {
  const cv::Mat picture = plot_training_curves(read_training_log(run));
  vmrd::write_png(run / "curves.png", picture);
}

}  // namespace vmrn

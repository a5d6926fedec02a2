// The training curves: the run folder's logs read line by line (torn lines skipped), and drawn
// with integer (sub-pixel fixed-point) geometry in a fixed order, so the same log gives the same
// bytes.
#include "vmrn/report/curves.hpp"
#include "vmrd/number.hpp"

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
#include <system_error>

#include <nlohmann/json.hpp>

#include "vmrd/pictures/palette.hpp"
#include "vmrd/pictures/png.hpp"

namespace vmrn {

using vmrd::iround;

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

// The Okabe-Ito palette (vmrd/pictures/palette.hpp).
const cv::Scalar kBlack = vmrd::scalar(vmrd::okabe_ito::kBlack);
const cv::Scalar kOrange = vmrd::scalar(vmrd::okabe_ito::kOrange);
const cv::Scalar kGreen = vmrd::scalar(vmrd::okabe_ito::kGreen);
const cv::Scalar kBlue = vmrd::scalar(vmrd::okabe_ito::kBlue);
const cv::Scalar kVermillion = vmrd::scalar(vmrd::okabe_ito::kVermillion);
const cv::Scalar kPurple = vmrd::scalar(vmrd::okabe_ito::kPurple);
const cv::Scalar kSkyBlue = vmrd::scalar(vmrd::okabe_ito::kSkyBlue);

cv::Scalar lighten(const cv::Scalar& c, double towards_white) {
  cv::Scalar out;
  for (int k = 0; k < 3; ++k) out[k] = std::round(c[k] + (255 - c[k]) * towards_white);
  return out;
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

// A panel of a picture: its place, and the room below its plot area (the axis labels, the axis
// name and, in curves.png, a legend).
struct Panel {
  int left = 0, top = 0, width = kPanelWidth, height = kCurvesHeight;
  int below = 94;
};

cv::Rect plot_area(const Panel& p) {
  return {p.left + 66, p.top + 66, p.width - 66 - 24, p.height - 66 - p.below};
}

void draw_titles(cv::Mat& img, const Panel& p, const std::string& title,
                 const std::string& subtitle) {
  centred_text(img, title, p.left + p.width / 2, p.top + 30, 0.68, kInk, 2);
  if (!subtitle.empty())
    centred_text(img, subtitle, p.left + p.width / 2, p.top + 52, 0.42, kMuted);
}

// The end of an axis from 0 that shows `last`: the first tick at or after it.
std::int64_t axis_end(std::int64_t last) {
  std::int64_t end = std::max<std::int64_t>(last, 1);
  const std::int64_t step = nice_step(end, kXTicks);
  if (end % step != 0 && end <= std::numeric_limits<std::int64_t>::max() - step) {
    end += step - end % step;
  }
  return end;
}

// The horizontal axis: gridlines and labels at nice values, and its name.
void draw_x_axis(cv::Mat& img, const Frame& f, const std::string& name = "iteration") {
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
  centred_text(img, name, f.area.x + f.area.width / 2, bottom + 44, 0.46, kMuted);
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

constexpr int kSwatch = 26, kGap = 6, kSpacing = 20;
constexpr double kLegendScale = 0.44;

int legend_entry_width(const LegendEntry& e) {
  return kSwatch + kGap + text_size(e.label, kLegendScale, 1).width;
}

// One row of entries centred in the `width_available` pixels from `left`, baseline at y.
void draw_legend(cv::Mat& img, int left, int width_available, int y,
                 const std::vector<LegendEntry>& entries) {
  int width = 0;
  for (const LegendEntry& e : entries) width += legend_entry_width(e);
  width += kSpacing * static_cast<int>(entries.empty() ? 0 : entries.size() - 1);
  int x = left + (width_available - width) / 2;
  for (const LegendEntry& e : entries) {
    const double my = y - 5;
    cv::line(img, fixed(x, my), fixed(x + kSwatch, my), e.color, 3, cv::LINE_AA, kShift);
    if (e.marker) draw_marker(img, fixed(x + kSwatch / 2.0, my), *e.marker, 4, e.color);
    x += kSwatch + kGap;
    text(img, e.label, {x, y}, kLegendScale, kInk);
    x += text_size(e.label, kLegendScale, 1).width + kSpacing;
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

void draw_message(cv::Mat& img, const Panel& p, const std::string& message) {
  centred_text(img, message, p.left + p.width / 2, p.top + p.height / 2, 0.6, kMuted);
}

// The frame of a log10 axis that shows the positive values from lo to hi (at most 8 decades below
// the top one; tinier values are drawn at the bottom), its gridlines and labels drawn: minor ones
// at 2..9 x 10^k where the decades are tall enough. No positive value (hi <= 0): 0.1 to 10.
Frame log_frame(cv::Mat& img, const cv::Rect& area, double x_max, double lo, double hi) {
  Frame f;
  f.area = area;
  f.x1 = x_max;
  f.log = true;
  int top = 1, bottom = -1;
  if (hi > 0) {
    top = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    bottom = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    if (top <= bottom) top = bottom + 1;
    bottom = std::max(bottom, top - 8);
  }
  f.y0 = bottom;
  f.y1 = top;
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
  return f;
}

// The frame of a 0 to 1 axis, its gridlines and labels (every 0.1) drawn.
Frame unit_frame(cv::Mat& img, const cv::Rect& area, double x_max) {
  Frame f;
  f.area = area;
  f.x1 = x_max;
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    const int y = iround(f.py(v));
    cv::line(img, {f.area.x, y}, {f.area.x + f.area.width - 1, y}, kGrid, 1, cv::LINE_AA);
    draw_y_label(img, f, v, vmrd::format_printf("%.1f", v));
  }
  return f;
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
  const Panel panel;
  draw_titles(img, panel, "Training losses",
              "log scale; thin: as logged, thick: moving average (alpha " +
                  vmrd::format_printf("%g", kLossEmaAlpha) + ")");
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
  const Frame f = log_frame(img, plot_area(panel), x_max, lo, hi);
  draw_x_axis(img, f);
  draw_frame(img, f);
  if (log.losses.empty()) {
    draw_message(img, panel, "no training iterations logged");
  } else if (hi <= 0) {
    draw_message(img, panel, "no positive losses logged");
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
  draw_legend(img, panel.left, panel.width, kCurvesHeight - 16, legend);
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
  Panel panel;
  panel.left = kPanelWidth;
  if (log.validation.empty()) {
    draw_titles(img, panel, "Validation", "");
    draw_message(img, panel, "no validation (--val)");
    return;
  }
  const ValPoint& last = log.validation.back();
  std::string subtitle = "latest, iteration " + std::to_string(last.iteration) +
                         (last.averaged ? " (averaged weights):" : ":");
  if (last.map) subtitle += " mAP " + vmrd::format_printf("%.3f", *last.map) + ",";
  if (last.rel) subtitle += " Rel. " + vmrd::format_printf("%.3f", *last.rel) + ",";
  subtitle += " Img. " + vmrd::format_printf("%.3f", last.img);
  draw_titles(img, panel, "Validation", subtitle);
  const Frame f = unit_frame(img, plot_area(panel), x_max);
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
  draw_legend(img, panel.left, panel.width, kCurvesHeight - 16, legend);
}

// --- the comparison of runs ---------------------------------------------------------------------

// The runs' colours and markers, in the order the runs are given.
static_assert(vmrd::kRunColors.size() == kMaxComparedRuns);
const std::array<cv::Scalar, kMaxComparedRuns> kRunColours = [] {
  std::array<cv::Scalar, kMaxComparedRuns> colours;
  for (std::size_t r = 0; r < colours.size(); ++r) colours[r] = vmrd::scalar(vmrd::kRunColors[r]);
  return colours;
}();
const std::array<Marker, 5> kRunMarkers = {Marker::circle, Marker::square, Marker::triangle,
                                           Marker::diamond, Marker::down_triangle};

// A run's name in the legend: at most 48 characters, shortened from the left.
std::string legend_name(const std::string& name) {
  constexpr std::size_t kMax = 48;
  if (name.size() <= kMax) return name;
  return "..." + name.substr(name.size() - (kMax - 3));
}

// The legend's entries in rows that fit `width` pixels, in order.
std::vector<std::vector<LegendEntry>> legend_rows(const std::vector<LegendEntry>& entries,
                                                  int width) {
  std::vector<std::vector<LegendEntry>> rows;
  int used = 0;
  for (const LegendEntry& e : entries) {
    const int w = legend_entry_width(e);
    if (rows.empty() || used + kSpacing + w > width) {
      rows.emplace_back();
      used = w;
    } else {
      used += kSpacing + w;
    }
    rows.back().push_back(e);
  }
  return rows;
}

Panel comparison_panel(int index) {
  Panel p;
  p.left = (index % 3) * kPanelWidth;
  p.top = (index / 3) * kComparisonPanelHeight;
  p.height = kComparisonPanelHeight;
  p.below = 60;
  return p;
}

void draw_compared_losses(cv::Mat& img, const std::vector<NamedLog>& runs, CompareAxis axis,
                          double x_max, const std::string& axis_name) {
  const Panel panel = comparison_panel(0);
  draw_titles(img, panel, "Detection loss",
              "moving average (alpha " + vmrd::format_printf("%g", kLossEmaAlpha) + "), log scale");
  std::vector<Series> smooth(runs.size());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  bool any_line = false;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const TrainingLog& log = runs[r].log;
    any_line = any_line || !log.losses.empty();
    const std::vector<double> x = losses_x(log, axis);
    std::vector<double> values;
    values.reserve(log.losses.size());
    for (std::size_t k = 0; k < log.losses.size(); ++k) {
      // A point off the axis (a time that is not finite) is left out, as a loss that is not
      // positive is by the average.
      const double v = std::isfinite(x[k]) ? log.losses[k].detection : 0.0;
      values.push_back(v);
      if (v > 0 && std::isfinite(v)) smooth[r].x.push_back(x[k]);
    }
    smooth[r].y = exponential_moving_average(values, kLossEmaAlpha);
    for (double v : smooth[r].y) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  const Frame f = log_frame(img, plot_area(panel), x_max, lo, hi);
  draw_x_axis(img, f, axis_name);
  draw_frame(img, f);
  if (!any_line) {
    draw_message(img, panel, "no training iterations logged");
  } else if (hi <= 0) {
    draw_message(img, panel, "no positive losses logged");
  }
  for (std::size_t r = runs.size(); r-- > 0;) draw_polyline(img, f, smooth[r], kRunColours[r], 2);
}

void draw_compared_metric(cv::Mat& img, const std::vector<NamedLog>& runs, CompareAxis axis,
                          double x_max, const std::string& axis_name, std::size_t metric) {
  const ValSeries& series = val_series()[metric];
  const Panel panel = comparison_panel(static_cast<int>(metric) + 1);
  draw_titles(img, panel, series.label, "validation, 0 to 1");
  const Frame f = unit_frame(img, plot_area(panel), x_max);
  draw_x_axis(img, f, axis_name);
  draw_frame(img, f);
  std::vector<Series> points(runs.size());
  bool any = false;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const TrainingLog& log = runs[r].log;
    any = any || !log.validation.empty();
    const std::vector<double> x = validation_x(log, axis);
    for (std::size_t k = 0; k < log.validation.size(); ++k) {
      const std::optional<double> v = series.value(log.validation[k]);
      if (!v || !std::isfinite(*v) || !std::isfinite(x[k])) continue;
      points[r].x.push_back(x[k]);
      points[r].y.push_back(*v);
    }
  }
  if (!any) {
    draw_message(img, panel, "no validation (--val)");
    return;
  }
  for (std::size_t r = runs.size(); r-- > 0;) {
    if (points[r].x.size() > 1) draw_polyline(img, f, points[r], kRunColours[r], 2);
  }
  for (std::size_t r = runs.size(); r-- > 0;) {
    for (std::size_t k = 0; k < points[r].x.size(); ++k) {
      draw_marker(img, f.at(points[r].x[k], points[r].y[k]), kRunMarkers[r % kRunMarkers.size()], 4,
                  kRunColours[r]);
    }
  }
}

// A number of a table column: two decimals of a percentage, or "-".
std::string table_percent(const std::optional<double>& fraction) {
  return fraction && std::isfinite(*fraction) ? vmrd::format_printf("%.2f", 100 * *fraction) : "-";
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
  x_max = axis_end(x_max);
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

// ---- comparing runs ----------------------------------------------------------------------------

namespace vmrn {

std::vector<double> losses_x(const TrainingLog& log, CompareAxis axis) {
  std::vector<double> x;
  x.reserve(log.losses.size());
  for (const LossPoint& p : log.losses)
    x.push_back(axis == CompareAxis::iteration ? static_cast<double>(p.iteration) : p.seconds / 60);
  return x;
}

std::vector<double> validation_x(const TrainingLog& log, CompareAxis axis) {
  std::vector<double> x;
  x.reserve(log.validation.size());
  for (const ValPoint& v : log.validation) {
    if (axis == CompareAxis::iteration) {
      x.push_back(static_cast<double>(v.iteration));
      continue;
    }
    // The last loss line at or before the validation's iteration (the log is in file order; a
    // resumed run's lines go on from where it stopped).
    double seconds = 0;
    for (const LossPoint& p : log.losses)
      if (p.iteration <= v.iteration) seconds = p.seconds;
    x.push_back(seconds / 60);
  }
  return x;
}

std::vector<std::string> run_names(const std::vector<fs::path>& runs) {
  std::vector<std::string> names;
  for (const fs::path& run : runs) {
    fs::path p = run;
    if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();  // "a/run/" is "run"
    std::string name = p.filename().string();
    if (name.empty() || name == "." || name == "..") {  // "." is the current folder's name
      std::error_code ec;
      fs::path full = fs::weakly_canonical(fs::absolute(run, ec), ec);
      if (!full.has_filename()) full = full.parent_path();  // "/a/b/" from "/a/b/x/.."
      if (!ec && !full.filename().empty()) name = full.filename().string();
    }
    names.push_back(name);
  }
  std::vector<std::string> shown = names;
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = 0; j < names.size(); ++j)
      if (i != j && names[i] == names[j]) shown[i] = runs[i].string();
  return shown;
}

cv::Mat plot_run_comparison(const std::vector<NamedLog>& runs, CompareAxis axis) {
  if (runs.empty()) throw std::invalid_argument("compare: no run to compare");
  if (runs.size() > kMaxComparedRuns)
    throw std::invalid_argument("compare: at most " + std::to_string(kMaxComparedRuns) +
                                " runs, a colour each, not " + std::to_string(runs.size()));
  std::vector<LegendEntry> entries;
  double last = 1;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    entries.push_back(
        {legend_name(runs[r].name), kRunColours[r], kRunMarkers[r % kRunMarkers.size()]});
    for (double x : losses_x(runs[r].log, axis))
      if (std::isfinite(x)) last = std::max(last, x);
    for (double x : validation_x(runs[r].log, axis))
      if (std::isfinite(x)) last = std::max(last, x);
  }
  constexpr double kLimit = 9.0e18;
  const double x_max =
      static_cast<double>(axis_end(static_cast<std::int64_t>(std::ceil(std::min(last, kLimit)))));
  const std::vector<std::vector<LegendEntry>> rows = legend_rows(entries, kComparisonWidth - 40);
  const int height =
      2 * kComparisonPanelHeight + 14 + kComparisonLegendRow * static_cast<int>(rows.size());
  cv::Mat img(height, kComparisonWidth, CV_8UC3, kWhite);
  const std::string axis_name = axis == CompareAxis::iteration ? "iteration" : "minutes";
  draw_compared_losses(img, runs, axis, x_max, axis_name);
  for (std::size_t m = 0; m < val_series().size(); ++m)
    draw_compared_metric(img, runs, axis, x_max, axis_name, m);
  for (int row = 0; row < 2; ++row) {
    const int top = row * kComparisonPanelHeight;
    for (int column = 1; column < 3; ++column)
      cv::line(img, {column * kPanelWidth, top + 16},
               {column * kPanelWidth, top + kComparisonPanelHeight - 16}, kRule, 1, cv::LINE_8);
  }
  cv::line(img, {16, kComparisonPanelHeight}, {kComparisonWidth - 16, kComparisonPanelHeight},
           kRule, 1, cv::LINE_8);
  cv::line(img, {16, 2 * kComparisonPanelHeight},
           {kComparisonWidth - 16, 2 * kComparisonPanelHeight}, kRule, 1, cv::LINE_8);
  for (std::size_t k = 0; k < rows.size(); ++k)
    draw_legend(img, 0, kComparisonWidth,
                2 * kComparisonPanelHeight + kComparisonLegendRow * static_cast<int>(k + 1) - 4,
                rows[k]);
  return img;
}

std::string comparison_table(const std::vector<NamedLog>& runs) {
  const std::vector<std::string> header = {"run",  "iterations", "minutes",   "validated at",
                                           "mAP",  "Rel.",       "Obj. Rec.", "Obj. Prec.",
                                           "Img.", "weights"};
  std::vector<std::vector<std::string>> rows = {header};
  for (const NamedLog& run : runs) {
    std::vector<std::string> row = {run.name};
    const TrainingLog& log = run.log;
    if (log.losses.empty()) {
      row.insert(row.end(), {"-", "-"});
    } else {
      row.push_back(std::to_string(log.losses.back().iteration));
      row.push_back(vmrd::format_printf("%.1f", log.losses.back().seconds / 60));
    }
    if (log.validation.empty()) {
      row.insert(row.end(), {"-", "-", "-", "-", "-", "-", "-"});
    } else {
      const ValPoint& v = log.validation.back();
      row.insert(row.end(),
                 {std::to_string(v.iteration), table_percent(v.map), table_percent(v.rel),
                  table_percent(v.obj_recall), table_percent(v.obj_precision), table_percent(v.img),
                  v.averaged ? "averaged" : "trained"});
    }
    rows.push_back(row);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      // The name and the weights to the left, the numbers to the right.
      const bool left = c == 0 || c + 1 == row.size();
      if (c > 0) line += "  ";
      line += left ? row[c] + (c + 1 == row.size() ? "" : pad) : pad + row[c];
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace vmrn

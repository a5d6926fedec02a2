#include "vmrd/pictures/plot.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/plot.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "vmrd/pictures/palette.hpp"

namespace vmrd {

namespace {

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kBar = scalar(kBarColor);  // vmrd/pictures/palette.hpp
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// A round axis maximum above `max` (room for the value over the highest bar) and its number of
// grid steps.
std::pair<double, int> axis(double max) {
  if (max <= 0) return {1, 1};
  const double raw = max / 5;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double f : {1.0, 2.0, 5.0, 10.0}) {
    if (f * mag >= raw) {
      step = f * mag;
      break;
    }
  }
  step = std::max(step, 1.0);
  const int lines = static_cast<int>(std::floor(max / step)) + 1;
  return {step * lines, lines};
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, int thickness = 1) {
  cv::putText(img, s, at, kFont, scale, kInk, thickness, cv::LINE_AA);
}

// Text turned to read upwards, centred on top_center.x, starting at top_center.y.
void vertical_text(cv::Mat& img, const std::string& s, cv::Point top_center, double scale) {
  int base = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &base);
  cv::Mat strip(size.height + base + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(strip, s, {2, size.height + 2}, kFont, scale, kInk, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x = top_center.x - turned.cols / 2;
  const cv::Rect where(x, top_center.y, turned.cols, turned.rows);
  const cv::Rect inside = where & cv::Rect(0, 0, img.cols, img.rows);
  if (inside.area() > 0) {
    turned(cv::Rect(inside.x - where.x, inside.y - where.y, inside.width, inside.height))
        .copyTo(img(inside));
  }
}

std::vector<Bar> histogram(const std::map<std::size_t, std::size_t>& h) {
  std::vector<Bar> bars;
  if (h.empty()) return bars;
  for (std::size_t k = h.begin()->first; k <= h.rbegin()->first; ++k) {
    auto it = h.find(k);
    bars.push_back({std::to_string(k), it == h.end() ? 0.0 : double(it->second)});
  }
  return bars;
}

}  // namespace

// The bars are a Plot2d of their outline.
void draw_bar_chart(cv::Mat& img, cv::Rect area, const std::string& title,
                    const std::vector<Bar>& bars, bool vertical_labels) {
  const int left = 50, top = 34, bottom = vertical_labels ? 130 : 40, right = 10;
  const cv::Rect plot(area.x + left, area.y + top, area.width - left - right,
                      area.height - top - bottom);
  text(img, title, {area.x + left, area.y + 22}, 0.6, 2);
  double max = 0;
  for (const Bar& b : bars) max = std::max(max, b.value);
  const auto [ymax, lines] = axis(max);
  const double n = static_cast<double>(std::max<std::size_t>(bars.size(), 1));

  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double a = double(i) + 0.15, b = double(i) + 0.85;
    xs.insert(xs.end(), {a, a, b, b});
    ys.insert(ys.end(), {0, bars[i].value, bars[i].value, 0});
  }
  if (xs.empty()) {
    xs = {0, 1};
    ys = {0, 0};
  }
  cv::Ptr<cv::plot::Plot2d> p = cv::plot::Plot2d::create(cv::Mat(xs), cv::Mat(ys));
  p->setPlotSize(plot.width, plot.height);
  p->setMinX(0);
  p->setMaxX(n);
  p->setMinY(0);
  p->setMaxY(ymax);
  p->setGridLinesNumber(lines);
  p->setPlotBackgroundColor(cv::Scalar(255, 255, 255));
  p->setPlotLineColor(kBar);
  p->setPlotLineWidth(2);
  p->setPlotAxisColor(kInk);
  p->setPlotGridColor(cv::Scalar(225, 225, 225));
  p->setShowText(false);
  p->setInvertOrientation(true);
  cv::Mat rendered;
  p->render(rendered);
  rendered.copyTo(img(plot));
  cv::rectangle(img, plot, cv::Scalar(160, 160, 160), 1);

  for (int k = 0; k <= lines; ++k) {
    const int y =
        plot.y + plot.height - static_cast<int>(std::lround(double(plot.height) * k / lines));
    const std::string v = std::to_string(static_cast<long long>(ymax * k / lines));
    int base = 0;
    const cv::Size s = cv::getTextSize(v, kFont, 0.4, 1, &base);
    text(img, v, {plot.x - s.width - 6, y + s.height / 2}, 0.4);
  }
  const double w = double(plot.width) / n;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int cx = plot.x + static_cast<int>((double(i) + 0.5) * w);
    const std::string v = std::to_string(static_cast<long long>(bars[i].value));
    int base = 0;
    const double vs = w < 30 ? 0.33 : 0.45;
    const cv::Size s = cv::getTextSize(v, kFont, vs, 1, &base);
    const int top_of_bar =
        plot.y + plot.height - static_cast<int>(double(plot.height) * bars[i].value / ymax);
    text(img, v, {cx - s.width / 2, std::max(plot.y + s.height + 2, top_of_bar - 4)}, vs);
    if (vertical_labels) {
      vertical_text(img, bars[i].label, {cx, plot.y + plot.height + 4}, 0.45);
    } else {
      const cv::Size ls = cv::getTextSize(bars[i].label, kFont, 0.45, 1, &base);
      text(img, bars[i].label, {cx - ls.width / 2, plot.y + plot.height + 18}, 0.45);
    }
  }
}

cv::Mat plot_dataset_stats(const DatasetStats& s, const std::string& title) {
  const int width = 1400, height = 980;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, title, {20, 32}, 0.8, 2);
  char line[200];
  std::snprintf(line, sizeof line, "%zu images, %zu objects, %zu relations", s.images, s.objects,
                s.relations);
  text(img, line, {20, 60}, 0.55);

  std::vector<Bar> classes;
  for (const auto& [name, count] : s.objects_per_class) classes.push_back({name, double(count)});
  draw_bar_chart(img, {0, 75, width, 470}, "Objects per category", classes, true);
  const int third = width / 3;
  draw_bar_chart(img, {0, 560, third, 400}, "Relations per image", histogram(s.relations_per_image),
                 false);
  draw_bar_chart(img, {third, 560, third, 400}, "Objects per image", histogram(s.objects_per_image),
                 false);
  draw_bar_chart(img, {2 * third, 560, third, 400}, "Pick layers per image (depth of the tree)",
                 histogram(s.pick_layers), false);

  return img;
}

}  // namespace vmrd

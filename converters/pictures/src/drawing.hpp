// Private to vmrd::pictures: what the pictures of annotations are drawn with. The inks, the
// sizes (Style: everything grows with one unit of the image's size), text measured, outlined
// and wrapped, dashes, arrows, dashed boxes and pick-layer circles.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "vmrd/number.hpp"

namespace vmrd::pictures_internal {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(35, 35, 35);
const cv::Scalar kOutline(20, 20, 20);
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kPanel(247, 245, 243);
const cv::Scalar kMuted(105, 105, 105);
const cv::Scalar kRule(200, 200, 200);
const cv::Scalar kBelowImage(226, 226, 226);  // under an image less high than the panel
const cv::Scalar kRed(36, 28, 215);
const cv::Scalar kUnmatched(165, 165, 165);

cv::Scalar scalar(cv::Vec3b c);

bool is_light(const cv::Scalar& c);

// Sizes, in pixels, for an image: everything scales with one unit.
struct Style {
  double u = 1;
  double font = 0.5;      // labels and panel text
  double heading = 0.58;  // panel headings
  double title = 0.7;     // the panel's title
  int text = 1;           // text thickness
  int box = 2;            // box outline
  int line = 2;           // arrows and edges
  int pad = 4;            // inside labels and nodes
  int radius = 9;         // pick-layer circles
  int margin = 16;        // panel margins
  explicit Style(cv::Size image) {
    u = std::clamp(std::min(image.width, image.height) / 480.0, 1.0, 4.0);
    font = 0.5 * u;
    heading = 0.58 * u;
    title = 0.7 * u;
    text = std::max(1, iround(u * 0.9));
    box = std::max(2, iround(2 * u));
    line = std::max(2, iround(2 * u));
    pad = std::max(3, iround(4 * u));
    radius = std::max(8, iround(10 * u));
    margin = iround(16 * u);
  }
  int px(double v) const { return std::max(1, iround(v * u)); }
};

// The width of the dark outline drawn under a line of width `t`.
int halo(int t);

// --- text --------------------------------------------------------------------------------------

struct TextBox {
  cv::Size size;  // width, and height above the baseline
  int baseline = 0;
};

TextBox measure(const std::string& s, double scale, int thickness);

// Text with a dark outline, so that it reads on any background.
void outlined_text(cv::Mat& img, const std::string& s, cv::Point org, double scale,
                   const cv::Scalar& color, int thickness, const cv::Scalar& outline = kOutline);

void plain_text(cv::Mat& img, const std::string& s, cv::Point org, double scale,
                const cv::Scalar& color, int thickness);

// Greedy word wrap to `width` pixels.
std::vector<std::string> wrap(const std::string& s, double scale, int thickness, int width);

std::string score_text(double score);

// --- lines, arrows, boxes -----------------------------------------------------------------------

cv::Point to_point(cv::Point2d p);

// Calls segment(a, b) for the dashes of a -> b.
void for_each_dash(cv::Point2d a, cv::Point2d b, double dash, double gap,
                   const std::function<void(cv::Point2d, cv::Point2d)>& segment);

// The arrowhead triangle with its tip at `tip`, pointing along `dir` (unit).
std::array<cv::Point, 3> head_points(cv::Point2d tip, cv::Point2d dir, double length);

void draw_head(cv::Mat& img, cv::Point2d tip, cv::Point2d dir, double length,
               const cv::Scalar& color, int thickness);

// A polyline arrow through `points` (at least two), its head at the last point.
void draw_arrow(cv::Mat& img, const std::vector<cv::Point2d>& points, const cv::Scalar& color,
                int thickness, bool dashed, const Style& st);

void dashed_rect(cv::Mat& img, cv::Rect r, const cv::Scalar& color, int thickness, const Style& st,
                 bool outline);

// A pick-layer circle: a number (or "?") in a filled circle ringed in `ring`.
void layer_circle(cv::Mat& img, cv::Point centre, const std::string& label, const cv::Scalar& ring,
                  bool unknown, const Style& st);

}  // namespace vmrd::pictures_internal

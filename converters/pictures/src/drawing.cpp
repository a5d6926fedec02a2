#include "drawing.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

namespace vmrd::pictures_internal {

cv::Scalar scalar(cv::Vec3b c) {
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

bool is_light(const cv::Scalar& c) {
  return 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2] > 150;
}

// The width of the dark outline drawn under a line of width `t`.
int halo(int t) {
  return t + 2 * std::max(1, t / 2);
}

TextBox measure(const std::string& s, double scale, int thickness) {
  TextBox t;
  t.size = cv::getTextSize(s, kFont, scale, thickness, &t.baseline);
  return t;
}

// Text with a dark outline, so that it reads on any background.
void outlined_text(cv::Mat& img, const std::string& s, cv::Point org, double scale,
                   const cv::Scalar& color, int thickness, const cv::Scalar& outline) {
  cv::putText(img, s, org, kFont, scale, outline, thickness + 2, cv::LINE_AA);
  cv::putText(img, s, org, kFont, scale, color, thickness, cv::LINE_AA);
}

void plain_text(cv::Mat& img, const std::string& s, cv::Point org, double scale,
                const cv::Scalar& color, int thickness) {
  cv::putText(img, s, org, kFont, scale, color, thickness, cv::LINE_AA);
}

// Greedy word wrap to `width` pixels.
std::vector<std::string> wrap(const std::string& s, double scale, int thickness, int width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at < s.size()) {
    std::size_t end = s.find(' ', at);
    if (end == std::string::npos) end = s.size();
    const std::string word = s.substr(at, end - at);
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && measure(candidate, scale, thickness).size.width > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    at = end + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

std::string score_text(double score) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", score);
  return buf;
}

// --- lines, arrows, boxes -----------------------------------------------------------------------

cv::Point to_point(cv::Point2d p) {
  return {iround(p.x), iround(p.y)};
}

// Calls segment(a, b) for the dashes of a -> b.
void for_each_dash(cv::Point2d a, cv::Point2d b, double dash, double gap,
                   const std::function<void(cv::Point2d, cv::Point2d)>& segment) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len < 0.5) return;
  const cv::Point2d dir = (b - a) / len;
  for (double t = 0; t < len; t += dash + gap) {
    segment(a + dir * t, a + dir * std::min(len, t + dash));
  }
}

// The arrowhead triangle with its tip at `tip`, pointing along `dir` (unit).
std::array<cv::Point, 3> head_points(cv::Point2d tip, cv::Point2d dir, double length) {
  const cv::Point2d perp(-dir.y, dir.x);
  const cv::Point2d base = tip - dir * length;
  return {to_point(tip), to_point(base + perp * (length * 0.5)),
          to_point(base - perp * (length * 0.5))};
}

void draw_head(cv::Mat& img, cv::Point2d tip, cv::Point2d dir, double length,
               const cv::Scalar& color, int thickness) {
  const auto pts = head_points(tip, dir, length);
  cv::polylines(img, std::vector<cv::Point>(pts.begin(), pts.end()), true, kOutline,
                std::max(3, thickness), cv::LINE_AA);
  cv::fillConvexPoly(img, pts.data(), 3, color, cv::LINE_AA);
}

// A polyline arrow through `points` (at least two), its head at the last point.
void draw_arrow(cv::Mat& img, const std::vector<cv::Point2d>& points, const cv::Scalar& color,
                int thickness, bool dashed, const Style& st) {
  const cv::Point2d tip = points.back(), before = points[points.size() - 2];
  const double last = std::hypot(tip.x - before.x, tip.y - before.y);
  if (last < 1) return;
  const cv::Point2d dir = (tip - before) / last;
  const double head = std::min(13 * st.u, last * 0.7);
  std::vector<cv::Point2d> shaft = points;
  shaft.back() = tip - dir * (head * 0.8);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t k = 0; k + 1 < shaft.size(); ++k) {
      const cv::Scalar& c = pass == 0 ? kOutline : color;
      const int t = pass == 0 ? halo(thickness) : thickness;
      if (dashed) {
        for_each_dash(shaft[k], shaft[k + 1], 9 * st.u, 6 * st.u,
                      [&](cv::Point2d p, cv::Point2d q) {
                        cv::line(img, to_point(p), to_point(q), c, t, cv::LINE_AA);
                      });
      } else {
        cv::line(img, to_point(shaft[k]), to_point(shaft[k + 1]), c, t, cv::LINE_AA);
      }
    }
  }
  draw_head(img, tip, dir, head, color, thickness);
}

void dashed_rect(cv::Mat& img, cv::Rect r, const cv::Scalar& color, int thickness, const Style& st,
                 bool outline) {
  const cv::Point2d a(r.x, r.y), b(r.x + r.width - 1, r.y),
      c(r.x + r.width - 1, r.y + r.height - 1), d(r.x, r.y + r.height - 1);
  const double dash = 9 * st.u, gap = 5 * st.u;
  for (int pass = outline ? 0 : 1; pass < 2; ++pass) {
    const cv::Scalar& col = pass == 0 ? kOutline : color;
    const int t = pass == 0 ? halo(thickness) : thickness;
    for (auto [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{d, c}, std::pair{a, d}}) {
      for_each_dash(p, q, dash, gap, [&](cv::Point2d s, cv::Point2d e) {
        cv::line(img, to_point(s), to_point(e), col, t, cv::LINE_8);
      });
    }
  }
}

// A pick-layer circle: a number (or "?") in a filled circle ringed in `ring`.
void layer_circle(cv::Mat& img, cv::Point centre, const std::string& label, const cv::Scalar& ring,
                  bool unknown, const Style& st) {
  cv::circle(img, centre, st.radius + 1, kOutline, cv::FILLED, cv::LINE_AA);
  cv::circle(img, centre, st.radius, unknown ? kRed : ring, cv::FILLED, cv::LINE_AA);
  cv::circle(img, centre, st.radius - st.px(2.5), unknown ? kRed : kInk, cv::FILLED, cv::LINE_AA);
  const double scale = st.font * (label.size() > 1 ? 0.8 : 0.95);
  const TextBox t = measure(label, scale, st.text);
  plain_text(img, label, {centre.x - t.size.width / 2 - 1, centre.y + t.size.height / 2}, scale,
             kWhite, st.text);
}

}  // namespace vmrd::pictures_internal

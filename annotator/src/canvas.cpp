// The canvas. The image is scaled once per image (set_image); a redraw copies it and draws the
// overlays, so the cost of a redraw is one copy plus a few primitives per object. Boxes are
// drawn with exact (non-antialiased) lines on their border pixels, so that what is selected is
// where the pixels say; text, arrows and circles are antialiased.
#include "vmrd/annotator/canvas.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "vmrd/annotator/keymap.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/number.hpp"
#include "vmrd/pictures/palette.hpp"
#include "vmrd/relation_graph.hpp"

namespace vmrd::annotator {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.5;
constexpr double kSmallFont = 0.45;
constexpr int kLineHeight = 20;  // status line and help rows
constexpr int kMinImageHeight = 480;
constexpr int kHandle = 3;  // half the side of a handle square
const cv::Scalar kOutline(20, 20, 20);
const cv::Scalar kBand(48, 48, 48);
const cv::Scalar kBackground(70, 70, 70);
const cv::Scalar kBlank(128, 128, 128);
const cv::Scalar kText(235, 235, 235);
const cv::Scalar kMuted(170, 170, 170);
const cv::Scalar kUnsaved(0, 165, 255);
const cv::Scalar kVerified(90, 205, 90);
const cv::Scalar kError(120, 120, 255);
const cv::Scalar kUnknownClass(165, 165, 165);
const cv::Scalar kFlaggedText(90, 90, 255);

bool is_light(const cv::Scalar& c) {
  return 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2] > 140;
}

cv::Point to_point(cv::Point2d p) {
  return {iround(p.x), iround(p.y)};
}

double distance_to_segment(double x, double y, const Point& a, const Point& b, double* t_out) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x - a.x) * dx + (y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  if (t_out) *t_out = t;
  return std::hypot(x - (a.x + t * dx), y - (a.y + t * dy));
}

bool box_contains(const Box& b, double x, double y) {
  return x >= b.xmin && x <= b.xmax && y >= b.ymin && y <= b.ymax;
}

// Text of at most `width` pixels: cut with "..." when longer.
std::string fit_text(const std::string& s, double scale, int width) {
  int baseline = 0;
  if (cv::getTextSize(s, kFont, scale, 1, &baseline).width <= width) return s;
  std::string cut = s;
  while (!cut.empty()) {
    cut.pop_back();
    if (cv::getTextSize(cut + "...", kFont, scale, 1, &baseline).width <= width) break;
  }
  return cut + "...";
}

void text(cv::Mat& img, const std::string& s, cv::Point org, const cv::Scalar& colour,
          double scale = kFontScale) {
  cv::putText(img, s, org, kFont, scale, colour, 1, cv::LINE_AA);
}

// A rectangle outline `thickness` pixels wide inside `r`, with a one-pixel dark line outside.
void outlined_rect(cv::Mat& img, const cv::Rect& r, const cv::Scalar& colour, int thickness) {
  cv::rectangle(img, cv::Point(r.x - 1, r.y - 1), cv::Point(r.x + r.width, r.y + r.height),
                kOutline, 1, cv::LINE_8);
  for (int k = 0; k < thickness && 2 * k < std::min(r.width, r.height); ++k) {
    cv::rectangle(img, cv::Point(r.x + k, r.y + k),
                  cv::Point(r.x + r.width - 1 - k, r.y + r.height - 1 - k), colour, 1, cv::LINE_8);
  }
}

// A dashed frame kFlagGap pixels outside `r` (a flagged object: a finding names it), dashes of
// kDash pixels with gaps of kDash / 2, kFlagWidth wide, in kFlaggedColour, clipped to `img`.
constexpr int kFlagGap = 3, kDash = 8, kFlagWidth = 2;
void dashed_frame(cv::Mat& img, const cv::Rect& r) {
  const int x0 = r.x - kFlagGap - kFlagWidth, y0 = r.y - kFlagGap - kFlagWidth;
  const int x1 = r.x + r.width - 1 + kFlagGap + kFlagWidth;
  const int y1 = r.y + r.height - 1 + kFlagGap + kFlagWidth;
  const cv::Rect inside(0, 0, img.cols, img.rows);
  const auto dot = [&](int x, int y, int along) {
    if (along % (kDash + kDash / 2) >= kDash || !inside.contains({x, y})) return;
    img.at<cv::Vec3b>(y, x) = {static_cast<uchar>(kFlaggedColour[0]),
                               static_cast<uchar>(kFlaggedColour[1]),
                               static_cast<uchar>(kFlaggedColour[2])};
  };
  for (int w = 0; w < kFlagWidth; ++w) {
    for (int x = x0; x <= x1; ++x) {
      dot(x, y0 + w, x - x0);
      dot(x, y1 - w, x - x0);
    }
    for (int y = y0; y <= y1; ++y) {
      dot(x0 + w, y, y - y0);
      dot(x1 - w, y, y - y0);
    }
  }
}

// A proposal's dashed box on the border pixels of `r`, kProposalWidth wide, dashes of kDash
// pixels and gaps of kDash / 2 counted from the top-left corner, clipped to `img`.
constexpr int kProposalWidth = 2;
void dashed_box(cv::Mat& img, const cv::Rect& r, const cv::Scalar& colour) {
  const int x0 = r.x, y0 = r.y, x1 = r.x + r.width - 1, y1 = r.y + r.height - 1;
  const cv::Rect inside(0, 0, img.cols, img.rows);
  const cv::Vec3b c(static_cast<uchar>(colour[0]), static_cast<uchar>(colour[1]),
                    static_cast<uchar>(colour[2]));
  const auto dot = [&](int x, int y, int along) {
    if (along % (kDash + kDash / 2) < kDash && inside.contains({x, y})) img.at<cv::Vec3b>(y, x) = c;
  };
  for (int w = 0; w < kProposalWidth && 2 * w < std::min(r.width, r.height); ++w) {
    for (int x = x0; x <= x1; ++x) {
      dot(x, y0 + w, x - x0);
      dot(x, y1 - w, x - x0);
    }
    for (int y = y0; y <= y1; ++y) {
      dot(x0 + w, y, y - y0);
      dot(x1 - w, y, y - y0);
    }
  }
}

// A dashed line (a relation proposal), dashes of kDash pixels.
void dashed_line(cv::Mat& img, cv::Point2d from, cv::Point2d to, const cv::Scalar& colour) {
  const double len = std::hypot(to.x - from.x, to.y - from.y);
  if (len < 1) return;
  const cv::Point2d dir = (to - from) / len;
  for (double t = 0; t < len; t += kDash + kDash / 2) {
    const cv::Point2d a = from + dir * t, b = from + dir * std::min(len, t + kDash);
    cv::line(img, to_point(a), to_point(b), colour, 2, cv::LINE_AA);
  }
  cv::circle(img, to_point(to), 4, colour, cv::FILLED, cv::LINE_AA);
}

std::array<std::pair<Handle, cv::Point>, 8> handle_points(const cv::Rect& r) {
  const int x0 = r.x, y0 = r.y, x1 = r.x + r.width - 1, y1 = r.y + r.height - 1;
  const int xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
  return {{{Handle::top_left, {x0, y0}},
           {Handle::top_right, {x1, y0}},
           {Handle::bottom_right, {x1, y1}},
           {Handle::bottom_left, {x0, y1}},
           {Handle::top, {xm, y0}},
           {Handle::right, {x1, ym}},
           {Handle::bottom, {xm, y1}},
           {Handle::left, {x0, ym}}}};
}

void draw_arrow(cv::Mat& img, cv::Point2d from, cv::Point2d to, const cv::Scalar& colour,
                int thickness) {
  const double len = std::hypot(to.x - from.x, to.y - from.y);
  if (len < 2) return;
  const cv::Point2d dir = (to - from) / len, perp(-dir.y, dir.x);
  const double head = std::min(13.0 + thickness, len * 0.6);
  const cv::Point2d base = to - dir * head;
  const cv::Point2d shaft_end = to - dir * (head * 0.7);
  cv::line(img, to_point(from), to_point(shaft_end), kOutline, thickness + 2, cv::LINE_AA);
  cv::line(img, to_point(from), to_point(shaft_end), colour, thickness, cv::LINE_AA);
  cv::circle(img, to_point(from), thickness + 2, kOutline, cv::FILLED, cv::LINE_AA);
  cv::circle(img, to_point(from), thickness + 1, colour, cv::FILLED, cv::LINE_AA);
  const std::array<cv::Point, 3> tri = {to_point(to), to_point(base + perp * (head * 0.45)),
                                        to_point(base - perp * (head * 0.45))};
  cv::polylines(img, std::vector<cv::Point>(tri.begin(), tri.end()), true, kOutline, 2,
                cv::LINE_AA);
  cv::fillConvexPoly(img, tri.data(), 3, colour, cv::LINE_AA);
}

// The object of each node index (the first, when several share one), for lookups in constant
// time: an image may hold 100,000 objects.
std::unordered_map<int, const Object*> by_index(const Annotation& annotation) {
  std::unordered_map<int, const Object*> out;
  out.reserve(annotation.objects.size());
  for (const Object& o : annotation.objects) out.emplace(o.index, &o);
  return out;
}

// The layer of every node when the relations have a cycle: a node's layer is one more than the
// largest of the objects resting on it (0 when none does); nodes on or under a cycle get none.
// Kahn's algorithm, from the objects nothing rests on down: linear in objects and relations.
std::unordered_map<int, int> peel_layers(const Annotation& annotation) {
  std::unordered_map<int, std::size_t> node;  // index -> position in `indices`
  std::vector<int> indices;
  for (const Object& o : annotation.objects) {
    if (node.emplace(o.index, indices.size()).second) indices.push_back(o.index);
  }
  const std::size_t n = indices.size();
  std::vector<std::vector<std::size_t>> supports(n);  // what each node rests on
  std::vector<std::size_t> resting(n, 0);             // how many rest on each, not yet placed
  for (const auto& [parent, child] : support_edges(annotation)) {
    const std::size_t p = node.at(parent);
    supports[node.at(child)].push_back(p);
    ++resting[p];
  }
  std::vector<int> layer(n, 0);
  std::vector<std::size_t> ready;
  for (std::size_t v = 0; v < n; ++v) {
    if (resting[v] == 0) ready.push_back(v);
  }
  std::unordered_map<int, int> out;
  while (!ready.empty()) {
    const std::size_t v = ready.back();
    ready.pop_back();
    out.emplace(indices[v], layer[v]);
    for (std::size_t p : supports[v]) {
      layer[p] = std::max(layer[p], layer[v] + 1);
      if (--resting[p] == 0) ready.push_back(p);
    }
  }
  return out;
}

}  // namespace

// --- geometry -----------------------------------------------------------------------------------

Viewport Viewport::fit(int image_width, int image_height, int max_width, int max_height) {
  Viewport v;
  v.image_width = std::max(1, image_width);
  v.image_height = std::max(1, image_height);
  const double s = std::min({1.0, static_cast<double>(std::max(1, max_width)) / v.image_width,
                             static_cast<double>(std::max(1, max_height)) / v.image_height});
  v.width = std::clamp(static_cast<int>(std::floor(v.image_width * s + 1e-9)), 1, v.image_width);
  v.height = std::clamp(static_cast<int>(std::floor(v.image_height * s + 1e-9)), 1, v.image_height);
  return v;
}

double Viewport::scale() const {
  return static_cast<double>(width) / image_width;
}

bool Viewport::contains(int col, int row) const {
  return col >= 0 && row >= 0 && col < width && row < height;
}

Point Viewport::to_image(int col, int row) const {
  // Integer arithmetic: exact for every scale.
  const long long c = std::clamp(col, 0, width - 1), r = std::clamp(row, 0, height - 1);
  return {static_cast<double>(c * image_width / width + 1),
          static_cast<double>(r * image_height / height + 1)};
}

cv::Rect Viewport::to_canvas(const Box& box) const {
  const double sx = static_cast<double>(width) / image_width;
  const double sy = static_cast<double>(height) / image_height;
  auto first = [](double v, double s, int n) {
    return std::clamp(static_cast<int>(std::floor((v - 1) * s + 1e-9)), 0, n - 1);
  };
  auto last = [](double v, double s, int n) {
    return std::clamp(static_cast<int>(std::ceil(v * s - 1e-9)) - 1, 0, n - 1);
  };
  const int x0 = first(box.xmin, sx, width), y0 = first(box.ymin, sy, height);
  const int x1 = std::max(x0, last(box.xmax, sx, width));
  const int y1 = std::max(y0, last(box.ymax, sy, height));
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

cv::Point2d Viewport::to_canvas(const Point& p) const {
  const double sx = static_cast<double>(width) / image_width;
  const double sy = static_cast<double>(height) / image_height;
  return {(p.x - 0.5) * sx - 0.5, (p.y - 0.5) * sy - 0.5};
}

Point box_centre(const Box& box) {
  return {(box.xmin + box.xmax) / 2, (box.ymin + box.ymax) / 2};
}

Box span_box(const Point& a, const Point& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

std::vector<Arrow> arrows(const Annotation& annotation) {
  std::vector<Arrow> out;
  const auto objects = by_index(annotation);
  for (const auto& [parent, child] : support_edges(annotation)) {
    const auto c_at = objects.find(child), p_at = objects.find(parent);
    if (c_at == objects.end() || p_at == objects.end()) continue;
    const Object* c = c_at->second;
    const Object* p = p_at->second;
    Arrow a;
    a.child = child;
    a.parent = parent;
    a.from = box_centre(c->box);
    a.to = box_centre(p->box);
    if (box_contains(c->box, a.to.x, a.to.y)) {
      // The bands of the parent's box outside the child's box; the widest one's middle.
      const Box& pb = p->box;
      const Box& cb = c->box;
      struct Band {
        double room;
        Point at;
      };
      const std::array<Band, 4> bands = {{
          {cb.xmin - pb.xmin, {(pb.xmin + cb.xmin - 1) / 2, a.to.y}},
          {pb.xmax - cb.xmax, {(pb.xmax + cb.xmax + 1) / 2, a.to.y}},
          {cb.ymin - pb.ymin, {a.to.x, (pb.ymin + cb.ymin - 1) / 2}},
          {pb.ymax - cb.ymax, {a.to.x, (pb.ymax + cb.ymax + 1) / 2}},
      }};
      const Band* best = &bands[0];
      for (const Band& b : bands) {
        if (b.room > best->room) best = &b;
      }
      if (best->room >= 1) a.to = best->at;
    }
    out.push_back(a);
  }
  return out;
}

Hit hit_box(const Annotation& annotation, double x, double y) {
  Hit hit;
  double best_area = std::numeric_limits<double>::infinity();
  for (const Object& o : annotation.objects) {
    if (!box_contains(o.box, x, y)) continue;
    const double area = o.box.width() * o.box.height();
    if (area <= best_area) {  // `<=`: the later object, drawn on top, wins a tie
      best_area = area;
      hit.kind = Hit::Kind::box;
      hit.index = o.index;
    }
  }
  return hit;
}

Hit hit_test(const Annotation& annotation, double x, double y, double tolerance) {
  Hit best_link;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Arrow& a : arrows(annotation)) {
    double t = 0;
    const double d = distance_to_segment(x, y, a.from, a.to, &t);
    if (d > tolerance || d >= best_distance) continue;
    const double len = std::hypot(a.to.x - a.from.x, a.to.y - a.from.y);
    const double along = t * len;
    if (along < 2 * tolerance || len - along < 2 * tolerance) continue;
    best_distance = d;
    best_link.kind = Hit::Kind::link;
    best_link.child = a.child;
    best_link.parent = a.parent;
  }
  if (best_link.kind == Hit::Kind::link) return best_link;
  return hit_box(annotation, x, y);
}

Handle handle_at(const Viewport& viewport, const Box& box, int col, int row, int tolerance) {
  for (const auto& [handle, p] : handle_points(viewport.to_canvas(box))) {
    if (std::abs(col - p.x) <= tolerance && std::abs(row - p.y) <= tolerance) return handle;
  }
  return Handle::none;
}

Box drag_handle(const Box& box, Handle handle, const Point& to, int image_width, int image_height) {
  Box b = box;
  const double x = std::clamp(to.x, 1.0, static_cast<double>(image_width));
  const double y = std::clamp(to.y, 1.0, static_cast<double>(image_height));
  const bool moves_left =
      handle == Handle::top_left || handle == Handle::left || handle == Handle::bottom_left;
  const bool moves_right =
      handle == Handle::top_right || handle == Handle::right || handle == Handle::bottom_right;
  const bool moves_top =
      handle == Handle::top_left || handle == Handle::top || handle == Handle::top_right;
  const bool moves_bottom =
      handle == Handle::bottom_left || handle == Handle::bottom || handle == Handle::bottom_right;
  if (moves_left) b.xmin = std::min(x, b.xmax);
  if (moves_right) b.xmax = std::max(x, b.xmin);
  if (moves_top) b.ymin = std::min(y, b.ymax);
  if (moves_bottom) b.ymax = std::max(y, b.ymin);
  return b;
}

Point clamp_move(const Box& box, double dx, double dy, int image_width, int image_height) {
  const double x = std::clamp(dx, 1 - box.xmin, std::max(1 - box.xmin, image_width - box.xmax));
  const double y = std::clamp(dy, 1 - box.ymin, std::max(1 - box.ymin, image_height - box.ymax));
  return {x, y};
}

cv::Scalar class_colour(const std::vector<std::string>& classes, const std::string& name) {
  const int position = class_position(classes, name);
  if (position < 0) return kUnknownClass;
  return vmrd::scalar(kObjectColors[static_cast<std::size_t>(position) % kObjectColors.size()]);
}

std::vector<std::pair<int, std::string>> pick_labels(const Annotation& annotation) {
  std::unordered_map<int, int> layer;
  try {
    const auto layers = pick_layers(annotation);
    for (std::size_t l = 0; l < layers.size(); ++l) {
      for (int index : layers[l]) layer[index] = static_cast<int>(l);
    }
  } catch (const CycleError&) {
    layer = peel_layers(annotation);
  }
  std::vector<std::pair<int, std::string>> labels;
  std::unordered_set<int> seen;
  for (const Object& o : annotation.objects) {
    if (!seen.insert(o.index).second) continue;
    const auto it = layer.find(o.index);
    labels.push_back({o.index, it == layer.end() ? "!" : std::to_string(it->second + 1)});
  }
  return labels;
}

// --- the canvas ---------------------------------------------------------------------------------

void Canvas::set_image(const cv::Mat& image, int max_width, int max_height) {
  viewport_ = Viewport::fit(image.cols, image.rows, max_width, max_height);
  cv::Mat bgr;
  if (image.empty()) {
    set_blank(1, 1, max_width, max_height);
    return;
  }
  if (image.channels() == 1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  } else {
    bgr = image;
  }
  if (viewport_.width == bgr.cols && viewport_.height == bgr.rows) {
    bgr.copyTo(scaled_);
  } else {
    cv::resize(bgr, scaled_, cv::Size(viewport_.width, viewport_.height), 0, 0, cv::INTER_AREA);
  }
}

void Canvas::set_blank(int width, int height, int max_width, int max_height) {
  viewport_ = Viewport::fit(width, height, max_width, max_height);
  scaled_.create(viewport_.height, viewport_.width, CV_8UC3);
  scaled_.setTo(kBlank);
}

int Canvas::status_height() const {
  return 2 * kLineHeight + 10;
}

cv::Size Canvas::size() const {
  return {std::max(viewport_.width, kMinWidth),
          std::max(viewport_.height, kMinImageHeight) + status_height()};
}

cv::Point Canvas::pick_centre(const Box& box) const {
  const cv::Rect r = viewport_.to_canvas(box);
  const int inset = kPickRadius + 3;
  // Inside the top-right corner when the box has room, else on the corner.
  const int x = r.width >= 2 * inset ? r.x + r.width - 1 - inset : r.x + r.width - 1;
  const int y = r.height >= 2 * inset ? r.y + inset : r.y;
  return {x, y};
}

namespace {

// The status line under the image, from `top`: where, the id, saved or not, verified, the mode,
// then the message.
void draw_status_line(cv::Mat& out, const CanvasState& state, int top, int status_height) {
  const cv::Size sz = out.size();
  int baseline = 0;
  cv::rectangle(out, cv::Rect(0, top, sz.width, status_height), kBand, cv::FILLED);
  struct Part {
    std::string text;
    cv::Scalar colour;
  };
  std::vector<Part> parts;
  std::string where =
      "image " + std::to_string(state.position + 1) + " of " + std::to_string(state.count);
  parts.push_back({where, kText});
  if (!state.id.empty()) parts.push_back({state.id, kText});
  parts.push_back(state.modified ? Part{"unsaved", kUnsaved} : Part{"saved", kMuted});
  if (state.verified) parts.push_back({"verified", kVerified});
  if (!state.review.empty()) parts.push_back({state.review, kFlaggedText});
  if (!state.mode.empty()) parts.push_back({"mode: " + state.mode, kText});
  parts.push_back({"h: help", kMuted});
  int x = 8;
  const int y = top + kLineHeight;
  for (const Part& p : parts) {
    const std::string s = fit_text(p.text, kFontScale, std::max(0, sz.width - x - 8));
    text(out, s, {x, y}, p.colour);
    x += cv::getTextSize(s, kFont, kFontScale, 1, &baseline).width + 18;
    if (x >= sz.width - 8) break;
  }
  if (!state.message.empty()) {
    text(out, fit_text(state.message, kFontScale, sz.width - 16), {8, top + 2 * kLineHeight + 2},
         state.message_is_error ? kError : kText);
  }
}

// The help overlay: the key map (the same table the window dispatches with) and the mouse.
void draw_help(cv::Mat& out) {
  const cv::Size sz = out.size();
  int baseline = 0;
  std::vector<std::string> lines = {"Keys"};
  for (const std::string& l : help_lines()) lines.push_back(l);
  lines.push_back("");
  lines.push_back("Mouse");
  lines.push_back("click         select a box or an arrow");
  lines.push_back("drag a box    move it;  drag a handle: resize it");
  lines.push_back("Esc           cancel the current mode or prompt; h closes this help");
  int width = 0;
  for (const std::string& l : lines) {
    width = std::max(width, cv::getTextSize(l, kFont, kFontScale, 1, &baseline).width);
  }
  const int pad = 12;
  cv::Rect panel(0, 0, width + 2 * pad, static_cast<int>(lines.size()) * kLineHeight + 2 * pad);
  panel.x = std::max(0, (sz.width - panel.width) / 2);
  panel.y = std::max(0, (sz.height - panel.height) / 2);
  panel &= cv::Rect(0, 0, sz.width, sz.height);
  cv::Mat roi = out(panel);
  roi.convertTo(roi, -1, 0.2, 10);
  cv::rectangle(out, panel, kMuted, 1);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const bool heading = lines[k] == "Keys" || lines[k] == "Mouse";
    text(out, lines[k], {panel.x + pad, panel.y + pad + static_cast<int>(k + 1) * kLineHeight - 5},
         heading ? kSelectedColour : kText);
  }
}

}  // namespace

void Canvas::draw(const Annotation& annotation, const std::vector<std::string>& classes,
                  const CanvasState& state, cv::Mat& out) const {
  const cv::Size sz = size();
  out.create(sz, CV_8UC3);
  const int vw = viewport_.width, vh = viewport_.height;
  if (vw < sz.width || vh < sz.height - status_height()) out.setTo(kBackground);
  if (!scaled_.empty()) scaled_.copyTo(out(cv::Rect(0, 0, vw, vh)));
  cv::Mat image_area = out(cv::Rect(0, 0, vw, vh));

  // Which relations lie on a cycle (drawn red).
  std::set<std::pair<int, int>> cycle_edges;  // (child, parent)
  const std::vector<int> cycle = find_cycle(annotation);
  for (std::size_t k = 0; k < cycle.size(); ++k) {
    cycle_edges.insert({cycle[k], cycle[(k + 1) % cycle.size()]});
  }

  // Each class's colour once (class_colour compares the name with every class of the list).
  std::unordered_map<std::string, cv::Scalar> colours;
  const auto colour_of = [&](const std::string& name) -> const cv::Scalar& {
    auto it = colours.find(name);
    if (it == colours.end()) it = colours.emplace(name, class_colour(classes, name)).first;
    return it->second;
  };

  // Boxes, the selected one last.
  const Object* selected = state.selected ? annotation.find(*state.selected) : nullptr;
  for (const Object& o : annotation.objects) {
    if (&o == selected) continue;
    const int thickness = state.link_from && *state.link_from == o.index ? 4 : 2;
    const cv::Scalar colour =
        state.link_from && *state.link_from == o.index ? kSelectedColour : colour_of(o.name);
    outlined_rect(image_area, viewport_.to_canvas(o.box), colour, thickness);
  }
  if (selected) outlined_rect(image_area, viewport_.to_canvas(selected->box), kSelectedColour, 3);
  for (int index : state.flagged) {
    if (const Object* o = annotation.find(index)) {
      dashed_frame(image_area, viewport_.to_canvas(o->box));
    }
  }

  // Arrows: from the child to its support.
  for (const Arrow& a : arrows(annotation)) {
    const bool is_selected =
        state.selected_link && *state.selected_link == std::pair{a.child, a.parent};
    const cv::Scalar& colour = is_selected                              ? kSelectedColour
                               : cycle_edges.count({a.child, a.parent}) ? kCycleColour
                                                                        : kArrowColour;
    draw_arrow(image_area, viewport_.to_canvas(a.from), viewport_.to_canvas(a.to), colour,
               is_selected ? 3 : 2);
  }

  // Labels: "<index> <class>" above the box, or inside its top when there is no room above.
  int baseline = 0;
  const int label_height =
      cv::getTextSize("Hg", kFont, kSmallFont, 1, &baseline).height + baseline + 4;
  for (const Object& o : annotation.objects) {
    const cv::Rect r = viewport_.to_canvas(o.box);
    const std::string label = std::to_string(o.index) + " " + o.name;
    const cv::Size t = cv::getTextSize(label, kFont, kSmallFont, 1, &baseline);
    const bool is_selected = &o == selected;
    const cv::Scalar colour = is_selected ? kSelectedColour : colour_of(o.name);
    int y = r.y - label_height - 1;
    if (y < 0) y = r.y + 3;
    const int x = std::clamp(r.x, 0, std::max(0, vw - t.width - 6));
    const cv::Rect back(x, y, t.width + 6, label_height);
    cv::rectangle(image_area, back, colour, cv::FILLED);
    cv::rectangle(image_area, back, kOutline, 1);
    cv::putText(image_area, label, {x + 3, y + label_height - baseline - 2}, kFont, kSmallFont,
                is_light(colour) ? kOutline : cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }

  // Handles of the selected box.
  if (selected) {
    for (const auto& [handle, p] : handle_points(viewport_.to_canvas(selected->box))) {
      cv::rectangle(image_area, {p.x - kHandle - 1, p.y - kHandle - 1},
                    {p.x + kHandle + 1, p.y + kHandle + 1}, kOutline, cv::FILLED);
      cv::rectangle(image_area, {p.x - kHandle, p.y - kHandle}, {p.x + kHandle, p.y + kHandle},
                    kSelectedColour, cv::FILLED);
    }
  }

  // Pick-order numbers: 1 = free to pick now.
  const auto objects = by_index(annotation);
  for (const auto& [index, label] : pick_labels(annotation)) {
    const Object* o = objects.at(index);
    const cv::Point c = pick_centre(o->box);
    const bool none = label == "!";
    cv::circle(image_area, c, kPickRadius + 1, kOutline, cv::FILLED, cv::LINE_AA);
    cv::circle(image_area, c, kPickRadius, none ? kCycleColour : cv::Scalar(255, 255, 255),
               cv::FILLED, cv::LINE_AA);
    const double scale = label.size() > 1 ? 0.4 : 0.5;
    const cv::Size t = cv::getTextSize(label, kFont, scale, 1, &baseline);
    cv::putText(image_area, label, {c.x - t.width / 2, c.y + t.height / 2}, kFont, scale,
                none ? cv::Scalar(255, 255, 255) : kOutline, 1, cv::LINE_AA);
  }

  // The model's proposals, dashed, with their labels above.
  for (std::size_t k = 0; k < state.proposals.size(); ++k) {
    const CanvasState::ProposalBox& p = state.proposals[k];
    const cv::Scalar& colour = state.selected_proposal == k ? kSelectedColour : kProposalColour;
    const cv::Rect r = viewport_.to_canvas(p.box);
    dashed_box(image_area, r, colour);
    int y = r.y - 4;
    if (y < label_height) y = r.y + label_height;
    text(image_area, p.label, {std::clamp(r.x, 0, std::max(0, vw - 40)), y}, colour, kSmallFont);
  }
  if (state.proposal_link) {
    dashed_line(image_area, viewport_.to_canvas(state.proposal_link->first),
                viewport_.to_canvas(state.proposal_link->second), kSelectedColour);
  }

  if (state.rubber_band) {
    outlined_rect(image_area, viewport_.to_canvas(*state.rubber_band), kSelectedColour, 1);
  }

  const int top = std::max(vh, kMinImageHeight);
  draw_status_line(out, state, top, status_height());
  if (state.show_help) draw_help(out);
}

}  // namespace vmrd::annotator

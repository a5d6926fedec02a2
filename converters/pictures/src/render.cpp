// Pictures of annotated images. The picture is built in two parts: the image with boxes, labels,
// pick-layer circles and support arrows; and the panel, whose relation trees are laid out in
// layers (layer 1 at the top), long edges routed through placeholder slots of the layers they
// cross and nodes ordered by barycentre sweeps so that edges cross little. Everything is drawn
// with integer geometry in a fixed order, so the same input gives the same bytes.
#include "vmrd/pictures/render.hpp"
#include "vmrd/number.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <utility>

#include "drawing.hpp"
#include "tree_layout.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/pictures/palette.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {

using namespace pictures_internal;

namespace {

namespace fs = std::filesystem;

// --- boxes in image pixels ----------------------------------------------------------------------

// The 0-based pixel rectangle of a 1-based inclusive box.
struct PixelBox {
  int x0, y0, x1, y1;  // inclusive
  cv::Point2d centre() const { return {(x0 + x1) / 2.0, (y0 + y1) / 2.0}; }
  bool contains(cv::Point2d p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

PixelBox pixel_box(const Box& b) {
  return {iround(b.xmin) - 1, iround(b.ymin) - 1, iround(b.xmax) - 1, iround(b.ymax) - 1};
}

// Where an arrow from `child` to `parent` ends: the parent's centre, unless that lies in the
// child's box or too close to the child's centre (an object lying inside the box of what it
// rests on); then the middle of the widest strip of the parent's box outside the child's box.
cv::Point2d arrow_target(const PixelBox& child, const PixelBox& parent, double min_length) {
  const cv::Point2d pc = parent.centre(), cc = child.centre();
  if (!child.contains(pc) && std::hypot(pc.x - cc.x, pc.y - cc.y) >= min_length) return pc;
  struct Strip {
    double room;
    cv::Point2d at;
  };
  const std::array<Strip, 4> strips = {{
      {static_cast<double>(child.x0 - parent.x0), {(parent.x0 + child.x0) / 2.0, pc.y}},
      {static_cast<double>(parent.x1 - child.x1), {(parent.x1 + child.x1) / 2.0, pc.y}},
      {static_cast<double>(child.y0 - parent.y0), {pc.x, (parent.y0 + child.y0) / 2.0}},
      {static_cast<double>(parent.y1 - child.y1), {pc.x, (parent.y1 + child.y1) / 2.0}},
  }};
  const Strip* best = &strips[0];
  for (const Strip& s : strips) {
    if (s.room > best->room) best = &s;
  }
  return best->room >= 8 ? best->at : pc;
}

// Something drawn that labels should not hide; arrowheads and circles weigh more than lines.
struct Obstacle {
  cv::Rect rect;
  int weight = 1;
};

long long overlap(const cv::Rect& r, const std::vector<Obstacle>& obstacles) {
  long long cost = 0;
  for (const Obstacle& o : obstacles)
    cost += static_cast<long long>((r & o.rect).area()) * o.weight;
  return cost;
}

// The first candidate (moved inside `bounds`) that overlaps the obstacles least.
cv::Rect place(cv::Size size, const std::vector<cv::Point>& candidates, cv::Size bounds,
               const std::vector<Obstacle>& obstacles) {
  cv::Rect best;
  long long best_cost = -1;
  for (cv::Point p : candidates) {
    p.x = std::clamp(p.x, 0, std::max(0, bounds.width - size.width));
    p.y = std::clamp(p.y, 0, std::max(0, bounds.height - size.height));
    const cv::Rect r(p, size);
    const long long cost = overlap(r, obstacles);
    if (best_cost < 0 || cost < best_cost) {
      best = r;
      best_cost = cost;
    }
  }
  return best;
}

// --- what is drawn ------------------------------------------------------------------------------

struct Item {  // an object or a kept detection, as drawn
  int id = 0;  // Object::index, or detection position
  PixelBox box;
  std::string label;
  cv::Scalar color;
  std::string layer;  // the circle's text ("" for none)
  bool no_layer = false;
  cv::Point2d anchor;  // where its arrows start and end
};

// Where the arrows of an object start and end: its box centre, unless the box of something
// resting on it (directly or not) covers the centre or comes within `clearance` of it; then the
// point of its box farthest from those boxes and from its own edges (the nearest to the centre of
// such points), so that the arrow ends on the part of the object that shows.
cv::Point2d anchor_point(const PixelBox& box, const std::vector<PixelBox>& covers, double clearance,
                         int circle) {
  const cv::Point2d centre = box.centre();
  if (std::none_of(covers.begin(), covers.end(), [&](const PixelBox& c) {
        const PixelBox grown{iround(c.x0 - clearance), iround(c.y0 - clearance),
                             iround(c.x1 + clearance), iround(c.y1 + clearance)};
        return grown.contains(centre);
      })) {
    return centre;
  }
  const int w = box.x1 - box.x0 + 1, h = box.y1 - box.y0 + 1;
  if (w <= 2 || h <= 2 || w > 20000 || h > 20000) return centre;
  cv::Mat mask(h + 2, w + 2, CV_8U, cv::Scalar(0));
  mask(cv::Rect(1, 1, w, h)).setTo(255);
  const cv::Rect all(0, 0, w + 2, h + 2);
  // The covering boxes, and the pick-layer circles at the top-left corners (theirs and its own).
  auto clear = [&](const cv::Rect& r) {
    const cv::Rect in = r & all;
    if (in.area() > 0) mask(in).setTo(0);
  };
  clear({-circle, -circle, 2 * circle + 2, 2 * circle + 2});
  for (const PixelBox& c : covers) {
    const cv::Point at(c.x0 - box.x0 + 1, c.y0 - box.y0 + 1);
    clear({at.x, at.y, c.x1 - c.x0 + 1, c.y1 - c.y0 + 1});
    clear({at.x - circle, at.y - circle, 2 * circle + 1, 2 * circle + 1});
  }
  cv::Mat dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double max = 0;
  cv::minMaxLoc(dist, nullptr, &max);
  if (max < 3) return centre;
  const double cx = centre.x - box.x0 + 1, cy = centre.y - box.y0 + 1;
  cv::Point best(-1, -1);
  double best_d2 = 0;
  // Among the points about as far from everything as can be, the nearest to the centre; on ties
  // the lowest, then the rightmost (labels and circles sit at the top left).
  for (int y = 0; y < dist.rows; ++y) {
    const float* row = dist.ptr<float>(y);
    for (int x = 0; x < dist.cols; ++x) {
      if (row[x] < max - 1) continue;
      const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      if (best.x < 0 || d2 <= best_d2) {
        best = {x, y};
        best_d2 = d2;
      }
    }
  }
  return {static_cast<double>(box.x0 + best.x - 1), static_cast<double>(box.y0 + best.y - 1)};
}

// Items, tree and warnings of one graph (ground truth or predictions).
struct Scene {
  std::vector<Item> items;
  Tree tree;
  Layering layering;
  std::vector<std::pair<int, int>> edges;  // (parent, child) ids
};

Scene make_scene(const Annotation& graph, std::vector<Item> items, bool predicted, double clearance,
                 int circle) {
  Scene s;
  s.layering = layer_graph(graph);
  s.edges = support_edges(graph);
  const auto on_cycle = cycle_edges(s.layering.cycle);
  const std::set<int> cycle_nodes(s.layering.cycle.begin(), s.layering.cycle.end());
  std::map<int, int> layer_of;
  for (std::size_t l = 0; l < s.layering.layers.size(); ++l) {
    for (int id : s.layering.layers[l]) layer_of[id] = static_cast<int>(l);
  }
  std::map<int, const Item*> item_of;
  for (Item& it : items) {
    if (s.layering.no_layer.count(it.id) > 0) {
      it.layer = "?";
      it.no_layer = true;
    } else if (layer_of.count(it.id) > 0) {
      it.layer = std::to_string(layer_of[it.id] + 1);
    }
  }
  // Anchors: the boxes of everything resting on an object (directly or not) may hide its
  // centre.
  std::map<int, std::vector<int>> resting_on;
  for (const auto& [parent, child] : s.edges) resting_on[parent].push_back(child);
  std::map<int, PixelBox> box_of;
  for (const Item& it : items) box_of.emplace(it.id, it.box);
  for (Item& it : items) {
    std::set<int> above;
    std::vector<int> todo = resting_on[it.id];
    while (!todo.empty()) {
      const int v = todo.back();
      todo.pop_back();
      if (v == it.id || !above.insert(v).second) continue;
      for (int w : resting_on[v]) todo.push_back(w);
    }
    std::vector<PixelBox> covers;
    for (int v : above) covers.push_back(box_of.at(v));
    it.anchor = anchor_point(it.box, covers, clearance, circle);
  }
  s.items = std::move(items);
  std::set<int> seen;
  for (const Item& it : s.items) {
    if (!seen.insert(it.id).second) continue;  // an index given twice is one node
    item_of[it.id] = &it;
  }
  for (const auto& [id, it] : item_of) {
    s.tree.nodes.push_back({id, it->label, it->color, predicted, cycle_nodes.count(id) > 0});
  }
  for (const auto& [parent, child] : s.edges) {
    TreeEdge e;
    e.parent = parent;
    e.child = child;
    e.color = item_of.at(child)->color;
    e.on_cycle = on_cycle.count({parent, child}) > 0;
    e.upward = s.layering.upward.count({parent, child}) > 0;
    s.tree.edges.push_back(e);
  }
  s.tree.layers = s.layering.layers;
  s.tree.no_layer = s.layering.no_layer;
  return s;
}

// The boxes of a scene: solid with a dark outline, or dashed for predictions.
void draw_boxes(cv::Mat& img, const Scene& scene, bool predicted, const Style& st) {
  for (const Item& it : scene.items) {
    const cv::Rect r(it.box.x0, it.box.y0, it.box.x1 - it.box.x0 + 1, it.box.y1 - it.box.y0 + 1);
    if (predicted) {
      dashed_rect(img, r, it.color, st.box, st, true);
    } else {
      cv::rectangle(img, r, kOutline, halo(st.box), cv::LINE_8);
      cv::rectangle(img, r, it.color, st.box, cv::LINE_8);
    }
  }
}

// The arrows of a scene, child to parent. `obstacles` collects what they cover (heads, shafts,
// start dots) so that labels placed later avoid it.
void draw_arrows(cv::Mat& img, const Scene& scene, bool predicted, const Style& st,
                 std::vector<Obstacle>& obstacles) {
  std::map<int, const Item*> item_of;
  for (const Item& it : scene.items) item_of.emplace(it.id, &it);
  const std::set<std::pair<int, int>> edges(scene.edges.begin(), scene.edges.end());
  for (const auto& [parent, child] : scene.edges) {
    const Item& c = *item_of.at(child);
    const Item& p = *item_of.at(parent);
    cv::Point2d from = c.anchor;
    cv::Point2d to = p.anchor;
    if (std::hypot(to.x - from.x, to.y - from.y) < 45 * st.u) {
      to = arrow_target(c.box, p.box, 45 * st.u);
    }
    // Two objects resting on each other: the two arrows side by side, not on one line; predicted
    // arrows beside the ground truth's, which they often repeat.
    const double shift =
        (edges.count({child, parent}) > 0 ? 4 * st.u : 0) + (predicted ? 5 * st.u : 0);
    const double len = std::hypot(to.x - from.x, to.y - from.y);
    if (len > 0 && shift > 0) {
      const cv::Point2d n(-(to.y - from.y) / len, (to.x - from.x) / len);
      from += n * shift;
      to += n * shift;
    }
    draw_arrow(img, {from, to}, c.color, st.line, predicted, st);
    const int h = iround(14 * st.u);
    const double len2 = std::hypot(to.x - from.x, to.y - from.y);
    const cv::Point2d head_mid =
        len2 > 0 ? to - (to - from) * (std::min(7 * st.u, len2 / 2) / len2) : to;
    obstacles.push_back(
        {cv::Rect(to_point(head_mid) - cv::Point(h, h), cv::Size(2 * h, 2 * h)), 8});
    // The shaft, as small squares along it.
    const int q = std::max(2, iround(3 * st.u));
    for_each_dash(from, to, 2 * q, 0, [&](cv::Point2d a, cv::Point2d) {
      obstacles.push_back({cv::Rect(to_point(a) - cv::Point(q, q), cv::Size(2 * q, 2 * q)), 5});
    });
  }
  // The start of every arrow: a dot at the object's centre.
  std::set<int> starts;
  for (const auto& e : scene.edges) starts.insert(e.second);
  for (int id : starts) {
    if (predicted) break;  // the shifted arrows of predictions start beside the anchor
    const Item& c = *item_of.at(id);
    const int h = st.line + 3;
    obstacles.push_back(
        {cv::Rect(to_point(c.anchor) - cv::Point(h, h), cv::Size(2 * h, 2 * h)), 4});
    cv::circle(img, to_point(c.anchor), st.line + 2, kOutline, cv::FILLED, cv::LINE_AA);
    cv::circle(img, to_point(c.anchor), st.line + 1, c.color, cv::FILLED, cv::LINE_AA);
  }
}

struct Label {
  cv::Rect rect;
  const Item* item;
};

std::vector<Label> place_labels(const Scene& scene, bool predicted, cv::Size bounds,
                                const Style& st, std::vector<Obstacle>& obstacles) {
  std::vector<Label> labels;
  for (const Item& it : scene.items) {
    const TextBox t = measure(it.label, st.font, st.text);
    const cv::Size size(t.size.width + 2 * st.pad, t.size.height + t.baseline + 2 * st.pad);
    const int b = st.box;
    const PixelBox& x = it.box;
    // Ground-truth labels go after the pick-layer circle at the top-left corner, predictions'
    // at the bottom, so that the two rarely meet.
    const int after_circle = x.x0 + st.radius + st.px(2);
    const cv::Point above(after_circle, x.y0 - b / 2 - size.height);
    const cv::Point inside_top(after_circle, x.y0 + b);
    const cv::Point above_right(x.x1 + b / 2 - size.width, x.y0 - b / 2 - size.height);
    const cv::Point below(x.x0 - b / 2, x.y1 + b / 2 + 1);
    const cv::Point inside_bottom(x.x0 + b, x.y1 - b - size.height);
    const cv::Point below_right(x.x1 + b / 2 - size.width, x.y1 + b / 2 + 1);
    const cv::Point inside_bottom_right(x.x1 - b - size.width, x.y1 - b - size.height);
    const cv::Point inside_top_right(x.x1 - b - size.width, x.y0 + b);
    const cv::Point above_left(x.x0 - b / 2, x.y0 - b / 2 - size.height);
    const cv::Point middle_left(x.x0 + b, (x.y0 + x.y1 - size.height) / 2);
    std::vector<cv::Point> candidates =
        predicted ? std::vector<cv::Point>{below,
                                           inside_bottom,
                                           below_right,
                                           inside_bottom_right,
                                           above_left,
                                           above_right,
                                           inside_top_right,
                                           middle_left}
                  : std::vector<cv::Point>{above, inside_top,    above_right, inside_top_right,
                                           below, inside_bottom, below_right, middle_left};
    const cv::Rect r = place(size, candidates, bounds, obstacles);
    obstacles.push_back({r, 6});
    labels.push_back({r, &it});
  }
  return labels;
}

void draw_label(cv::Mat& img, const Label& l, bool predicted, const Style& st) {
  const TextBox t = measure(l.item->label, st.font, st.text);
  const cv::Point org(l.rect.x + st.pad, l.rect.y + st.pad + t.size.height);
  if (predicted) {
    cv::rectangle(img, l.rect, kWhite, cv::FILLED);
    dashed_rect(img, l.rect, l.item->color, std::max(2, st.px(2)), st, false);
    plain_text(img, l.item->label, org, st.font, kInk, st.text);
    return;
  }
  cv::rectangle(img, l.rect, l.item->color, cv::FILLED);
  cv::rectangle(img, l.rect, kOutline, 1);
  if (is_light(l.item->color)) {
    plain_text(img, l.item->label, org, st.font, kInk, st.text);
  } else {
    outlined_text(img, l.item->label, org, st.font, kWhite, st.text);
  }
}

cv::Point circle_centre(const PixelBox& b, cv::Size bounds, const Style& st) {
  return {std::clamp(b.x0, st.radius + 1, std::max(st.radius + 1, bounds.width - st.radius - 2)),
          std::clamp(b.y0, st.radius + 1, std::max(st.radius + 1, bounds.height - st.radius - 2))};
}

// --- the panel ----------------------------------------------------------------------------------

// A block of the panel, measured first and drawn once the panel's size is known.
struct Block {
  int height = 0;
  int width = 0;                                  // the least width it needs
  std::function<void(cv::Mat&, cv::Point)> draw;  // (panel, top-left)
};

Block text_block(const std::string& s, double scale, int thickness, const cv::Scalar& color,
                 int space_after) {
  const TextBox t = measure(s, scale, thickness);
  Block b;
  b.height = t.size.height + t.baseline + space_after;
  b.width = t.size.width;
  b.draw = [=](cv::Mat& img, cv::Point at) {
    plain_text(img, s, {at.x, at.y + t.size.height}, scale, color, thickness);
  };
  return b;
}

// Text wrapped to `width` pixels.
Block wrapped_block(const std::string& s, double scale, int thickness, const cv::Scalar& color,
                    int width, int space_after) {
  const std::vector<std::string> lines = wrap(s, scale, thickness, width);
  const TextBox t = measure("Hg", scale, thickness);
  const int line_height = t.size.height + t.baseline + iround(t.size.height * 0.45);
  Block b;
  b.height = line_height * static_cast<int>(lines.size()) + space_after;
  b.width = 0;
  for (const std::string& l : lines)
    b.width = std::max(b.width, measure(l, scale, thickness).size.width);
  b.draw = [=](cv::Mat& img, cv::Point at) {
    for (std::size_t k = 0; k < lines.size(); ++k) {
      plain_text(img, lines[k], {at.x, at.y + t.size.height + line_height * static_cast<int>(k)},
                 scale, color, thickness);
    }
  };
  return b;
}

Block tree_block(const Tree& tree, const Style& st, int min_width, int space_after) {
  auto lay = std::make_shared<TreeLayout>(layout_tree(tree, st, min_width));
  auto shared = std::make_shared<Tree>(tree);
  Block b;
  b.height = lay->height + space_after;
  b.width = lay->width;
  b.draw = [lay, shared, st](cv::Mat& img, cv::Point at) {
    if (!shared->nodes.empty()) draw_tree(img, *shared, *lay, at, st);
  };
  return b;
}

// One legend line: a sample drawn in a square of the line's height, then the text.
Block legend_line(const std::string& s, const Style& st,
                  std::function<void(cv::Mat&, cv::Rect)> sample) {
  const TextBox t = measure(s, st.font, st.text);
  const int h = std::max(t.size.height + t.baseline, 2 * st.radius) + st.px(4);
  const int sample_width = st.px(50);
  Block b;
  b.height = h + st.px(6);
  b.width = sample_width + st.px(10) + t.size.width;
  b.draw = [=](cv::Mat& img, cv::Point at) {
    sample(img, cv::Rect(at.x, at.y, sample_width, h));
    plain_text(img, s, {at.x + sample_width + st.px(10), at.y + h / 2 + t.size.height / 2}, st.font,
               kInk, st.text);
  };
  return b;
}

std::string class_label(const std::string& name) {
  return class_key(name);
}

}  // namespace

cv::Vec3b render_object_color(std::size_t rank) {
  return vec3b(kObjectColors[rank % kAnnotationColors]);
}

namespace {

// The image as 8-bit BGR, a copy to draw on.
cv::Mat bgr_copy(const cv::Mat& image) {
  cv::Mat canvas_image;
  if (image.channels() == 1) {
    cv::cvtColor(image, canvas_image, cv::COLOR_GRAY2BGR);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, canvas_image, cv::COLOR_BGRA2BGR);
  } else {
    canvas_image = image.clone();
  }
  if (canvas_image.depth() != CV_8U) canvas_image.convertTo(canvas_image, CV_8U);
  return canvas_image;
}

// The colour of each object (position in annotation.objects): in ascending <index> order.
std::vector<cv::Scalar> object_colors(const Annotation& annotation) {
  std::vector<std::size_t> by_index(annotation.objects.size());
  for (std::size_t k = 0; k < by_index.size(); ++k) by_index[k] = k;
  std::stable_sort(by_index.begin(), by_index.end(), [&](std::size_t a, std::size_t b) {
    return annotation.objects[a].index < annotation.objects[b].index;
  });
  std::vector<cv::Scalar> color_of(annotation.objects.size());
  for (std::size_t rank = 0; rank < by_index.size(); ++rank) {
    color_of[by_index[rank]] = scalar(render_object_color(rank));
  }
  return color_of;
}

// The ground truth's scene, warning of a cycle.
Scene ground_truth_scene(const Annotation& annotation, const std::vector<cv::Scalar>& color_of,
                         const Style& st, std::vector<std::string>& warnings) {
  std::vector<Item> gt_items;
  for (std::size_t k = 0; k < annotation.objects.size(); ++k) {
    const Object& o = annotation.objects[k];
    Item it;
    it.id = o.index;
    it.box = pixel_box(o.box);
    it.label = "#" + std::to_string(o.index) + " " + class_label(o.name);
    it.color = color_of[k];
    gt_items.push_back(it);
  }
  Scene gt = make_scene(annotation, std::move(gt_items), false, 16 * st.u, st.radius + 4);
  if (!gt.layering.cycle.empty()) {
    warnings.push_back(
        "the relations form a cycle (each rests on the next): " + format_cycle(gt.layering.cycle) +
        "; the objects on or under it have no pick layer (\"?\")");
  }
  return gt;
}

// The predictions' scene: the detections drawn, matched to the objects beforehand (`unmatched`
// counts those matching none); the matching's warnings, then a warning of a cycle.
Scene prediction_scene(const PredictionOverlay& predictions,
                       const std::vector<cv::Scalar>& color_of, const Style& st,
                       std::vector<std::string>& warnings, std::size_t& unmatched) {
  warnings.insert(warnings.end(), predictions.warnings.begin(), predictions.warnings.end());
  std::vector<Item> items;
  for (const DrawnDetection& d : predictions.drawn) {
    Item it;
    it.id = d.position;
    it.box = pixel_box(d.box);
    it.label =
        "d" + std::to_string(d.position) + " " + class_label(d.label) + " " + score_text(d.score);
    it.color = d.object >= 0 ? color_of[static_cast<std::size_t>(d.object)] : kUnmatched;
    if (d.object < 0) ++unmatched;
    items.push_back(it);
  }
  if (items.size() > kMaxRenderedObjects) {
    throw std::invalid_argument(std::to_string(items.size()) + " detections reach the score " +
                                score_text(predictions.score_threshold) +
                                ": a picture shows at most " + std::to_string(kMaxRenderedObjects) +
                                " (raise the threshold)");
  }
  Scene pred = make_scene(predictions.relations, std::move(items), true, 16 * st.u, 0);
  if (!pred.layering.cycle.empty()) {
    std::string cycle;
    for (int d : pred.layering.cycle) cycle += "d" + std::to_string(d) + " -> ";
    cycle += "d" + std::to_string(pred.layering.cycle.front());
    warnings.push_back("the predicted relations form a cycle (each rests on the next): " + cycle);
  }
  return pred;
}

// The image: boxes, then arrows, then labels and circles on top, predictions after the ground
// truth so that their dashes stay visible.
void draw_scenes(cv::Mat& canvas_image, const Scene& gt, const Scene* pred, const Style& st) {
  const cv::Size size = canvas_image.size();
  std::vector<Obstacle> obstacles;
  for (const Item& it : gt.items) {
    obstacles.push_back({cv::Rect(circle_centre(it.box, size, st) - cv::Point(st.radius, st.radius),
                                  cv::Size(2 * st.radius + 1, 2 * st.radius + 1)),
                         8});
  }
  draw_boxes(canvas_image, gt, false, st);
  if (pred) draw_boxes(canvas_image, *pred, true, st);
  for (const Item& it : gt.items) {  // under the arrows, which stay readable where they meet
    if (!it.layer.empty()) {
      layer_circle(canvas_image, circle_centre(it.box, size, st), it.layer, it.color, it.no_layer,
                   st);
    }
  }
  draw_arrows(canvas_image, gt, false, st, obstacles);
  if (pred) draw_arrows(canvas_image, *pred, true, st, obstacles);
  const std::vector<Label> gt_labels = place_labels(gt, false, size, st, obstacles);
  std::vector<Label> pred_labels;
  if (pred) pred_labels = place_labels(*pred, true, size, st, obstacles);
  for (const Label& l : gt_labels) draw_label(canvas_image, l, false, st);
  for (const Label& l : pred_labels) draw_label(canvas_image, l, true, st);
}

// The panel's legend: arrows, circles, boxes, and what of predictions and cycles is shown.
void add_legend(std::vector<Block>& blocks, const Scene& gt, const Scene* pred,
                std::size_t unmatched, const std::string& annotation_source, const Style& st) {
  const int gap = st.px(10);
  blocks.push_back(text_block("Legend", st.heading, st.text + 1, kInk, gap));
  blocks.push_back(
      legend_line("A -> B: A rests on B; pick A first", st, [st](cv::Mat& img, cv::Rect r) {
        const double y = r.y + r.height / 2.0;
        draw_arrow(img, {{r.x + 4.0, y}, {r.x + r.width - 4.0, y}}, kInk, st.line, false, st);
      }));
  blocks.push_back(
      legend_line("pick layer (1: free to pick now)", st, [st](cv::Mat& img, cv::Rect r) {
        layer_circle(img, {r.x + r.width / 2, r.y + r.height / 2}, "1", kInk, false, st);
      }));
  const cv::Scalar sample_color = scalar(render_object_color(0));
  std::string source = annotation_source;
  for (char& c : source) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  blocks.push_back(legend_line(source + ": #<index> class", st, [=](cv::Mat& img, cv::Rect r) {
    const cv::Rect box(r.x + 4, r.y + 3, r.width - 8, r.height - 6);
    cv::rectangle(img, box, kOutline, halo(st.box));
    cv::rectangle(img, box, sample_color, st.box);
  }));
  if (pred) {
    blocks.push_back(
        legend_line("prediction: d<position> class score", st, [=](cv::Mat& img, cv::Rect r) {
          dashed_rect(img, cv::Rect(r.x + 4, r.y + 3, r.width - 8, r.height - 6), sample_color,
                      st.box, st, true);
        }));
    if (unmatched > 0) {
      blocks.push_back(
          legend_line("prediction matching no object", st, [=](cv::Mat& img, cv::Rect r) {
            dashed_rect(img, cv::Rect(r.x + 4, r.y + 3, r.width - 8, r.height - 6), kUnmatched,
                        st.box, st, true);
          }));
    }
  }
  if (!gt.layering.cycle.empty() || (pred && !pred->layering.cycle.empty())) {
    blocks.push_back(legend_line("a cycle: no pick order", st, [st](cv::Mat& img, cv::Rect r) {
      const double y = r.y + r.height / 2.0;
      draw_arrow(img, {{r.x + 4.0, y}, {r.x + r.width - 4.0, y}}, kRed, st.line + 1, false, st);
    }));
  }
}

// The panel's blocks: the title with the counts, the trees, the legend and the notes (the
// warnings, then options.notes).
std::vector<Block> panel_blocks(const Annotation& annotation, const RenderOptions& options,
                                const PredictionOverlay* predictions, const Scene& gt,
                                const Scene* pred, std::size_t unmatched,
                                const std::vector<std::string>& warnings, const Style& st) {
  const int assumed = iround(400 * st.u);
  const int gap = st.px(10), section_gap = st.px(22);
  std::vector<Block> blocks;
  std::string title = options.title;
  const std::string counts =
      plural(annotation.objects.size(), "object", "objects") + ", " +
      (gt.layering.cycle.empty() ? plural(gt.layering.layers.size(), "pick layer", "pick layers")
                                 : std::string("no pick order (a cycle)"));
  title += title.empty() ? counts : ": " + counts;
  blocks.push_back(text_block(title, st.title, st.text + 1, kInk, section_gap));
  blocks.push_back(
      text_block(options.source + ": what rests on what", st.heading, st.text + 1, kInk, gap));
  if (gt.items.empty()) {
    blocks.push_back(text_block("no objects", st.font, st.text, kMuted, section_gap));
  } else {
    blocks.push_back(tree_block(gt.tree, st, assumed, section_gap));
  }
  if (pred) {
    const std::string heading = "Predicted: score >= " + score_text(predictions->score_threshold) +
                                " (" + std::to_string(pred->items.size()) + " of " +
                                plural(predictions->detections, "detection", "detections") + ")";
    blocks.push_back(text_block(heading, st.heading, st.text + 1, kInk, gap));
    if (pred->items.empty()) {
      blocks.push_back(
          text_block("no detection reaches the threshold", st.font, st.text, kMuted, section_gap));
    } else {
      blocks.push_back(tree_block(pred->tree, st, assumed, section_gap));
    }
  }
  add_legend(blocks, gt, pred, unmatched, options.source, st);
  std::vector<std::string> notes = warnings;
  notes.insert(notes.end(), options.notes.begin(), options.notes.end());
  if (!notes.empty()) blocks.back().height += gap;
  for (const std::string& n : notes) {
    blocks.push_back(wrapped_block(n, st.font, st.text, kRed, assumed, st.px(4)));
  }
  return blocks;
}

// The picture: the drawn image at the top left, the panel of `blocks` to its right.
void compose(Rendering& out, const cv::Mat& canvas_image, const std::vector<Block>& blocks,
             const Style& st) {
  const cv::Size size = canvas_image.size();
  const int assumed = iround(400 * st.u);
  int content_width = assumed, panel_height = 2 * st.margin;
  for (const Block& b : blocks) {
    content_width = std::max(content_width, b.width);
    panel_height += b.height;
  }
  const int panel_width = content_width + 2 * st.margin;
  const int height = std::max(size.height, panel_height);
  out.image = cv::Mat(height, size.width + panel_width, CV_8UC3, kPanel);
  out.image(cv::Rect(0, 0, size.width, height)).setTo(kBelowImage);
  canvas_image.copyTo(out.image(cv::Rect(0, 0, size.width, size.height)));
  out.image_area = cv::Rect(0, 0, size.width, size.height);
  out.panel_area = cv::Rect(size.width, 0, panel_width, height);
  cv::line(out.image, {size.width, 0}, {size.width, height - 1}, kRule, 1);
  cv::Mat panel = out.image(out.panel_area);
  int y = st.margin;
  for (const Block& b : blocks) {
    b.draw(panel, {st.margin, y});
    y += b.height;
  }
}

}  // namespace

Rendering render_annotation(const cv::Mat& image, const Annotation& annotation,
                            const RenderOptions& options, const PredictionOverlay* predictions) {
  if (image.empty()) throw std::invalid_argument("render_annotation: the image is empty");
  if (annotation.objects.size() > kMaxRenderedObjects) {
    throw std::invalid_argument(
        std::to_string(annotation.objects.size()) + " objects: a picture shows at most " +
        std::to_string(kMaxRenderedObjects) +
        " (more would be boxes, labels and arrows covering one another); vmrd stats, order and "
        "validate handle the image");
  }
  cv::Mat canvas_image = bgr_copy(image);
  const cv::Size size = canvas_image.size();
  const Style st(size);
  Rendering out;
  if (annotation.has_size && annotation.size.width > 0 &&
      (annotation.size.width != size.width || annotation.size.height != size.height)) {
    out.warnings.push_back("the annotation's <size> is " + std::to_string(annotation.size.width) +
                           "x" + std::to_string(annotation.size.height) + ", the image is " +
                           std::to_string(size.width) + "x" + std::to_string(size.height));
  }
  const std::vector<cv::Scalar> color_of = object_colors(annotation);
  const Scene gt = ground_truth_scene(annotation, color_of, st, out.warnings);
  std::optional<Scene> pred;
  std::size_t unmatched = 0;
  if (predictions != nullptr) {
    pred = prediction_scene(*predictions, color_of, st, out.warnings, unmatched);
  }
  const Scene* shown = pred ? &*pred : nullptr;
  draw_scenes(canvas_image, gt, shown, st);
  compose(out, canvas_image,
          panel_blocks(annotation, options, predictions, gt, shown, unmatched, out.warnings, st),
          st);
  return out;
}

}  // namespace vmrd

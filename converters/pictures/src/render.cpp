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

#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/pictures/palette.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {

namespace {

namespace fs = std::filesystem;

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

cv::Scalar scalar(cv::Vec3b c) {
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

bool is_light(const cv::Scalar& c) {
  return 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2] > 150;
}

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
int halo(int t) {
  return t + 2 * std::max(1, t / 2);
}

// --- text --------------------------------------------------------------------------------------

struct TextBox {
  cv::Size size;  // width, and height above the baseline
  int baseline = 0;
};

TextBox measure(const std::string& s, double scale, int thickness) {
  TextBox t;
  t.size = cv::getTextSize(s, kFont, scale, thickness, &t.baseline);
  return t;
}

// Text with a dark outline, so that it reads on any background.
void outlined_text(cv::Mat& img, const std::string& s, cv::Point org, double scale,
                   const cv::Scalar& color, int thickness, const cv::Scalar& outline = kOutline) {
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

// --- graphs and layers --------------------------------------------------------------------------

// A relation graph to lay out: nodes (with node ids, as Object::index) and support edges.
struct Layering {
  std::vector<std::vector<int>> layers;  // node ids, layer 1 first
  std::vector<int> cycle;                // a cycle (each rests on the next), or empty
  std::set<std::pair<int, int>> upward;  // (parent, child) edges left out to break cycles
  std::set<int> no_layer;                // nodes without a pick layer (on or under a cycle)
};

Layering layer_graph(const Annotation& graph) {
  Layering out;
  try {
    out.layers = pick_layers(graph);
    return out;
  } catch (const CycleError& e) {
    out.cycle = e.cycle();
  }
  // Longest-path layers once the DFS back edges are left out: the same layers as pick_layers
  // where it has an answer. The search keeps its own stack: a chain of 100,000 stacked objects
  // must not take one call frame each.
  std::set<int> nodes;
  for (const Object& o : graph.objects) nodes.insert(o.index);
  std::map<int, std::vector<int>> resting_on;  // node -> the nodes resting on it
  std::map<int, std::vector<int>> supports;    // node -> the nodes it rests on (one per edge)
  for (const auto& [parent, child] : support_edges(graph)) {
    resting_on[parent].push_back(child);
    supports[child].push_back(parent);
  }
  std::map<int, int> state, layer;
  std::vector<std::pair<int, std::size_t>> stack;  // node, next of its resting_on to visit
  for (int root : nodes) {
    if (state[root] != 0) continue;
    state[root] = 1;
    layer[root] = 0;
    stack.emplace_back(root, 0);
    while (!stack.empty()) {
      const int v = stack.back().first;
      const std::vector<int>& above = resting_on[v];
      if (stack.back().second < above.size()) {
        const int c = above[stack.back().second++];
        if (state[c] == 1) {
          out.upward.insert({v, c});
        } else if (state[c] == 0) {
          state[c] = 1;
          layer[c] = 0;
          stack.emplace_back(c, 0);
        } else {
          layer[v] = std::max(layer[v], layer[c] + 1);
        }
        continue;
      }
      state[v] = 2;
      stack.pop_back();
      if (!stack.empty()) {
        int& below = layer[stack.back().first];
        below = std::max(below, layer[v] + 1);
      }
    }
  }
  for (int v : nodes) {
    const auto l = static_cast<std::size_t>(layer[v]);
    if (out.layers.size() <= l) out.layers.resize(l + 1);
    out.layers[l].push_back(v);
  }
  // Peel what can be picked (a node goes once nothing is left resting on it); what remains has
  // no pick layer. Counting what is left above each node makes it one pass over the edges.
  std::map<int, std::size_t> left_above;
  std::vector<int> free;
  for (int v : nodes) {
    left_above[v] = resting_on[v].size();
    if (left_above[v] == 0) free.push_back(v);
  }
  std::set<int> left = nodes;
  while (!free.empty()) {
    const int v = free.back();
    free.pop_back();
    left.erase(v);
    for (int below : supports[v]) {
      if (--left_above[below] == 0) free.push_back(below);
    }
  }
  out.no_layer = left;
  return out;
}

std::set<std::pair<int, int>> cycle_edges(const std::vector<int>& cycle) {
  std::set<std::pair<int, int>> edges;  // (parent, child)
  for (std::size_t k = 0; k < cycle.size(); ++k) {
    edges.insert({cycle[(k + 1) % cycle.size()], cycle[k]});
  }
  return edges;
}

// --- the tree panel -----------------------------------------------------------------------------

struct TreeNode {
  int id = 0;  // node id (Object::index, or detection position)
  std::string text;
  cv::Scalar color;
  bool predicted = false;  // dashed border, white fill
  bool on_cycle = false;
};

struct TreeEdge {
  int parent = 0, child = 0;  // node ids: child rests on parent
  cv::Scalar color;
  bool on_cycle = false;
  bool upward = false;
};

struct Tree {
  std::vector<TreeNode> nodes;
  std::vector<TreeEdge> edges;
  std::vector<std::vector<int>> layers;  // node ids
  std::set<int> no_layer;                // node ids without a pick layer (a cycle)
};

struct Slot {
  int node = -1;  // index into Tree::nodes, or -1 for a placeholder of a long edge
  int width = 0;
  int x = 0;  // left, in section coordinates
};

// A laid-out tree: rows of slots and, per edge, the slots it passes through; objects with no
// relation at all at the end of the first row, or, when that would make it too wide, in rows of
// their own under the tree (`alone`).
struct TreeLayout {
  std::vector<std::vector<Slot>> rows;
  std::vector<std::vector<std::pair<int, int>>> paths;  // per edge: (row, slot) from child down
  std::vector<std::vector<Slot>> alone;
  int node_height = 0, row_gap = 0, label_column = 0, width = 0, height = 0;
  int caption_height = 0;  // of the line over `alone` (when there are rows above it)
  int row_y(int r) const { return r * (node_height + row_gap); }
  int alone_y(int k) const {
    const int top = rows.empty() ? 0 : row_y(static_cast<int>(rows.size())) + caption_height;
    return top + k * (node_height + row_gap / 3);
  }
};

TreeLayout layout_tree(const Tree& tree, const Style& st, int min_width) {
  TreeLayout lay;
  const TextBox probe = measure("Hg", st.font, st.text);
  lay.node_height = probe.size.height + probe.baseline + 2 * st.pad + st.px(2);
  lay.row_gap = st.px(34);
  lay.label_column = 2 * st.radius + st.px(12);
  const int gap = st.px(16), placeholder = st.px(14);

  std::map<int, int> node_of, row_of;
  for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
    node_of[tree.nodes[k].id] = static_cast<int>(k);
  }
  std::set<int> related;
  for (const TreeEdge& e : tree.edges) {
    related.insert(e.parent);
    related.insert(e.child);
  }
  auto node_width = [&](int n) {
    return measure(tree.nodes[n].text, st.font, st.text).size.width + 2 * st.pad + st.px(6);
  };
  std::vector<int> alone;  // node indices, in layer order
  for (std::size_t r = 0; r < tree.layers.size(); ++r) {
    for (int id : tree.layers[r]) {
      const int n = node_of.at(id);
      if (related.count(id) == 0) {
        alone.push_back(n);
        continue;
      }
      if (lay.rows.size() <= r) lay.rows.resize(r + 1);
      Slot s;
      s.node = n;
      s.width = node_width(n);
      lay.rows[r].push_back(s);
      row_of[id] = static_cast<int>(r);
    }
  }
  // Long edges get a placeholder in each layer they cross.
  auto slot_of = [&](int row, int node) {
    for (std::size_t k = 0; k < lay.rows[row].size(); ++k) {
      if (lay.rows[row][k].node == node) return static_cast<int>(k);
    }
    return -1;
  };
  lay.paths.resize(tree.edges.size());
  for (std::size_t e = 0; e < tree.edges.size(); ++e) {
    const TreeEdge& edge = tree.edges[e];
    if (edge.upward) continue;
    const int rc = row_of.at(edge.child), rp = row_of.at(edge.parent);
    lay.paths[e].push_back({rc, slot_of(rc, node_of.at(edge.child))});
    for (int r = rc + 1; r < rp; ++r) {
      Slot s;
      s.width = placeholder;
      lay.rows[r].push_back(s);
      lay.paths[e].push_back({r, static_cast<int>(lay.rows[r].size()) - 1});
    }
    lay.paths[e].push_back({rp, slot_of(rp, node_of.at(edge.parent))});
  }
  // The neighbours of each slot: the slots next to it on the paths of its edges.
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> neighbours;
  for (const auto& path : lay.paths) {
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      neighbours[path[k]].push_back(path[k + 1]);
      neighbours[path[k + 1]].push_back(path[k]);
    }
  }
  const int nrows = static_cast<int>(lay.rows.size());

  // Order each row by the barycentre of its neighbours in the row before (downward sweeps) and
  // after (upward sweeps); a slot with none keeps its place. Slots keep their index in rows[r]
  // as identity; order[r] lists them left to right.
  std::vector<std::vector<int>> order(lay.rows.size());
  for (std::size_t r = 0; r < lay.rows.size(); ++r) {
    for (std::size_t k = 0; k < lay.rows[r].size(); ++k) order[r].push_back(static_cast<int>(k));
  }
  std::vector<std::vector<double>> place(lay.rows.size());  // position of each slot in its row
  auto refresh = [&](int r) {
    place[r].assign(order[r].size(), 0);
    for (std::size_t p = 0; p < order[r].size(); ++p)
      place[r][order[r][p]] = static_cast<double>(p);
  };
  for (int r = 0; r < nrows; ++r) refresh(r);
  auto sweep = [&](int r, int other) {
    std::vector<std::pair<double, int>> keyed;
    for (std::size_t p = 0; p < order[r].size(); ++p) {
      const int id = order[r][p];
      double sum = 0;
      int count = 0;
      for (const auto& [nr, ns] : neighbours[{r, id}]) {
        if (nr != other) continue;
        sum += place[nr][ns];
        ++count;
      }
      keyed.push_back({count > 0 ? sum / count : static_cast<double>(p), id});
    }
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t p = 0; p < keyed.size(); ++p) order[r][p] = keyed[p].second;
    refresh(r);
  };
  for (int pass = 0; pass < 4; ++pass) {
    for (int r = 1; r < nrows; ++r) sweep(r, r - 1);
    for (int r = nrows - 2; r >= 0; --r) sweep(r, r + 1);
  }

  // Widths: the widest row, at least min_width.
  auto row_width = [&](const std::vector<Slot>& row) {
    int w = 0;
    for (const Slot& s : row) w += s.width;
    if (!row.empty()) w += gap * static_cast<int>(row.size() - 1);
    return w;
  };
  int content = std::max(0, min_width - lay.label_column);
  for (const auto& row : lay.rows) content = std::max(content, row_width(row));
  // Objects alone: at the end of the first row if it has room, else in rows of their own.
  int alone_width = 0;
  for (int n : alone) alone_width += node_width(n) + gap;
  if (!lay.rows.empty() && row_width(lay.rows[0]) + alone_width <= std::max(content, min_width)) {
    for (int n : alone) {
      Slot s;
      s.node = n;
      s.width = node_width(n);
      lay.rows[0].push_back(s);
      order[0].push_back(static_cast<int>(lay.rows[0].size()) - 1);
    }
    alone.clear();
    content = std::max(content, row_width(lay.rows[0]));
  }
  for (int n : alone) {
    Slot s;
    s.node = n;
    s.width = node_width(n);
    if (lay.alone.empty() ||
        row_width(lay.alone.back()) + gap + s.width > std::max(content, s.width)) {
      lay.alone.emplace_back();
    }
    lay.alone.back().push_back(s);
  }
  for (auto& row : lay.alone) {
    int x = lay.label_column;
    for (Slot& s : row) {
      s.x = x;
      x += s.width + gap;
    }
    content = std::max(content, row_width(row));
  }
  if (!lay.alone.empty() && !lay.rows.empty()) {
    lay.caption_height = probe.size.height + probe.baseline + st.px(10);
  }

  // x positions: rows start centred; then each slot moves towards the mean x of its neighbours,
  // keeping the order and the gaps, a few times down and up.
  const int left = lay.label_column, right = lay.label_column + content;
  for (int r = 0; r < nrows; ++r) {
    int x = left + (content - row_width(lay.rows[r])) / 2;
    for (int id : order[r]) {
      lay.rows[r][id].x = x;
      x += lay.rows[r][id].width + gap;
    }
  }
  auto centre = [&](int r, int id) { return lay.rows[r][id].x + lay.rows[r][id].width / 2.0; };
  auto align = [&](int r) {
    const std::size_t n = order[r].size();
    std::vector<double> want(n);
    for (std::size_t p = 0; p < n; ++p) {
      const int id = order[r][p];
      double sum = 0;
      int count = 0;
      for (const auto& [nr, ns] : neighbours[{r, id}]) {
        sum += centre(nr, ns);
        ++count;
      }
      want[p] = (count > 0 ? sum / count : centre(r, id)) - lay.rows[r][id].width / 2.0;
    }
    // Left to right without overlap, then back from the right edge.
    std::vector<int> x(n);
    int at = left;
    for (std::size_t p = 0; p < n; ++p) {
      x[p] = std::max(at, iround(want[p]));
      at = x[p] + lay.rows[r][order[r][p]].width + gap;
    }
    at = right;
    for (std::size_t p = n; p-- > 0;) {
      const int w = lay.rows[r][order[r][p]].width;
      x[p] = std::min(x[p], at - w);
      at = x[p] - gap;
    }
    for (std::size_t p = 0; p < n; ++p) lay.rows[r][order[r][p]].x = x[p];
  };
  for (int pass = 0; pass < 3; ++pass) {
    for (int r = 0; r < nrows; ++r) align(r);
    for (int r = nrows - 1; r >= 0; --r) align(r);
  }
  // Centre the whole.
  int lo = right, hi = left;
  for (const auto& row : lay.rows) {
    for (const Slot& s : row) {
      lo = std::min(lo, s.x);
      hi = std::max(hi, s.x + s.width);
    }
  }
  if (lo < hi) {
    const int shift = left + (content - (hi - lo)) / 2 - lo;
    for (auto& row : lay.rows) {
      for (Slot& s : row) s.x += shift;
    }
  }

  lay.width = lay.label_column + content;
  // Room for edges drawn upwards (against the layers, to break a cycle) on the right.
  const auto upward = std::count_if(tree.edges.begin(), tree.edges.end(),
                                    [](const TreeEdge& e) { return e.upward; });
  if (upward > 0) lay.width += st.px(12) * static_cast<int>(upward) + st.px(14);
  if (!lay.alone.empty()) {
    lay.height = lay.alone_y(static_cast<int>(lay.alone.size()) - 1) + lay.node_height;
  } else {
    lay.height = nrows == 0 ? 0 : lay.row_y(nrows - 1) + lay.node_height;
  }
  return lay;
}

void draw_node(cv::Mat& img, const TreeNode& n, cv::Rect r, const Style& st) {
  if (n.predicted) {
    cv::rectangle(img, r, kWhite, cv::FILLED);
    dashed_rect(img, r, n.color, st.px(2.5), st, false);
    plain_text(img, n.text, {r.x + st.pad + st.px(3), r.y + r.height - st.pad - st.px(5)}, st.font,
               kInk, st.text);
  } else {
    cv::rectangle(img, r, n.color, cv::FILLED);
    cv::rectangle(img, r, kOutline, 1);
    const cv::Point org(r.x + st.pad + st.px(3), r.y + r.height - st.pad - st.px(5));
    if (is_light(n.color)) {
      plain_text(img, n.text, org, st.font, kInk, st.text);
    } else {
      outlined_text(img, n.text, org, st.font, kWhite, st.text);
    }
  }
  if (n.on_cycle) cv::rectangle(img, r - cv::Point(2, 2) + cv::Size(4, 4), kRed, st.px(2.5));
}

// Draws a laid-out tree with its top-left at `origin` of `img`; `no_layer` nodes get "?".
void draw_tree(cv::Mat& img, const Tree& tree, const TreeLayout& lay, cv::Point origin,
               const Style& st) {
  auto rect_of = [&](int r, int s) {
    const Slot& slot = lay.rows[r][s];
    return cv::Rect(origin.x + slot.x, origin.y + lay.row_y(r), slot.width, lay.node_height);
  };
  // Row labels: the pick layer, "?" for a row of objects that have none (a cycle).
  for (std::size_t r = 0; r < lay.rows.size(); ++r) {
    const cv::Point c(origin.x + st.radius + 1,
                      origin.y + lay.row_y(static_cast<int>(r)) + lay.node_height / 2);
    const bool unknown = std::any_of(tree.layers[r].begin(), tree.layers[r].end(),
                                     [&](int id) { return tree.no_layer.count(id) > 0; });
    layer_circle(img, c, unknown ? "?" : std::to_string(r + 1), kInk, unknown, st);
  }
  // Ports: where each edge leaves its child (bottom) and enters its parent (top), spread along
  // the node's edge in the order of the other end's x.
  std::map<std::pair<int, int>, std::vector<std::pair<double, std::size_t>>> out_ports, in_ports;
  for (std::size_t e = 0; e < lay.paths.size(); ++e) {
    const auto& path = lay.paths[e];
    if (path.empty()) continue;
    const cv::Rect second = rect_of(path[1].first, path[1].second);
    const cv::Rect before_last = rect_of(path[path.size() - 2].first, path[path.size() - 2].second);
    out_ports[path.front()].push_back({second.x + second.width / 2.0, e});
    in_ports[path.back()].push_back({before_last.x + before_last.width / 2.0, e});
  }
  std::map<std::size_t, double> out_x, in_x;
  for (auto* ports : {&out_ports, &in_ports}) {
    for (auto& [slot, list] : *ports) {
      std::stable_sort(list.begin(), list.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      const cv::Rect r = rect_of(slot.first, slot.second);
      const double spread = std::min<double>(r.width * 0.6, st.px(18) * (list.size() - 1.0));
      for (std::size_t k = 0; k < list.size(); ++k) {
        const double x = r.x + r.width / 2.0 +
                         (list.size() > 1 ? spread * (k / (list.size() - 1.0) - 0.5) : 0.0);
        (ports == &out_ports ? out_x : in_x)[list[k].second] = x;
      }
    }
  }
  // Edges under the nodes; those on a cycle last, in red.
  for (int cycle_pass = 0; cycle_pass < 2; ++cycle_pass) {
    for (std::size_t e = 0; e < tree.edges.size(); ++e) {
      const TreeEdge& edge = tree.edges[e];
      if (edge.on_cycle != (cycle_pass == 1) || edge.upward) continue;
      const auto& path = lay.paths[e];
      std::vector<cv::Point2d> pts;
      const cv::Rect first = rect_of(path.front().first, path.front().second);
      pts.push_back({out_x[e], static_cast<double>(first.y + first.height)});
      for (std::size_t k = 1; k + 1 < path.size(); ++k) {
        const cv::Rect p = rect_of(path[k].first, path[k].second);
        pts.push_back({p.x + p.width / 2.0, static_cast<double>(p.y)});
        pts.push_back({p.x + p.width / 2.0, static_cast<double>(p.y + p.height)});
      }
      const cv::Rect last = rect_of(path.back().first, path.back().second);
      pts.push_back({in_x[e], static_cast<double>(last.y - 1)});
      const cv::Scalar color = edge.on_cycle ? kRed : edge.color;
      draw_arrow(img, pts, color, edge.on_cycle ? st.line + 1 : st.line,
                 tree.nodes.front().predicted, st);
    }
  }
  // Edges against the layers (they break a cycle): out of the child's right side, up, into the
  // parent's right side, beyond everything in between.
  std::map<int, std::pair<int, int>> where;  // node id -> (row, slot)
  for (std::size_t r = 0; r < lay.rows.size(); ++r) {
    for (std::size_t s = 0; s < lay.rows[r].size(); ++s) {
      if (lay.rows[r][s].node >= 0) {
        where[tree.nodes[lay.rows[r][s].node].id] = {static_cast<int>(r), static_cast<int>(s)};
      }
    }
  }
  int lane = 0;
  for (const TreeEdge& edge : tree.edges) {
    if (!edge.upward) continue;
    const auto [rc, sc] = where.at(edge.child);
    const auto [rp, sp] = where.at(edge.parent);
    int right = 0;
    for (int r = std::min(rc, rp); r <= std::max(rc, rp); ++r) {
      for (std::size_t s = 0; s < lay.rows[r].size(); ++s) {
        const cv::Rect b = rect_of(r, static_cast<int>(s));
        right = std::max(right, b.x + b.width);
      }
    }
    const double x = right + st.px(14) + st.px(12) * lane++;
    const cv::Rect c = rect_of(rc, sc), p = rect_of(rp, sp);
    const double yc = c.y + c.height / 2.0 + st.px(3), yp = p.y + p.height / 2.0 - st.px(3);
    draw_arrow(img,
               {{static_cast<double>(c.x + c.width), yc},
                {x, yc},
                {x, yp},
                {static_cast<double>(p.x + p.width + 1), yp}},
               edge.on_cycle ? kRed : edge.color, st.line + 1, tree.nodes.front().predicted, st);
  }
  for (std::size_t r = 0; r < lay.rows.size(); ++r) {
    for (std::size_t s = 0; s < lay.rows[r].size(); ++s) {
      const Slot& slot = lay.rows[r][s];
      if (slot.node >= 0) {
        draw_node(img, tree.nodes[slot.node], rect_of(static_cast<int>(r), static_cast<int>(s)),
                  st);
      }
    }
  }
  // Objects without relations, when they did not fit in the first row.
  if (lay.alone.empty()) return;
  if (lay.rows.empty()) {
    layer_circle(img, {origin.x + st.radius + 1, origin.y + lay.node_height / 2}, "1", kInk, false,
                 st);
  } else {
    const TextBox t = measure("Hg", st.font, st.text);
    plain_text(img, "no relation, free to pick now:",
               {origin.x + lay.label_column,
                origin.y + lay.alone_y(0) - lay.caption_height + t.size.height},
               st.font, kMuted, st.text);
  }
  for (std::size_t k = 0; k < lay.alone.size(); ++k) {
    for (const Slot& slot : lay.alone[k]) {
      draw_node(img, tree.nodes[slot.node],
                cv::Rect(origin.x + slot.x, origin.y + lay.alone_y(static_cast<int>(k)), slot.width,
                         lay.node_height),
                st);
    }
  }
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
  cv::Mat canvas_image;
  if (image.channels() == 1) {
    cv::cvtColor(image, canvas_image, cv::COLOR_GRAY2BGR);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, canvas_image, cv::COLOR_BGRA2BGR);
  } else {
    canvas_image = image.clone();
  }
  if (canvas_image.depth() != CV_8U) canvas_image.convertTo(canvas_image, CV_8U);
  const cv::Size size = canvas_image.size();
  const Style st(size);
  Rendering out;

  if (annotation.has_size && annotation.size.width > 0 &&
      (annotation.size.width != size.width || annotation.size.height != size.height)) {
    out.warnings.push_back("the annotation's <size> is " + std::to_string(annotation.size.width) +
                           "x" + std::to_string(annotation.size.height) + ", the image is " +
                           std::to_string(size.width) + "x" + std::to_string(size.height));
  }

  // Ground truth.
  // Colours follow the objects in ascending <index> order.
  std::vector<std::size_t> by_index(annotation.objects.size());
  for (std::size_t k = 0; k < by_index.size(); ++k) by_index[k] = k;
  std::stable_sort(by_index.begin(), by_index.end(), [&](std::size_t a, std::size_t b) {
    return annotation.objects[a].index < annotation.objects[b].index;
  });
  std::vector<cv::Scalar> color_of(annotation.objects.size());
  for (std::size_t rank = 0; rank < by_index.size(); ++rank) {
    color_of[by_index[rank]] = scalar(render_object_color(rank));
  }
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
  const Scene gt = make_scene(annotation, std::move(gt_items), false, 16 * st.u, st.radius + 4);
  if (!gt.layering.cycle.empty()) {
    out.warnings.push_back(
        "the relations form a cycle (each rests on the next): " + format_cycle(gt.layering.cycle) +
        "; the objects on or under it have no pick layer (\"?\")");
  }

  // Predictions: the detections drawn, matched to the objects beforehand.
  std::optional<Scene> pred;
  std::size_t unmatched = 0;
  if (predictions != nullptr) {
    out.warnings.insert(out.warnings.end(), predictions->warnings.begin(),
                        predictions->warnings.end());
    std::vector<Item> items;
    for (const DrawnDetection& d : predictions->drawn) {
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
                                  score_text(predictions->score_threshold) +
                                  ": a picture shows at most " +
                                  std::to_string(kMaxRenderedObjects) + " (raise the threshold)");
    }
    pred = make_scene(predictions->relations, std::move(items), true, 16 * st.u, 0);
    if (!pred->layering.cycle.empty()) {
      std::string cycle;
      for (int d : pred->layering.cycle) cycle += "d" + std::to_string(d) + " -> ";
      cycle += "d" + std::to_string(pred->layering.cycle.front());
      out.warnings.push_back("the predicted relations form a cycle (each rests on the next): " +
                             cycle);
    }
  }

  // The image: boxes, then arrows, then labels and circles on top, predictions after the ground
  // truth so that their dashes stay visible.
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

  // The panel.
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
      text_block("Ground truth: what rests on what", st.heading, st.text + 1, kInk, gap));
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
  // The legend.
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
  blocks.push_back(legend_line("ground truth: #<index> class", st, [=](cv::Mat& img, cv::Rect r) {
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
  std::vector<std::string> notes = out.warnings;
  notes.insert(notes.end(), options.notes.begin(), options.notes.end());
  if (!notes.empty()) blocks.back().height += gap;
  for (const std::string& n : notes) {
    blocks.push_back(wrapped_block(n, st.font, st.text, kRed, assumed, st.px(4)));
  }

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
  return out;
}

}  // namespace vmrd

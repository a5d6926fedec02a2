#include "tree_layout.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>

#include "vmrd/error.hpp"
#include "vmrd/relation_graph.hpp"

namespace vmrd::pictures_internal {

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

namespace {

// One layout_tree call: its inputs, what the steps share, and the steps in the order they run.
struct TreeLayouter {
  const Tree& tree;
  const Style& st;
  int min_width = 0;
  TreeLayout lay;
  TextBox probe;
  int gap = 0, placeholder = 0;
  std::map<int, int> node_of, row_of;
  std::vector<int> alone;  // node indices, in layer order
  // The neighbours of each slot: the slots next to it on the paths of its edges.
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> neighbours;
  int nrows = 0;
  // Slots keep their index in rows[r] as identity; order[r] lists them left to right.
  std::vector<std::vector<int>> order;
  std::vector<std::vector<double>> place;  // position of each slot in its row
  int content = 0;                         // the width of the rows, without the label column
  int left = 0, right = 0;

  TreeLayouter(const Tree& t, const Style& s, int w) : tree(t), st(s), min_width(w) {
    probe = measure("Hg", st.font, st.text);
    lay.node_height = probe.size.height + probe.baseline + 2 * st.pad + st.px(2);
    lay.row_gap = st.px(34);
    lay.label_column = 2 * st.radius + st.px(12);
    gap = st.px(16);
    placeholder = st.px(14);
  }

  int node_width(int n) const {
    return measure(tree.nodes[n].text, st.font, st.text).size.width + 2 * st.pad + st.px(6);
  }
  int row_width(const std::vector<Slot>& row) const {
    int w = 0;
    for (const Slot& s : row) w += s.width;
    if (!row.empty()) w += gap * static_cast<int>(row.size() - 1);
    return w;
  }
  Slot node_slot(int n) const {
    Slot s;
    s.node = n;
    s.width = node_width(n);
    return s;
  }

  // Related nodes into the row of their layer; the others (`alone`) aside.
  void fill_rows() {
    for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
      node_of[tree.nodes[k].id] = static_cast<int>(k);
    }
    std::set<int> related;
    for (const TreeEdge& e : tree.edges) {
      related.insert(e.parent);
      related.insert(e.child);
    }
    for (std::size_t r = 0; r < tree.layers.size(); ++r) {
      for (int id : tree.layers[r]) {
        const int n = node_of.at(id);
        if (related.count(id) == 0) {
          alone.push_back(n);
          continue;
        }
        if (lay.rows.size() <= r) lay.rows.resize(r + 1);
        lay.rows[r].push_back(node_slot(n));
        row_of[id] = static_cast<int>(r);
      }
    }
  }

  int slot_of(int row, int node) const {
    for (std::size_t k = 0; k < lay.rows[row].size(); ++k) {
      if (lay.rows[row][k].node == node) return static_cast<int>(k);
    }
    return -1;
  }

  // The edges' paths: long edges get a placeholder in each layer they cross; then the
  // neighbours of each slot along them.
  void route_edges() {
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
    for (const auto& path : lay.paths) {
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        neighbours[path[k]].push_back(path[k + 1]);
        neighbours[path[k + 1]].push_back(path[k]);
      }
    }
    nrows = static_cast<int>(lay.rows.size());
  }

  void refresh(int r) {
    place[r].assign(order[r].size(), 0);
    for (std::size_t p = 0; p < order[r].size(); ++p)
      place[r][order[r][p]] = static_cast<double>(p);
  }
  // Orders row r by the barycentre of its neighbours in row `other`.
  void sweep(int r, int other) {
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
  }
  // Orders each row by the barycentre of its neighbours in the row before (downward sweeps)
  // and after (upward sweeps); a slot with none keeps its place.
  void order_rows() {
    order.resize(lay.rows.size());
    for (std::size_t r = 0; r < lay.rows.size(); ++r) {
      for (std::size_t k = 0; k < lay.rows[r].size(); ++k) order[r].push_back(static_cast<int>(k));
    }
    place.resize(lay.rows.size());
    for (int r = 0; r < nrows; ++r) refresh(r);
    for (int pass = 0; pass < 4; ++pass) {
      for (int r = 1; r < nrows; ++r) sweep(r, r - 1);
      for (int r = nrows - 2; r >= 0; --r) sweep(r, r + 1);
    }
  }

  // The width (the widest row, at least min_width), and the objects alone: at the end of the
  // first row if it has room, else in rows of their own.
  void place_alone() {
    content = std::max(0, min_width - lay.label_column);
    for (const auto& row : lay.rows) content = std::max(content, row_width(row));
    int alone_width = 0;
    for (int n : alone) alone_width += node_width(n) + gap;
    if (!lay.rows.empty() && row_width(lay.rows[0]) + alone_width <= std::max(content, min_width)) {
      for (int n : alone) {
        lay.rows[0].push_back(node_slot(n));
        order[0].push_back(static_cast<int>(lay.rows[0].size()) - 1);
      }
      alone.clear();
      content = std::max(content, row_width(lay.rows[0]));
    }
    for (int n : alone) {
      const Slot s = node_slot(n);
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
  }

  double centre(int r, int id) const { return lay.rows[r][id].x + lay.rows[r][id].width / 2.0; }
  // Moves the slots of row r towards the mean x of their neighbours, keeping order and gaps.
  void align(int r) {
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
  }
  // x positions: rows start centred; then each slot moves towards the mean x of its
  // neighbours, a few times down and up; then the whole is centred.
  void place_x() {
    left = lay.label_column;
    right = lay.label_column + content;
    for (int r = 0; r < nrows; ++r) {
      int x = left + (content - row_width(lay.rows[r])) / 2;
      for (int id : order[r]) {
        lay.rows[r][id].x = x;
        x += lay.rows[r][id].width + gap;
      }
    }
    for (int pass = 0; pass < 3; ++pass) {
      for (int r = 0; r < nrows; ++r) align(r);
      for (int r = nrows - 1; r >= 0; --r) align(r);
    }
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
  }

  // The size, with room on the right for edges drawn upwards (against the layers, to break a
  // cycle).
  void measure_size() {
    lay.width = lay.label_column + content;
    const auto upward = std::count_if(tree.edges.begin(), tree.edges.end(),
                                      [](const TreeEdge& e) { return e.upward; });
    if (upward > 0) lay.width += st.px(12) * static_cast<int>(upward) + st.px(14);
    if (!lay.alone.empty()) {
      lay.height = lay.alone_y(static_cast<int>(lay.alone.size()) - 1) + lay.node_height;
    } else {
      lay.height = nrows == 0 ? 0 : lay.row_y(nrows - 1) + lay.node_height;
    }
  }
};

}  // namespace

TreeLayout layout_tree(const Tree& tree, const Style& st, int min_width) {
  TreeLayouter l(tree, st, min_width);
  l.fill_rows();
  l.route_edges();
  l.order_rows();
  l.place_alone();
  l.place_x();
  l.measure_size();
  return std::move(l.lay);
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

namespace {

// Where a slot of a laid-out tree is drawn: rows[r][s] with the tree's top-left at `origin`.
cv::Rect slot_rect(const TreeLayout& lay, cv::Point origin, int r, int s) {
  const Slot& slot = lay.rows[r][s];
  return cv::Rect(origin.x + slot.x, origin.y + lay.row_y(r), slot.width, lay.node_height);
}

// Row labels: the pick layer, "?" for a row of objects that have none (a cycle).
void draw_row_labels(cv::Mat& img, const Tree& tree, const TreeLayout& lay, cv::Point origin,
                     const Style& st) {
  for (std::size_t r = 0; r < lay.rows.size(); ++r) {
    const cv::Point c(origin.x + st.radius + 1,
                      origin.y + lay.row_y(static_cast<int>(r)) + lay.node_height / 2);
    const bool unknown = std::any_of(tree.layers[r].begin(), tree.layers[r].end(),
                                     [&](int id) { return tree.no_layer.count(id) > 0; });
    layer_circle(img, c, unknown ? "?" : std::to_string(r + 1), kInk, unknown, st);
  }
}

// Ports: where each edge leaves its child (bottom, `out_x`) and enters its parent (top, `in_x`),
// spread along the node's edge in the order of the other end's x.
void port_xs(const TreeLayout& lay, cv::Point origin, const Style& st,
             std::map<std::size_t, double>& out_x, std::map<std::size_t, double>& in_x) {
  auto rect_of = [&](int r, int s) { return slot_rect(lay, origin, r, s); };
  std::map<std::pair<int, int>, std::vector<std::pair<double, std::size_t>>> out_ports, in_ports;
  for (std::size_t e = 0; e < lay.paths.size(); ++e) {
    const auto& path = lay.paths[e];
    if (path.empty()) continue;
    const cv::Rect second = rect_of(path[1].first, path[1].second);
    const cv::Rect before_last = rect_of(path[path.size() - 2].first, path[path.size() - 2].second);
    out_ports[path.front()].push_back({second.x + second.width / 2.0, e});
    in_ports[path.back()].push_back({before_last.x + before_last.width / 2.0, e});
  }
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
}

// Edges along the layers, under the nodes; those on a cycle last, in red.
void draw_down_edges(cv::Mat& img, const Tree& tree, const TreeLayout& lay, cv::Point origin,
                     const Style& st) {
  auto rect_of = [&](int r, int s) { return slot_rect(lay, origin, r, s); };
  std::map<std::size_t, double> out_x, in_x;
  port_xs(lay, origin, st, out_x, in_x);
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
}

// Edges against the layers (they break a cycle): out of the child's right side, up, into the
// parent's right side, beyond everything in between.
void draw_upward_edges(cv::Mat& img, const Tree& tree, const TreeLayout& lay, cv::Point origin,
                       const Style& st) {
  auto rect_of = [&](int r, int s) { return slot_rect(lay, origin, r, s); };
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
}

// Objects without relations, when they did not fit in the first row: under a caption, or,
// when there are no rows, as layer 1.
void draw_alone(cv::Mat& img, const Tree& tree, const TreeLayout& lay, cv::Point origin,
                const Style& st) {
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

}  // namespace

// Draws a laid-out tree with its top-left at `origin` of `img`; `no_layer` nodes get "?".
void draw_tree(cv::Mat& img, const Tree& tree, const TreeLayout& lay, cv::Point origin,
               const Style& st) {
  draw_row_labels(img, tree, lay, origin, st);
  draw_down_edges(img, tree, lay, origin, st);
  draw_upward_edges(img, tree, lay, origin, st);
  for (std::size_t r = 0; r < lay.rows.size(); ++r) {
    for (std::size_t s = 0; s < lay.rows[r].size(); ++s) {
      const Slot& slot = lay.rows[r][s];
      if (slot.node >= 0) {
        draw_node(img, tree.nodes[slot.node],
                  slot_rect(lay, origin, static_cast<int>(r), static_cast<int>(s)), st);
      }
    }
  }
  if (!lay.alone.empty()) draw_alone(img, tree, lay, origin, st);
}

}  // namespace vmrd::pictures_internal

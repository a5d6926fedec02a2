// Private to vmrd::pictures: the relation tree of the panel. A relation graph is cut into pick
// layers (layer_graph: layer 1 at the top, a cycle broken by leaving edges out), laid out
// (layout_tree: long edges routed through placeholder slots of the layers they cross, nodes
// ordered by barycentre sweeps so that edges cross little) and drawn (draw_tree).
#pragma once

#include <opencv2/core.hpp>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "drawing.hpp"
#include "vmrd/types.hpp"

namespace vmrd::pictures_internal {

// --- graphs and layers --------------------------------------------------------------------------

// A relation graph to lay out: nodes (with node ids, as Object::index) and support edges.
struct Layering {
  std::vector<std::vector<int>> layers;  // node ids, layer 1 first
  std::vector<int> cycle;                // a cycle (each rests on the next), or empty
  std::set<std::pair<int, int>> upward;  // (parent, child) edges left out to break cycles
  std::set<int> no_layer;                // nodes without a pick layer (on or under a cycle)
};

Layering layer_graph(const Annotation& graph);

std::set<std::pair<int, int>> cycle_edges(const std::vector<int>& cycle);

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

TreeLayout layout_tree(const Tree& tree, const Style& st, int min_width);

void draw_node(cv::Mat& img, const TreeNode& n, cv::Rect r, const Style& st);

// Draws a laid-out tree with its top-left at `origin` of `img`; `no_layer` nodes get "?".
void draw_tree(cv::Mat& img, const Tree& tree, const TreeLayout& lay, cv::Point origin,
               const Style& st);

}  // namespace vmrd::pictures_internal

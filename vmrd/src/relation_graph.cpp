#include "vmrd/relation_graph.hpp"

#include <algorithm>
#include <functional>

#include "vmrd/parallel.hpp"

namespace vmrd {

namespace {

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Distinct node indices in file order, and for each the support edges as adjacency over those
// distinct nodes (node -> nodes resting on it).
struct Nodes {
  std::vector<int> index;                    // distinct node indices, file order
  std::vector<std::vector<std::size_t>> on;  // on[p] = nodes resting on p (its children)

  std::optional<std::size_t> find(int idx) const {
    for (std::size_t k = 0; k < index.size(); ++k) {
      if (index[k] == idx) return k;
    }
    return std::nullopt;
  }
};

Nodes build_nodes(const Annotation& ann) {
  Nodes nodes;
  for (const Object& o : ann.objects) {
    if (!contains(nodes.index, o.index)) nodes.index.push_back(o.index);
  }
  nodes.on.resize(nodes.index.size());
  for (auto [parent, child] : support_edges(ann)) {
    nodes.on[*nodes.find(parent)].push_back(*nodes.find(child));
  }
  return nodes;
}

}  // namespace

const char* to_string(Relation r) {
  switch (r) {
    case Relation::parent:
      return "parent";
    case Relation::child:
      return "child";
    case Relation::none:
      return "none";
  }
  return "none";
}

const Object* Annotation::find(int idx) const {
  for (const Object& o : objects) {
    if (o.index == idx) return &o;
  }
  return nullptr;
}

Object* Annotation::find(int idx) {
  for (Object& o : objects) {
    if (o.index == idx) return &o;
  }
  return nullptr;
}

RelationGraph build_relation_graph(const Annotation& ann) {
  RelationGraph g;
  const std::size_t n = ann.objects.size();
  g.indices.reserve(n);
  for (const Object& o : ann.objects) g.indices.push_back(o.index);
  g.labels.assign(n * n, Relation::none);
  for (std::size_t i = 0; i < n; ++i) {
    const Object& a = ann.objects[i];
    if (a.children.empty() && a.parents.empty()) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const int b = g.indices[j];
      if (contains(a.children, b)) {
        g.labels[i * n + j] = Relation::parent;
      } else if (contains(a.parents, b)) {
        g.labels[i * n + j] = Relation::child;
      }
    }
  }
  return g;
}

std::vector<RelationGraph> build_relation_graphs(const std::vector<Annotation>& annotations,
                                                 unsigned threads) {
  std::vector<RelationGraph> graphs(annotations.size());
  parallel_for(annotations.size(), threads,
               [&](std::size_t k) { graphs[k] = build_relation_graph(annotations[k]); });
  return graphs;
}

std::vector<std::pair<int, int>> support_edges(const Annotation& ann) {
  std::vector<std::pair<int, int>> edges;
  auto exists = [&](int idx) { return ann.find(idx) != nullptr; };
  for (const Object& o : ann.objects) {
    for (int c : o.children) {
      if (c != o.index && exists(c)) edges.emplace_back(o.index, c);
    }
    for (int p : o.parents) {
      if (p != o.index && exists(p)) edges.emplace_back(p, o.index);
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<int> find_cycle(const Annotation& ann) {
  const Nodes nodes = build_nodes(ann);
  const std::size_t n = nodes.index.size();
  // Depth-first search along "rests on" (child -> parent) edges.
  std::vector<std::vector<std::size_t>> rests_on(n);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t c : nodes.on[p]) rests_on[c].push_back(p);
  }
  std::vector<int> state(n, 0);  // 0 unvisited, 1 on the stack, 2 done
  std::vector<std::size_t> stack;
  std::vector<int> cycle;
  std::function<bool(std::size_t)> visit = [&](std::size_t v) {
    state[v] = 1;
    stack.push_back(v);
    for (std::size_t w : rests_on[v]) {
      if (state[w] == 1) {
        auto start = std::find(stack.begin(), stack.end(), w);
        for (auto it = start; it != stack.end(); ++it) cycle.push_back(nodes.index[*it]);
        return true;
      }
      if (state[w] == 0 && visit(w)) return true;
    }
    stack.pop_back();
    state[v] = 2;
    return false;
  };
  // Start from the smallest index so the result is stable.
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return nodes.index[a] < nodes.index[b]; });
  for (std::size_t v : order) {
    if (state[v] == 0 && visit(v)) break;
  }
  if (!cycle.empty()) {
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  }
  return cycle;
}

std::string format_cycle(const std::vector<int>& cycle) {
  std::string s;
  for (int idx : cycle) {
    s += std::to_string(idx);
    s += " -> ";
  }
  if (!cycle.empty()) s += std::to_string(cycle.front());
  return s;
}

CycleError::CycleError(std::vector<int> cycle)
    : std::runtime_error("the relations form a cycle (each rests on the next): " +
                         format_cycle(cycle)),
      cycle_(std::move(cycle)) {}

std::vector<std::vector<int>> pick_layers(const Annotation& ann) {
  const Nodes nodes = build_nodes(ann);
  const std::size_t n = nodes.index.size();
  std::vector<std::size_t> remaining_children(n);
  std::vector<std::vector<std::size_t>> rests_on(n);
  for (std::size_t p = 0; p < n; ++p) {
    remaining_children[p] = nodes.on[p].size();
    for (std::size_t c : nodes.on[p]) rests_on[c].push_back(p);
  }
  std::vector<std::vector<int>> layers;
  std::vector<std::size_t> current;
  for (std::size_t k = 0; k < n; ++k) {
    if (remaining_children[k] == 0) current.push_back(k);
  }
  std::size_t placed = 0;
  while (!current.empty()) {
    std::vector<int> layer;
    std::vector<std::size_t> next;
    for (std::size_t v : current) {
      layer.push_back(nodes.index[v]);
      for (std::size_t p : rests_on[v]) {
        if (--remaining_children[p] == 0) next.push_back(p);
      }
    }
    placed += current.size();
    std::sort(layer.begin(), layer.end());
    layers.push_back(std::move(layer));
    current = std::move(next);
  }
  if (placed != n) throw CycleError(find_cycle(ann));
  return layers;
}

std::vector<int> pick_sequence(const Annotation& ann, std::optional<int> target) {
  const std::vector<std::vector<int>> layers = pick_layers(ann);
  std::vector<int> sequence;
  if (!target) {
    for (const auto& layer : layers) sequence.insert(sequence.end(), layer.begin(), layer.end());
    return sequence;
  }
  const Nodes nodes = build_nodes(ann);
  const std::optional<std::size_t> t = nodes.find(*target);
  if (!t) throw std::invalid_argument("no object has index " + std::to_string(*target));
  // Everything resting on the target, directly or not.
  std::vector<bool> needed(nodes.index.size(), false);
  std::vector<std::size_t> todo = {*t};
  needed[*t] = true;
  while (!todo.empty()) {
    std::size_t v = todo.back();
    todo.pop_back();
    for (std::size_t c : nodes.on[v]) {
      if (!needed[c]) {
        needed[c] = true;
        todo.push_back(c);
      }
    }
  }
  for (const auto& layer : layers) {
    for (int idx : layer) {
      if (idx != *target && needed[*nodes.find(idx)]) sequence.push_back(idx);
    }
  }
  sequence.push_back(*target);
  return sequence;
}

}  // namespace vmrd

#include "vmrn/metrics/pick.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>

#include "vmrn/metrics/metrics.hpp"

namespace vmrn {

namespace {

// Whether `from` rests, directly or not, on `to` through the supports of `parents` (positions).
bool reaches(const std::vector<std::vector<std::size_t>>& parents, std::size_t from,
             std::size_t to) {
  std::vector<char> seen(parents.size(), 0);
  std::vector<std::size_t> stack{from};
  seen[from] = 1;
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    if (k == to) return true;
    for (std::size_t p : parents[k]) {
      if (!seen[p]) {
        seen[p] = 1;
        stack.push_back(p);
      }
    }
  }
  return false;
}

}  // namespace

PredictedScene predicted_scene(const ImagePredictions& image, double score_threshold) {
  PredictedScene scene;
  scene.annotation.filename = image.id + ".jpg";
  for (std::size_t k = 0; k < image.detections.size(); ++k) {
    const Detection& d = image.detections[k];
    if (!(d.score >= score_threshold)) continue;
    vmrd::Object o;
    o.name = d.label;
    o.index = static_cast<int>(scene.detections.size()) + 1;
    o.box = d.box;
    scene.annotation.objects.push_back(std::move(o));
    scene.detections.push_back(static_cast<int>(k));
    scene.scores.push_back(d.score);
  }
  const std::size_t n = scene.detections.size();
  struct Candidate {
    std::size_t child, parent;
    double confidence;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::optional<RelationScores> s =
          predicted_pair_scores(image.relations, scene.detections[i], scene.detections[j]);
      if (!s) continue;
      // The label as the evaluator takes it: the largest, parent then child then none on ties.
      if ((*s)[0] >= (*s)[1] && (*s)[0] >= (*s)[2]) {
        candidates.push_back({j, i, (*s)[0]});  // i is j's parent: j rests on i
      } else if ((*s)[1] > (*s)[0] && (*s)[1] >= (*s)[2]) {
        candidates.push_back({i, j, (*s)[1]});
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     if (a.confidence != b.confidence) return a.confidence > b.confidence;
                     if (a.child != b.child) return a.child < b.child;
                     return a.parent < b.parent;
                   });
  std::vector<std::vector<std::size_t>> parents(n);
  for (const Candidate& c : candidates) {
    // child -> parent closes a cycle when the parent already rests on the child.
    const bool cycle = reaches(parents, c.parent, c.child);
    if (!cycle) {
      parents[c.child].push_back(c.parent);
      scene.annotation.objects[c.child].parents.push_back(static_cast<int>(c.parent) + 1);
      scene.annotation.objects[c.parent].children.push_back(static_cast<int>(c.child) + 1);
    }
    scene.supports.push_back(
        {static_cast<int>(c.child) + 1, static_cast<int>(c.parent) + 1, c.confidence, !cycle});
  }
  for (vmrd::Object& o : scene.annotation.objects) {
    std::sort(o.parents.begin(), o.parents.end());
    std::sort(o.children.begin(), o.children.end());
  }
  return scene;
}

}  // namespace vmrn

// From a model's predictions of one image to what a robot does with them (`vmrn pick`, the
// pictures of `vmrn predict --pictures`): the detections kept as objects, the relation tree among
// them, acyclic, and so the pick order (vmrd::pick_layers, vmrd::pick_sequence).
//
// The tree: each unordered pair of kept detections takes the label of its averaged scores
// (predicted_pair_scores: parent, child or none, as the evaluator labels it), and each support so
// predicted ("A rests on B") has the probability of that label as its confidence. The supports
// are added most confident first, and one that would close a cycle with those already added
// (B rests, directly or not, on A) is left out: a pick order exists whatever the network says,
// and a relation left out is always the least confident of its cycle.
#pragma once

#include <cstddef>
#include <vector>

#include "vmrd/types.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace vmrn {

// A support predicted among the kept detections: `child` rests on `parent` (their <index> values
// in PredictedScene::annotation).
struct PredictedSupport {
  int child = 0, parent = 0;
  double confidence = 0;  // the probability of the pair's label
  bool kept = true;       // false: it would have closed a cycle with more confident ones
  bool operator==(const PredictedSupport&) const = default;
};

struct PredictedScene {
  // The detections of score >= the threshold as objects, in the order of the image's detections
  // (best first as vmrn predict writes them): <index> 1, 2, ..., name the label, the box; their
  // <father> and <children> lists hold the kept supports. filename is the id plus ".jpg"; the
  // size is left 0 (the caller knows the picture's).
  vmrd::Annotation annotation;
  std::vector<int> detections;  // of object k (position), its position in the image's detections
  std::vector<double> scores;   // of object k, its detection's score
  // Every support predicted among the objects, most confident first (ties: the pair of smaller
  // child, then parent, first), the kept and the left out.
  std::vector<PredictedSupport> supports;
};

// Time: the pairs of kept detections, plus a search of the tree for each support (n^2 (n + s) at
// most for n objects and s supports; the predictor keeps at most 100 detections an image).
PredictedScene predicted_scene(const ImagePredictions& image, double score_threshold);

}  // namespace vmrn

// Random predictions for the annotations of a dataset, as a model might give them: jittered,
// missed, spurious and mislabelled detections; relations as labels and as scores, in either
// direction, some pairs given twice and some left out; and gt_relations for Rel.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "vmrd/types.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace vmrd::testing {

struct RandomPredictionOptions {
  double detect = 0.85;    // chance that a ground-truth object is detected
  double mislabel = 0.05;  // chance that a detection gets another class
  double spurious = 0.3;   // expected spurious detections per image
  double jitter = 0.08;    // box jitter, as a fraction of the box's size
  double right = 0.8;      // chance that a pair's relation is predicted right
  double omit = 0.1;       // chance that a pair has no entry
  double twice = 0.1;      // chance that a pair gets a second entry (the other direction)
  bool gt_relations = true;
  bool decimals = true;  // scores and boxes with many digits, not only round values
};

// `classes` is the class list the labels come from (annotations' names are used for the
// detections that are right).
vmrn::ImagePredictions random_image_predictions(std::mt19937_64& rng, const std::string& id,
                                                const Annotation& annotation,
                                                const std::vector<std::string>& classes,
                                                const RandomPredictionOptions& options = {});

vmrn::Predictions random_predictions(const std::vector<std::string>& ids,
                                     const std::vector<Annotation>& annotations,
                                     const std::vector<std::string>& classes, std::uint64_t seed,
                                     const RandomPredictionOptions& options = {});

}  // namespace vmrd::testing

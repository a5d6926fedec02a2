// The published VMRN metrics, by the reference protocol (docs/evaluation.md):
//   mAP         PASCAL VOC 2007 11-point AP per class, averaged over classes with ground truth;
//   Obj. Rec.   correct object pairs among all ground-truth pairs (relations on detections);
//   Obj. Prec.  correct object pairs among all predicted pairs;
//   Img.        images whose every pair is right and nothing is spurious;
//   Rel.        pairs right when the network is given the ground-truth boxes (`gt_relations`).
//
// Boxes overlap by IoU with the +1 pixel convention; a match needs IoU > 0.5 (strictly).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vmrd/relation_graph.hpp"
#include "vmrd/types.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace vmrn {

// How a class's precision/recall curve becomes its AP.
enum class ApMethod {
  voc07,  // the reference: mean of the best precision at recall >= 0, 0.1, ..., 1 (11 points)
  area,   // VOC 2010 and later: the area under the monotone precision envelope
};
const char* to_string(ApMethod method);  // "voc07", "area"

// Overlaps are vmrd::box_iou (vmrd/geometry.hpp): 1-based inclusive pixels.

// The AP of one class from its curve (recall and precision after each detection, in descending
// score order), by `method`, exactly as the reference computes it.
double average_precision(const std::vector<double>& recall, const std::vector<double>& precision,
                         ApMethod method);

// The label of the unordered pair (a, b) from prediction entries: entries for (a, b) count as
// they are, entries for (b, a) with parent and child swapped; the score vectors of all of them
// (a label counts as one-hot) are averaged, and the largest component wins (parent, then child,
// then none on ties). No entry: none. `subject`/`object` are compared with a and b as given.
vmrd::Relation predicted_pair_label(const std::vector<PairPrediction>& entries, int a, int b);

// The averaged score vector behind predicted_pair_label, read in the direction a -> b; nullopt
// when no entry names the pair.
std::optional<RelationScores> predicted_pair_scores(const std::vector<PairPrediction>& entries,
                                                    int a, int b);

// The relationship matching of one image (steps 1 to 3 of the protocol): the detections kept
// (score >= threshold) in evaluation order (class position, then descending score, then position
// in the list), and for each the ground-truth object (position in the file) it matched, or -1.
struct ImageMatch {
  std::vector<int> order;    // detection positions, in evaluation order
  std::vector<int> matched;  // parallel to order: ground-truth position, or -1
  bool operator==(const ImageMatch&) const = default;
};
// `detection_classes` and `object_classes` are positions in the class list, parallel to
// `detections` and `objects`.
ImageMatch match_relation_detections(const std::vector<Detection>& detections,
                                     const std::vector<int>& detection_classes,
                                     const std::vector<vmrd::Object>& objects,
                                     const std::vector<int>& object_classes, double threshold);

struct EvalOptions {
  std::optional<double> relation_score_threshold;  // overrides the file's (and the default 0.5)
  ApMethod ap = ApMethod::voc07;
  std::string source = "predictions";  // the predictions file's name, for error messages
  std::string split;                   // the split's name, for error messages
  unsigned threads = 0;                // 0: one per core
};

struct ClassAp {
  std::string name;
  std::optional<double> ap;       // absent when the class has no non-difficult ground truth
  std::size_t ground_truths = 0;  // non-difficult ground-truth objects (VOC's npos)
  std::size_t difficult = 0;      // difficult ground-truth objects
  std::size_t detections = 0;     // detections of the class, any score
  bool operator==(const ClassAp&) const = default;
};

struct ObjectCountAccuracy {
  std::size_t objects = 0;  // ground-truth objects in the image
  std::size_t images = 0;
  std::size_t correct = 0;
  double accuracy = 0;  // correct / images
  bool operator==(const ObjectCountAccuracy&) const = default;
};

struct Metrics {
  std::optional<double> map;     // absent when no class has a non-difficult ground truth
  std::vector<ClassAp> classes;  // in the order of the class list
  ApMethod ap_method = ApMethod::voc07;

  double relation_score_threshold = kDefaultRelationThreshold;  // the one used
  double obj_recall = 0;     // tp / gt_pairs (0 when there are no pairs)
  double obj_precision = 0;  // tp / (tp + fp) (0 when nothing was predicted)
  double img_accuracy = 0;   // images_correct / images (0 when there are no images)
  std::size_t tp = 0, fp = 0, gt_pairs = 0;
  std::size_t images = 0, images_correct = 0;
  std::vector<ObjectCountAccuracy> by_object_count;  // every count present, ascending

  std::optional<double> rel_accuracy;  // absent when no image has gt_relations
  std::size_t rel_pairs = 0, rel_correct = 0;
  bool operator==(const Metrics&) const = default;
};

// Evaluates `predictions` against the images of `ground_truth` (dataset.ids, in their order:
// load the split with vmrd::load_dataset) and its class list (dataset.classes). An image the
// predictions do not mention has no detections. Throws vmrd::ParseError naming options.source,
// the image and the entry for predictions that do not fit the dataset: an id not among the
// images, a detection label not in the class list, a gt_relations index that no ground-truth
// object has (or that two objects share); and naming the annotation for a ground-truth object
// whose class is not in the class list, or an id listed twice. Throws std::invalid_argument for
// a threshold that is not finite.
Metrics evaluate(const vmrd::Dataset& ground_truth, const Predictions& predictions,
                 const EvalOptions& options = {});

// The metrics as the JSON object of `vmrd eval --json` (docs/evaluation.md): fractions, not
// percent; absent values are null. Keys: mAP, ap_per_class, rel_accuracy, obj_recall,
// obj_precision, img_accuracy, img_accuracy_by_object_count, images, and the counts behind them.
std::string format_metrics_json(const Metrics& metrics, int indent = -1);

}  // namespace vmrn

// The predictions file (`vmrd-predictions`, version 1; docs/evaluation.md): a model's detections
// and relations for the images of a split, as `vmrd eval` reads them and the predictor writes
// them.
//
// Conventions:
// - Boxes are in the annotations' own convention: 1-based, inclusive pixels, decimals allowed.
// - In `relations`, `subject` and `object` are positions (0-based) in the image's `detections`;
//   in `gt_relations` they are the `<index>` values of ground-truth objects.
// - A relation's label reads "subject is <label> of object": `parent` means the object rests on
//   the subject. Scores are [p_parent, p_child, p_none].
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "vmrd/relation_graph.hpp"
#include "vmrd/types.hpp"

namespace vmrn {

// The version of the predictions file this library reads and writes.
constexpr int kPredictionsVersion = 1;
// The relation score threshold when the file does not set one.
constexpr double kDefaultRelationThreshold = 0.5;

struct Detection {
  std::string label;  // a class name of the dataset's class list (compared with class_key)
  double score = 0;   // any finite number; higher is more confident
  vmrd::Box box;
  bool operator==(const Detection&) const = default;
};

// [p_parent, p_child, p_none], finite numbers.
using RelationScores = std::array<double, 3>;

// One entry of `relations` or `gt_relations`: a label, or a score vector.
struct PairPrediction {
  int subject = 0;
  int object = 0;
  std::variant<vmrd::Relation, RelationScores> value = vmrd::Relation::none;
  bool operator==(const PairPrediction&) const = default;
};

struct ImagePredictions {
  std::string id;  // the image id (annotation file stem)
  std::vector<Detection> detections;
  std::vector<PairPrediction> relations;  // subject, object: positions in `detections`
  // subject, object: ground-truth <index> values; absent when the file has no such key for this
  // image (Rel. is computed only when some image has it).
  std::optional<std::vector<PairPrediction>> gt_relations;
  bool operator==(const ImagePredictions&) const = default;
};

struct Predictions {
  std::optional<double> relation_score_threshold;  // absent: kDefaultRelationThreshold
  std::vector<ImagePredictions> images;
  bool operator==(const Predictions&) const = default;
};

// Parses a predictions file. `source` names it in error messages. Throws vmrd::ParseError:
// - for text that is not JSON, at its line and column (`source:3:14: not valid JSON: ...`);
// - for anything the format does not allow, naming the image and the entry
//   (`source: image "00042" (images[3]), detections[2]: "score" must be a finite number`): a
//   wrong `format` or `version`, a missing, unknown or repeated key, a value of the wrong type, a
//   label that is not parent/child/none, `scores` that are not three finite numbers, a box that is
//   not four finite numbers with xmin <= xmax and ymin <= ymax, a relation whose subject or
//   object is not a position in the image's detections (or names the same detection twice), an
//   image id given twice.
// Class names and ids are checked against the dataset by vmrn::evaluate, which knows it.
Predictions parse_predictions(std::string_view text, const std::string& source);

// read_file + parse_predictions, the path naming the file.
Predictions read_predictions(const std::filesystem::path& path);

// The file's text: one image per line, numbers in their shortest form that reads back to the
// same double. parse_predictions(format_predictions(p)) == p for every p it accepts.
std::string format_predictions(const Predictions& predictions);

// Writes the file atomically (vmrd::write_file_atomic).
void write_predictions(const std::filesystem::path& path, const Predictions& predictions);

// "parent", "child", "none"; and back (nullopt for anything else).
std::optional<vmrd::Relation> parse_relation_label(std::string_view label);

}  // namespace vmrn

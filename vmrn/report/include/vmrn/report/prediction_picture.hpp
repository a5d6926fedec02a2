// Pictures of a model's predictions (`vmrd render --pred`, the pictures of `vmrn report`): a
// predictions file's entry matched to the annotation as the evaluator matches, and drawn by
// vmrd::render_annotation (vmrd/pictures/render.hpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vmrd/pictures/render.hpp"
#include "vmrd/types.hpp"
#include "vmrn/metrics/pick.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace vmrn {

// The detections of `predictions` with score >= `score_threshold`, each matched to an object of
// `annotation` as the evaluator matches them (same class, IoU > 0.5, in class-list order), and
// the relations predicted among them: a pair's label is vmrn::predicted_pair_label (an entry
// (s, o) labelled parent means o rests on s; child, s rests on o). `classes`: the class list
// (empty: the 31 VMRD classes); names not in it are matched by name, and a detection drawn with
// such a name gives a warning.
vmrd::PredictionOverlay prediction_overlay(const vmrd::Annotation& annotation,
                                           const ImagePredictions& predictions,
                                           const std::vector<std::string>& classes,
                                           double score_threshold);

struct RenderFileOptions {
  std::filesystem::path root;         // the dataset
  std::string id;                     // ROOT/Annotations/ID.xml over ROOT/JPEGImages/ID.jpg
  std::filesystem::path output;       // FILE.png
  std::filesystem::path predictions;  // a vmrd-predictions file, or empty
  // Overrides the predictions file's relation_score_threshold (else 0.5).
  std::optional<double> relation_score_threshold;
};

struct RenderFileResult {
  int width = 0, height = 0;            // of the picture written
  double relation_score_threshold = 0;  // the threshold used
  std::vector<std::string> warnings;    // Rendering::warnings, and an id not in the predictions
};

// `vmrd render`: reads the annotation, the image, the class list (ROOT/classes.txt, else the 31
// VMRD classes) and the predictions file (an id it does not mention: no predictions drawn, a note
// in the picture and a warning), renders, and writes the PNG atomically. Throws ParseError for an
// annotation, image or predictions file that cannot be read (naming it), std::invalid_argument
// for an output that is not a .png file or that is one of the inputs.
RenderFileResult render_to_file(const RenderFileOptions& options);

// The picture of a predicted scene (`vmrn pick --picture`, `vmrn predict --pictures`) over its
// `image`: the kept detections as the objects (<index> 1, 2, ... best first, with their class),
// an arrow for each support of the tree, each object's pick layer, and the tree in the panel,
// whose notes name the first pick, each object's score and the supports left out because they
// would have closed a cycle. Throws as vmrd::render_annotation does.
vmrd::Rendering predicted_scene_picture(const cv::Mat& image, const PredictedScene& scene,
                                        const std::string& title);

// Decodes the picture at `image`, draws `scene` over it (predicted_scene_picture, `title` its
// panel's first line) and writes `output` as a PNG (vmrd::write_png: atomically). Throws
// vmrd::ParseError naming `image` when it cannot be decoded, and what write_png throws.
void write_predicted_scene_picture(const std::filesystem::path& output,
                                   const std::filesystem::path& image, const PredictedScene& scene,
                                   const std::string& title);

// "2 (pen)": an object of a predicted scene by its <index> and class.
std::string scene_object_label(const PredictedScene& scene, int index);

}  // namespace vmrn

// Pictures of one annotated image (`vmrd render`, docs/cli.md): the boxes with their class and
// `<index>`, each object's pick layer, an arrow from each object to what it rests on, and beside
// the image a panel with the relation tree drawn in layers; optionally a model's predictions in a
// distinct (dashed) style, with the predicted tree.
//
// Conventions:
// - Boxes are 1-based, inclusive (docs/format.md): the box edge xmin is drawn on pixel column
//   xmin - 1, xmax on column xmax - 1 (coordinates rounded to the nearest pixel).
// - An arrow A -> B means A rests on B (B is one of A's parents): pick A first. Pick layer 1
//   holds the objects free to pick now (vmrd::pick_layers).
// - Predictions come matched to the objects already (PredictionOverlay; vmrn::prediction_overlay
//   makes one from a predictions file's entry, matching as the evaluator matches).
//
// The output is image width + panel width wide and max(image height, panel height) high, the
// image at the top left and the panel to its right. Sizes of text and lines grow with the image
// (a unit of max(1, min(width, height) / 480) pixels), so the panel's size depends on the image
// size and on what it shows. The same input gives the same picture, bit for bit.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vmrd/pictures/png.hpp"  // write_png, for the users of render_annotation
#include "vmrd/types.hpp"

namespace vmrd {

struct RenderOptions {
  std::string title;               // the panel's first line (e.g. the image id); may be empty
  std::vector<std::string> notes;  // extra lines at the end of the panel (wrapped to fit)
  // What the annotation is, in the tree's heading ("<source>: what rests on what") and the
  // legend ("<source, lower case>: #<index> class"): "Ground truth", or e.g. "Predicted" for a
  // model's scene drawn as an annotation (vmrn::predicted_scene_picture).
  std::string source = "Ground truth";
};

// A model's detections as the picture draws them: dashed boxes labelled d<position> with class
// and score, in the colour of the object each matches (grey when none), and the tree of the
// relations predicted among them.
struct DrawnDetection {
  int position = 0;  // in the image's list of detections: the label's d<position>
  Box box;
  std::string label;
  double score = 0;
  int object = -1;  // the annotation's object it matches (position in annotation.objects), or -1
};
struct PredictionOverlay {
  double score_threshold = 0;         // the detections drawn are those of score >= this
  std::size_t detections = 0;         // all the image's detections, drawn or not
  std::vector<DrawnDetection> drawn;  // ascending position
  Annotation relations;               // among the drawn: indices are detection positions
  std::vector<std::string> warnings;  // what the matching warns about (Rendering::warnings)
};

struct Rendering {
  cv::Mat image;        // 8-bit BGR
  cv::Rect image_area;  // where the input image is: (0, 0, its width, its height)
  cv::Rect panel_area;  // the panel, right of the image: (image width, 0, panel width, height)
  // What the picture warns about, also written in its panel: relations that form a cycle (then
  // the objects concerned have no pick layer: their circle shows "?"), predicted relations that
  // form one, an annotated <size> that is not the image's, prediction labels not in the class
  // list.
  std::vector<std::string> warnings;
};

// The picture of `annotation` over `image` (8-bit, 1, 3 or 4 channels). With `predictions`, also
// the detections drawn and the relations predicted among them. Relations that form
// a cycle do not stop it: the arrows are drawn and the cycle is marked in red in the panel.
// Throws std::invalid_argument for an empty image, and for more than kMaxRenderedObjects objects
// or kept detections: a picture of more would be boxes, labels and arrows covering one another,
// and its tree many thousand pixels tall (the toolkit's other commands handle such images).
inline constexpr std::size_t kMaxRenderedObjects = 500;
Rendering render_annotation(const cv::Mat& image, const Annotation& annotation,
                            const RenderOptions& options,
                            const PredictionOverlay* predictions = nullptr);

// The colour (BGR) of an object, in the image and in the panel: `rank` is its place among the
// image's objects in ascending <index> order (file order among equal indices), from 0; colours
// repeat after 8. Predictions take the colour of the object they match, grey when none.
cv::Vec3b render_object_color(std::size_t rank);

}  // namespace vmrd

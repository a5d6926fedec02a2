// Predictions of a trained network for the images of a tensor file, as the predictions file of
// docs/evaluation.md (vmrn::Predictions) that `vmrd eval` reads.
//
// Per image:
// - detections: Vmrn::detect (per class score >= config.score_threshold, NMS, at most
//   config.max_detections, best first), boxes turned back into the annotations' 1-based
//   inclusive pixels by inverting the tensor file's convention: xmin = x0 w + 1,
//   ymin = y0 h + 1, xmax = x1 w, ymax = y1 h (w, h the original image's size), with xmax and
//   ymax raised to xmin and ymin for boxes under a pixel wide;
// - relations: for every unordered pair of the detections with score >= relation_threshold
//   (positions a < b in `detections`), the scores [parent, child, none] of a with respect to b,
//   both directions averaged (unordered_pair_scores); the file's relation_score_threshold is set
//   to relation_threshold, so the evaluator keeps the same detections;
// - gt_relations: the same on the ground-truth boxes of every object (class known or not), subject
//   and object their <index> values: what Rel. scores.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vmrd/tensors/tensors.hpp"
#include "vmrd/types.hpp"
#include "vmrn/metrics/metrics.hpp"
#include "vmrn/metrics/predictions.hpp"
#include "vmrn/net/vmrn_model.hpp"

namespace vmrn {

struct PredictOptions {
  double relation_threshold = kDefaultRelationThreshold;
  std::size_t batch_size = 8;
  // Horizontal-flip test-time augmentation: every image also goes through the network flipped
  // left to right; detections come from the mean of the two passes' probabilities and
  // (mirrored back) boxes per default box before NMS, and relation scores are the mean of the
  // two passes' (the boxes mirrored on the flipped shared map). Twice the network's time.
  bool flip = false;
  std::function<void(std::size_t done, std::size_t total)>
      progress;  // after each batch (predict_pictures: each picture)
};

// Runs `net` in evaluation mode without gradients over every image of `file`, in file order.
// Throws std::invalid_argument when the file's class list has another size than the network's
// classes, or for a batch size of 0.
Predictions predict(VmrnImpl& net, const vmrd::TensorFile& file,
                    const PredictOptions& options = {});

// The predictions of `samples` (one batch: their id, width, height and image; with
// `ground_truth`, their boxes and indices for gt_relations, else gt_relations is left absent),
// `classes` naming the network's classes, in `samples`' order; evaluation mode, no gradients.
// Throws std::invalid_argument when `classes` has another size than the network's classes.
std::vector<ImagePredictions> predict_samples(VmrnImpl& net,
                                              const std::vector<vmrd::TensorSample>& samples,
                                              const std::vector<std::string>& classes,
                                              const PredictOptions& options, bool ground_truth);

// The pictures of a folder that `vmrn predict --images` reads: its regular files whose names end
// in .jpg, .jpeg or .png (any case), sorted by name; not its subfolders. Throws
// std::runtime_error naming the folder when it is not one.
std::vector<std::filesystem::path> picture_files(const std::filesystem::path& folder);

struct PictureFailure {
  std::filesystem::path path;
  std::string reason;  // "cannot open it: Permission denied", "an empty file", ...
};

struct PicturePredictions {
  // One image per picture read, in the pictures' order, its id the file name without its
  // extension, no gt_relations (there are no annotations); relation_score_threshold set.
  Predictions predictions;
  std::vector<std::filesystem::path> paths;  // the picture of each image of `predictions`
  std::vector<PictureFailure> failures;      // the pictures not read, in order, with why
};

// Predictions for plain pictures (JPEG or PNG, any size; no annotations): each decoded, turned
// into the network's input as the tensor file's images are (vmrd::tensor_image), its boxes in its
// own pixels. A picture that cannot be opened or decoded, whose id another picture already has
// (a.jpg and a.png), or whose name is not valid UTF-8 (JSON cannot hold the id), is listed in
// `failures` with why, and the others go on. `classes` names the
// network's classes (run_classes). Throws std::invalid_argument for a batch size of 0 or a class
// list of another size.
PicturePredictions predict_pictures(VmrnImpl& net, const std::vector<std::string>& classes,
                                    const std::vector<std::filesystem::path>& pictures,
                                    const PredictOptions& options = {});

// The ground truth of a tensor file as a dataset that vmrn::evaluate scores predictions against:
// one annotation per image, ids in file order, the file's class list; each object's class name,
// <index>, difficult flag and box back in pixels (to_pixel_box: exact to float32 rounding), and
// the relation matrix as <father> and <children> lists. Objects of a class not in the list
// (class -1) are left out with their relations, as the data loader leaves them out of training.
vmrd::Dataset ground_truth_of(const vmrd::TensorFile& file);

// The metrics of `net` on every image of `file` (validation during training): predict, then
// vmrn::evaluate against ground_truth_of(file). The gt_relations of objects left out of the
// ground truth are dropped.
Metrics evaluate_on(VmrnImpl& net, const vmrd::TensorFile& file,
                    const PredictOptions& options = {});

// The inverse of the tensor file's box convention (above) for a normalised corner-form box of an
// image of `width` x `height` pixels.
vmrd::Box to_pixel_box(const std::array<float, 4>& box, int width, int height);

}  // namespace vmrn

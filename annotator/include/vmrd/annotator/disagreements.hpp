// Label errors: the images where a confident model disagrees with the labels, worst first, for
// the annotator to visit (`vmrd annotate ROOT --review-pred PRED.json`). The model's word is a
// predictions file (vmrn/metrics/predictions.hpp); matching is that of proposals.hpp (best_match:
// vmrd::box_iou >= kMatchIoU, classes compared by class_key).
//
// The disagreements of one image, S the minimum score (--min-score):
// - no label: a detection of score >= S that no object of any class overlaps (IoU >= 0.5);
//   confidence: its score.
// - class: a detection of score >= S that overlaps objects of other classes only; named is the
//   object of largest IoU; confidence: its score.
// - no detection: an object that no detection of any class with score >= kMissedScore overlaps;
//   confidence: 1 - the largest score of the detections that overlap it (0 when none does).
// - relation: two detections of score >= S standing for two objects (each the object of its class
//   it overlaps most, else the object of any class it overlaps most) whose predicted relation
//   (predicted_pair) has probability >= S and is not the labels' relation between the objects
//   ("A rests on B", "B rests on A" or none, vmrd::support_edges); confidence: that probability.
//   Each pair of objects is compared once (the first pair of detections, in their order).
// An image's score is the sum of its disagreements' confidences. The ranking holds the images
// with a positive score, highest first (ties: the session's order), computed from the saved
// annotation files when the queue is made; an image's list is computed again from its current
// (maybe unsaved) annotation when it is shown.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vmrd/annotator/session.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace vmrd::annotator {

inline constexpr double kMissedScore = 0.1;  // a detection below this does not count as seeing

enum class DisagreementKind { no_label, wrong_class, no_detection, relation };

struct Disagreement {
  DisagreementKind kind = DisagreementKind::no_label;
  double confidence = 0;
  std::vector<int> objects;  // the node indices it names (the window frames them)
  std::string message;       // "class: object 3 is cup, the model says knife 0.99"
};

// The disagreements of `annotation` with `image`, in the order: no label and class (by
// detection), no detection (by object), relation.
std::vector<Disagreement> find_disagreements(const Annotation& annotation,
                                             const vmrn::ImagePredictions& image, double min_score);

// The sum of the confidences.
double disagreement_score(const std::vector<Disagreement>& disagreements);

struct RankedImage {
  std::string id;
  std::size_t position = 0;  // in the session
  double score = 0;
  std::size_t count = 0;  // disagreements
};

class DisagreementQueue {
 public:
  // Ranks the session's images that `predictions` has, from their saved annotation files (an
  // image without one has no objects). An annotation that cannot be read is left out, and
  // notes() names it; so are the file's images the session does not have.
  DisagreementQueue(const Session& session, vmrn::Predictions predictions, double min_score);

  double min_score() const { return min_score_; }
  const std::vector<RankedImage>& ranking() const { return ranking_; }  // worst first
  const std::vector<std::string>& notes() const { return notes_; }

  // The session position of the worst image; of the one ranked after the current image (the
  // worst when the current image is not ranked). None when there is none.
  std::optional<std::size_t> first() const;
  std::optional<std::size_t> next(const Session& session) const;

  // The current image's disagreements, from its current annotation (none when the file does
  // not predict it).
  std::vector<Disagreement> current(const Session& session) const;

  // What `next-disagreement` prints: "ID: score X: MESSAGE; MESSAGE" (X with at most 3 decimals).
  std::string summary_line(const Session& session) const;
  // What `disagreements` prints: "ID: N disagreements, score X (rank R of M)" ("not ranked" when
  // it was not), then "  CONFIDENCE MESSAGE" per disagreement.
  std::vector<std::string> lines(const Session& session) const;

 private:
  const vmrn::ImagePredictions* image(const std::string& id) const;

  vmrn::Predictions predictions_;
  double min_score_;
  std::vector<RankedImage> ranking_;
  std::vector<std::string> notes_;
};

}  // namespace vmrd::annotator

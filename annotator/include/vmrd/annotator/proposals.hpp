// Model proposals: a model's detections and relations (the predictions file of `vmrn predict`,
// vmrn/metrics/predictions.hpp) offered to the annotator as boxes and links to accept or reject.
// Accepting goes through the session (Session::add_box, Session::link), so it is one undo step
// and refused as any edit would be; nothing here changes an annotation otherwise.
//
// Per image of the predictions file:
// - Confident detections are those of score >= min_score. One matches an object when the object
//   has the same class (vmrd::class_key) and vmrd::box_iou >= kMatchIoU with it.
// - Box proposals are the confident detections that match no object of the image when its
//   proposals are first looked at, numbered 1..K in descending score (ties: the detections'
//   order in the file). The numbers stay for the session. A box proposal is shown while its
//   detection matches no object and it is not rejected: accepting it adds an object that it
//   matches, so it is shown once; undoing the acceptance shows it again.
// - A detection stands for an object: the one its acceptance created (while that object is there
//   with the detection's class), else the object it matches (largest IoU; the first in the file
//   on ties).
// - Relation proposals are the pairs of confident detections whose predicted relation
//   (predicted_pair: the label of vmrn::predicted_pair_scores, the largest component, parent then
//   child then none on ties) is not none, as "child rests on parent" with that component as its
//   score, numbered r1..rM in descending score (ties: smaller child, then parent detection). One
//   is listed while each end stands for an object or is a shown box proposal, the ends are two
//   objects or proposals, the annotation does not have that relation yet, and it is not
//   rejected; it can be accepted once both ends stand for objects.
// - Rejecting hides a proposal for the rest of the session.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "vmrd/annotator/session.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace vmrd::annotator {

inline constexpr double kDefaultMinScore = 0.5;  // --min-score
inline constexpr double kMatchIoU = 0.5;         // a detection on an object: box_iou >= this

// The position in annotation.objects of the object whose box has the largest box_iou >=
// kMatchIoU with `box` (the first in the file on ties), among the objects of class `name`
// (class_key) when `name` is given, else among all; none when no object overlaps that much.
std::optional<std::size_t> best_match(const Annotation& annotation, const Box& box,
                                      const std::string* name);

// The predicted relation of detections a and b (positions), read "a is RELATION of b": parent
// means b rests on a. The label of vmrn::predicted_pair_scores (largest component, parent then
// child then none on ties) and that component; none when no entry names the pair.
struct PairLabel {
  Relation relation = Relation::none;
  double probability = 0;
};
std::optional<PairLabel> predicted_pair(const vmrn::ImagePredictions& image, int a, int b);

// Whether `text` names a proposal: a box proposal's number ("3") or a relation's ("r1"), N >= 1.
bool is_proposal_key(const std::string& text);

struct BoxProposal {
  int number = 0;             // 1..K in the image
  std::size_t detection = 0;  // position in the image's detections
  std::string label;          // the detection's class, as the file spells it
  double score = 0;
  Box box;
};

struct RelationProposal {
  int number = 0;                     // N of "rN"
  std::size_t child = 0, parent = 0;  // detections: child rests on parent
  double score = 0;
};

// A listed relation proposal: what each end stands for now.
struct ListedRelation {
  RelationProposal proposal;
  std::optional<int> child_object, parent_object;  // node indices
  int child_box = 0, parent_box = 0;  // the box proposal's number where there is no object
  bool ready() const { return child_object && parent_object; }
};

class Proposals {
 public:
  // The predictions of a file (read_predictions; its errors are its own).
  explicit Proposals(vmrn::Predictions predictions, double min_score = kDefaultMinScore);

  double min_score() const { return min_score_; }
  const vmrn::Predictions& predictions() const { return predictions_; }
  // The image's predictions, or nullptr when the file has none for it.
  const vmrn::ImagePredictions* image(const std::string& id) const;

  // The current image's shown box proposals, by number, and its listed relation proposals, by
  // number. The first call for an image numbers its proposals (reading its annotation).
  std::vector<BoxProposal> boxes(const Session& session);
  std::vector<ListedRelation> relations(const Session& session);

  // `key` is a box proposal's number ("3") or a relation proposal's ("r1"). accept returns what
  // the script prints: the new object's index, or "CHILD rests on PARENT". Refused (changing
  // nothing) for a proposal not shown, a relation whose ends are not both objects, and whatever
  // the session refuses (a class not in the list, a cycle), with the session's message.
  std::string accept(Session& session, const std::string& key);
  void reject(Session& session, const std::string& key);

  // Accepts every shown box proposal, in number order, then every relation proposal listed
  // after that, in number order; what it did, one line each: "3: added 7", "r1: 7 rests on 2",
  // "2: refused: WHY", then "accepted A, refused R". Each acceptance is its own undo step.
  std::vector<std::string> accept_all(Session& session);

  // What `proposals` prints: "K box CLASS SCORE XMIN YMIN XMAX YMAX" per shown box proposal, then
  // "rN rel CHILD rests on PARENT SCORE" per listed relation proposal, an end written as its
  // object's index or as "box K" (a box proposal); "ID: no proposals" when there is none.
  std::vector<std::string> lines(const Session& session);

 private:
  struct ImageState {
    std::vector<BoxProposal> boxes;
    std::vector<RelationProposal> relations;
    std::set<int> rejected_boxes, rejected_relations;
    std::map<std::size_t, int> created;  // detection -> the index its acceptance made
  };
  ImageState* state(const Session& session);
  std::optional<int> object_of(const Session& session, const ImageState& s,
                               std::size_t detection) const;

  vmrn::Predictions predictions_;
  double min_score_;
  std::map<std::string, std::size_t> by_id_;  // image id -> position in predictions_.images
  std::map<std::string, ImageState> states_;
};

}  // namespace vmrd::annotator

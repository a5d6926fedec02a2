// Label errors: where a confident model disagrees with the labels. Matching and the predicted
// pair labels are those of the proposals (proposals.hpp), so that what the queue calls "no
// label" is what the proposals offer to add.
#include "vmrd/annotator/disagreements.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <system_error>

#include "vmrd/annotator/proposals.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/geometry.hpp"
#include "vmrd/number.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::annotator {

namespace {

namespace fs = std::filesystem;

std::string score_text(double v) {
  return format_decimals(v, 3);
}

std::string disagreeing_object(const Object& o) {
  return std::to_string(o.index) + " " + o.name;
}

// The object a detection stands for: the one of its class it overlaps most, else the one of any
// class it overlaps most.
std::optional<std::size_t> detection_object(const Annotation& a, const vmrn::Detection& d) {
  if (const auto k = best_match(a, d.box, &d.label)) return k;
  return best_match(a, d.box, nullptr);
}

// "A rests on B" as seen from the pair (a, b): parent when b rests on a, child when a rests on b.
Relation labelled_relation(const std::set<std::pair<int, int>>& edges, int a, int b) {
  if (edges.count({a, b})) return Relation::parent;  // (parent a, child b)
  if (edges.count({b, a})) return Relation::child;
  return Relation::none;
}

std::string support_text(Relation r, int a, int b) {
  if (r == Relation::parent) return std::to_string(b) + " rests on " + std::to_string(a);
  if (r == Relation::child) return std::to_string(a) + " rests on " + std::to_string(b);
  return "none";
}

void relation_disagreements(const Annotation& a, const vmrn::ImagePredictions& image,
                            double min_score, std::vector<Disagreement>& out) {
  const std::vector<std::pair<int, int>> list = support_edges(a);
  const std::set<std::pair<int, int>> edges(list.begin(), list.end());
  std::vector<std::pair<int, int>> kept;  // (detection, object index)
  for (std::size_t k = 0; k < image.detections.size(); ++k) {
    if (!(image.detections[k].score >= min_score)) continue;
    if (const auto o = detection_object(a, image.detections[k])) {
      kept.push_back({static_cast<int>(k), a.objects[*o].index});
    }
  }
  std::set<std::pair<int, int>> compared;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    for (std::size_t j = i + 1; j < kept.size(); ++j) {
      const int oa = kept[i].second, ob = kept[j].second;
      if (oa == ob || !compared.insert({std::min(oa, ob), std::max(oa, ob)}).second) continue;
      const std::optional<PairLabel> p = predicted_pair(image, kept[i].first, kept[j].first);
      if (!p || !(p->probability >= min_score)) continue;
      const Relation has = labelled_relation(edges, oa, ob);
      if (p->relation == has) continue;
      const std::string said =
          p->relation == Relation::none
              ? "no relation between " + std::to_string(oa) + " and " + std::to_string(ob)
              : support_text(p->relation, oa, ob);
      out.push_back({DisagreementKind::relation,
                     p->probability,
                     {oa, ob},
                     "relation: the model says " + said + " " + score_text(p->probability) +
                         ", the labels say " + support_text(has, oa, ob)});
    }
  }
}

}  // namespace

std::vector<Disagreement> find_disagreements(const Annotation& a,
                                             const vmrn::ImagePredictions& image,
                                             double min_score) {
  std::vector<Disagreement> out;
  for (const vmrn::Detection& d : image.detections) {
    if (!(d.score >= min_score) || best_match(a, d.box, &d.label)) continue;
    const std::optional<std::size_t> other = best_match(a, d.box, nullptr);
    if (!other) {
      out.push_back({DisagreementKind::no_label,
                     d.score,
                     {},
                     "no label: " + d.label + " " + score_text(d.score) + " at " +
                         format_number(d.box.xmin) + " " + format_number(d.box.ymin) + " " +
                         format_number(d.box.xmax) + " " + format_number(d.box.ymax)});
    } else {
      const Object& o = a.objects[*other];
      out.push_back({DisagreementKind::wrong_class,
                     d.score,
                     {o.index},
                     "class: object " + disagreeing_object(o) + ", the model says " + d.label +
                         " " + score_text(d.score)});
    }
  }
  for (const Object& o : a.objects) {
    double best = 0;
    bool seen = false;
    for (const vmrn::Detection& d : image.detections) {
      if (box_iou(o.box, d.box) < kMatchIoU) continue;
      best = seen ? std::max(best, d.score) : d.score;
      seen = true;
    }
    if (seen && best >= kMissedScore) continue;
    const double confidence = 1 - std::clamp(seen ? best : 0.0, 0.0, 1.0);
    out.push_back({DisagreementKind::no_detection,
                   confidence,
                   {o.index},
                   "no detection: object " + disagreeing_object(o) +
                       (seen ? " (best overlapping score " + score_text(best) + ")" : "")});
  }
  relation_disagreements(a, image, min_score, out);
  return out;
}

double disagreement_score(const std::vector<Disagreement>& disagreements) {
  double s = 0;
  for (const Disagreement& d : disagreements) s += d.confidence;
  return s;
}

DisagreementQueue::DisagreementQueue(const Session& session, vmrn::Predictions predictions,
                                     double min_score)
    : predictions_(std::move(predictions)), min_score_(min_score) {
  std::vector<std::string> unknown;
  for (const vmrn::ImagePredictions& p : predictions_.images) {
    const std::optional<std::size_t> position = session.find(p.id);
    if (!position) {
      unknown.push_back(p.id);
      continue;
    }
    Annotation a;
    std::error_code ec;
    const fs::path file = annotation_path(session.root(), p.id);
    try {
      if (fs::exists(file, ec)) a = read_annotation(file);
    } catch (const ParseError& e) {
      notes_.push_back(std::string(e.what()) + " (not ranked)");
      continue;
    }
    const std::vector<Disagreement> found = find_disagreements(a, p, min_score_);
    const double score = disagreement_score(found);
    if (found.empty() || !(score > 0)) continue;
    ranking_.push_back({p.id, *position, score, found.size()});
  }
  std::stable_sort(ranking_.begin(), ranking_.end(),
                   [](const RankedImage& x, const RankedImage& y) {
                     if (x.score != y.score) return x.score > y.score;
                     return x.position < y.position;
                   });
  if (!unknown.empty()) {
    std::string note = std::to_string(unknown.size()) +
                       (unknown.size() == 1 ? " image" : " images") +
                       " of the predictions file not in this dataset (";
    for (std::size_t k = 0; k < unknown.size() && k < 5; ++k) note += (k ? ", " : "") + unknown[k];
    notes_.push_back(note + (unknown.size() > 5 ? ", ...)" : ")"));
  }
}

const vmrn::ImagePredictions* DisagreementQueue::image(const std::string& id) const {
  for (const vmrn::ImagePredictions& p : predictions_.images) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

std::optional<std::size_t> DisagreementQueue::first() const {
  if (ranking_.empty()) return std::nullopt;
  return ranking_.front().position;
}

std::optional<std::size_t> DisagreementQueue::next(const Session& session) const {
  for (std::size_t k = 0; k < ranking_.size(); ++k) {
    if (ranking_[k].id != session.current_id()) continue;
    if (k + 1 < ranking_.size()) return ranking_[k + 1].position;
    return std::nullopt;
  }
  return first();
}

std::vector<Disagreement> DisagreementQueue::current(const Session& session) const {
  const vmrn::ImagePredictions* p = image(session.current_id());
  if (!p) return {};
  return find_disagreements(session.annotation(), *p, min_score_);
}

std::string DisagreementQueue::summary_line(const Session& session) const {
  const std::vector<Disagreement> found = current(session);
  std::string s = session.current_id() + ": score " + score_text(disagreement_score(found));
  for (std::size_t k = 0; k < found.size(); ++k) s += (k ? "; " : ": ") + found[k].message;
  return s;
}

std::vector<std::string> DisagreementQueue::lines(const Session& session) const {
  const std::vector<Disagreement> found = current(session);
  std::string rank = "not ranked";
  for (std::size_t k = 0; k < ranking_.size(); ++k) {
    if (ranking_[k].id == session.current_id()) {
      rank = "rank " + std::to_string(k + 1) + " of " + std::to_string(ranking_.size());
    }
  }
  std::vector<std::string> out = {session.current_id() + ": " + std::to_string(found.size()) +
                                  (found.size() == 1 ? " disagreement" : " disagreements") +
                                  ", score " + score_text(disagreement_score(found)) + " (" + rank +
                                  ")"};
  for (const Disagreement& d : found)
    out.push_back("  " + score_text(d.confidence) + " " + d.message);
  return out;
}

}  // namespace vmrd::annotator

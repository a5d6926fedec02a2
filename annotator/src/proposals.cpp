// Model proposals. The shown lists are computed again from the annotation at every call (an
// image holds tens of detections), so that undo, redo and hand edits show and hide proposals
// without any bookkeeping beyond the numbers, the rejections and what acceptances created.
#include "vmrd/annotator/proposals.hpp"

#include <algorithm>
#include <charconv>

#include "vmrd/classes.hpp"
#include "vmrd/geometry.hpp"
#include "vmrd/number.hpp"
#include "vmrn/metrics/metrics.hpp"

namespace vmrd::annotator {

namespace {

// A key: a box proposal's number ("3"), or a relation proposal's ("r1").
struct ProposalKey {
  bool relation = false;
  int number = 0;
};

std::optional<ProposalKey> parse_proposal_key(const std::string& text) {
  ProposalKey k;
  std::string digits = text;
  if (!digits.empty() && digits[0] == 'r') {
    k.relation = true;
    digits.erase(0, 1);
  }
  if (digits.empty() || digits[0] == '+' || digits[0] == '-') return std::nullopt;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), k.number);
  if (ec != std::errc() || end != digits.data() + digits.size() || k.number < 1) {
    return std::nullopt;
  }
  return k;
}

ProposalKey read_proposal_key(const std::string& text) {
  const std::optional<ProposalKey> k = parse_proposal_key(text);
  if (!k) {
    throw Refused("\"" + text + "\" is not a proposal (a box proposal's number, or rN)");
  }
  return *k;
}

std::string proposal_box_text(const Box& b) {
  return format_number(b.xmin) + " " + format_number(b.ymin) + " " + format_number(b.xmax) + " " +
         format_number(b.ymax);
}

bool proposal_has_support(const Annotation& a, int child, int parent) {
  const std::vector<std::pair<int, int>> edges = support_edges(a);
  return std::binary_search(edges.begin(), edges.end(), std::pair{parent, child});
}

}  // namespace

bool is_proposal_key(const std::string& text) {
  return parse_proposal_key(text).has_value();
}

std::optional<std::size_t> best_match(const Annotation& annotation, const Box& box,
                                      const std::string* name) {
  const std::string key = name ? class_key(*name) : std::string();
  std::optional<std::size_t> best;
  double best_iou = 0;
  for (std::size_t k = 0; k < annotation.objects.size(); ++k) {
    const Object& o = annotation.objects[k];
    if (name && class_key(o.name) != key) continue;
    const double iou = box_iou(o.box, box);
    if (iou >= kMatchIoU && (!best || iou > best_iou)) {
      best = k;
      best_iou = iou;
    }
  }
  return best;
}

std::optional<PairLabel> predicted_pair(const vmrn::ImagePredictions& image, int a, int b) {
  const std::optional<vmrn::RelationScores> s = vmrn::predicted_pair_scores(image.relations, a, b);
  if (!s) return std::nullopt;
  const auto& v = *s;
  if (v[0] >= v[1] && v[0] >= v[2]) return PairLabel{Relation::parent, v[0]};
  if (v[1] >= v[2]) return PairLabel{Relation::child, v[1]};
  return PairLabel{Relation::none, v[2]};
}

Proposals::Proposals(vmrn::Predictions predictions, double min_score)
    : predictions_(std::move(predictions)), min_score_(min_score) {
  for (std::size_t k = 0; k < predictions_.images.size(); ++k) {
    by_id_.emplace(predictions_.images[k].id, k);
  }
}

const vmrn::ImagePredictions* Proposals::image(const std::string& id) const {
  const auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : &predictions_.images[it->second];
}

Proposals::ImageState* Proposals::state(const Session& session) {
  const vmrn::ImagePredictions* p = image(session.current_id());
  if (!p) return nullptr;
  auto [it, fresh] = states_.try_emplace(session.current_id());
  if (!fresh) return &it->second;
  ImageState& s = it->second;
  const Annotation& a = session.annotation();
  std::vector<std::size_t> confident;
  for (std::size_t k = 0; k < p->detections.size(); ++k) {
    if (p->detections[k].score >= min_score_) confident.push_back(k);
  }
  std::stable_sort(confident.begin(), confident.end(), [&](std::size_t x, std::size_t y) {
    return p->detections[x].score > p->detections[y].score;
  });
  for (std::size_t k : confident) {
    const vmrn::Detection& d = p->detections[k];
    if (best_match(a, d.box, &d.label)) continue;
    s.boxes.push_back({static_cast<int>(s.boxes.size()) + 1, k, d.label, d.score, d.box});
  }
  std::sort(confident.begin(), confident.end());
  for (std::size_t i = 0; i < confident.size(); ++i) {
    for (std::size_t j = i + 1; j < confident.size(); ++j) {
      const int di = static_cast<int>(confident[i]), dj = static_cast<int>(confident[j]);
      const std::optional<PairLabel> l = predicted_pair(*p, di, dj);
      if (!l || l->relation == Relation::none) continue;
      if (l->relation == Relation::parent) {
        s.relations.push_back({0, confident[j], confident[i], l->probability});
      } else {
        s.relations.push_back({0, confident[i], confident[j], l->probability});
      }
    }
  }
  std::stable_sort(s.relations.begin(), s.relations.end(),
                   [](const RelationProposal& x, const RelationProposal& y) {
                     if (x.score != y.score) return x.score > y.score;
                     if (x.child != y.child) return x.child < y.child;
                     return x.parent < y.parent;
                   });
  for (std::size_t k = 0; k < s.relations.size(); ++k) {
    s.relations[k].number = static_cast<int>(k) + 1;
  }
  return &s;
}

std::optional<int> Proposals::object_of(const Session& session, const ImageState& s,
                                        std::size_t detection) const {
  const Annotation& a = session.annotation();
  const vmrn::Detection& d = image(session.current_id())->detections[detection];
  if (const auto it = s.created.find(detection); it != s.created.end()) {
    const Object* o = a.find(it->second);
    if (o && class_key(o->name) == class_key(d.label)) return o->index;
  }
  const std::optional<std::size_t> k = best_match(a, d.box, &d.label);
  if (!k) return std::nullopt;
  return a.objects[*k].index;
}

std::vector<BoxProposal> Proposals::boxes(const Session& session) {
  std::vector<BoxProposal> out;
  const ImageState* s = state(session);
  if (!s) return out;
  for (const BoxProposal& b : s->boxes) {
    if (s->rejected_boxes.count(b.number) || object_of(session, *s, b.detection)) continue;
    out.push_back(b);
  }
  return out;
}

std::vector<ListedRelation> Proposals::relations(const Session& session) {
  std::vector<ListedRelation> out;
  const std::vector<BoxProposal> shown = boxes(session);
  const ImageState* s = state(session);
  if (!s) return out;
  const auto shown_number = [&](std::size_t detection) {
    for (const BoxProposal& b : shown) {
      if (b.detection == detection) return b.number;
    }
    return 0;
  };
  const Annotation& a = session.annotation();
  for (const RelationProposal& r : s->relations) {
    if (s->rejected_relations.count(r.number)) continue;
    ListedRelation l{r, object_of(session, *s, r.child), object_of(session, *s, r.parent), 0, 0};
    if (!l.child_object) l.child_box = shown_number(r.child);
    if (!l.parent_object) l.parent_box = shown_number(r.parent);
    if ((!l.child_object && !l.child_box) || (!l.parent_object && !l.parent_box)) continue;
    if (l.child_object && l.child_object == l.parent_object) continue;
    if (l.ready() && proposal_has_support(a, *l.child_object, *l.parent_object)) continue;
    out.push_back(l);
  }
  return out;
}

std::string Proposals::accept(Session& session, const std::string& key_text) {
  const ProposalKey key = read_proposal_key(key_text);
  ImageState* s = state(session);
  if (!s) throw Refused("the predictions file has no image " + session.current_id());
  if (!key.relation) {
    for (const BoxProposal& b : boxes(session)) {
      if (b.number != key.number) continue;
      const int index = session.add_box(b.label, b.box);
      s->created[b.detection] = index;
      return std::to_string(index);
    }
  } else {
    for (const ListedRelation& l : relations(session)) {
      if (l.proposal.number != key.number) continue;
      if (!l.ready()) {
        throw Refused("accept box proposal " +
                      std::to_string(l.child_object ? l.parent_box : l.child_box) + " first");
      }
      session.link(*l.child_object, *l.parent_object);
      return std::to_string(*l.child_object) + " rests on " + std::to_string(*l.parent_object);
    }
  }
  const bool rejected = key.relation ? s->rejected_relations.count(key.number) > 0
                                     : s->rejected_boxes.count(key.number) > 0;
  const std::size_t count = key.relation ? s->relations.size() : s->boxes.size();
  if (rejected) throw Refused("proposal " + key_text + " was rejected");
  if (static_cast<std::size_t>(key.number) <= count) {
    throw Refused("proposal " + key_text + " is not shown: it is in the annotation already");
  }
  throw Refused("no proposal " + key_text + " in " + session.current_id());
}

void Proposals::reject(Session& session, const std::string& key_text) {
  const ProposalKey key = read_proposal_key(key_text);
  ImageState* s = state(session);
  if (!s) throw Refused("the predictions file has no image " + session.current_id());
  if (!key.relation) {
    for (const BoxProposal& b : boxes(session)) {
      if (b.number == key.number) {
        s->rejected_boxes.insert(key.number);
        return;
      }
    }
  } else {
    for (const ListedRelation& l : relations(session)) {
      if (l.proposal.number == key.number) {
        s->rejected_relations.insert(key.number);
        return;
      }
    }
  }
  throw Refused("no proposal " + key_text + " is shown in " + session.current_id());
}

std::vector<std::string> Proposals::accept_all(Session& session) {
  std::vector<std::string> out;
  std::size_t accepted = 0, refused = 0;
  const auto attempt = [&](const std::string& key) {
    try {
      const std::string done = accept(session, key);
      out.push_back(key + ": " + (key[0] == 'r' ? done : "added " + done));
      ++accepted;
    } catch (const Refused& e) {
      out.push_back(key + ": refused: " + e.what());
      ++refused;
    }
  };
  for (const BoxProposal& b : boxes(session)) attempt(std::to_string(b.number));
  for (const ListedRelation& l : relations(session))
    attempt("r" + std::to_string(l.proposal.number));
  out.push_back("accepted " + std::to_string(accepted) + ", refused " + std::to_string(refused));
  return out;
}

std::vector<std::string> Proposals::lines(const Session& session) {
  std::vector<std::string> out;
  for (const BoxProposal& b : boxes(session)) {
    out.push_back(std::to_string(b.number) + " box " + b.label + " " + format_number(b.score) +
                  " " + proposal_box_text(b.box));
  }
  const auto end = [](const std::optional<int>& object, int box) {
    return object ? std::to_string(*object) : "box " + std::to_string(box);
  };
  for (const ListedRelation& l : relations(session)) {
    out.push_back("r" + std::to_string(l.proposal.number) + " rel " +
                  end(l.child_object, l.child_box) + " rests on " +
                  end(l.parent_object, l.parent_box) + " " + format_number(l.proposal.score));
  }
  if (out.empty()) out.push_back(session.current_id() + ": no proposals");
  return out;
}

}  // namespace vmrd::annotator

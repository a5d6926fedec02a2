// The window's view of a model's proposals and disagreements (window_model.hpp).
#include "window_model.hpp"

#include <algorithm>
#include <exception>

#include "vmrd/number.hpp"

namespace vmrd::annotator::window_detail {

namespace {

template <typename F>
Said said_or_refused(F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    return {e.what(), true};
  }
}

const Object* find_object(const Session& session, int index) {
  return session.annotation().find(index);
}

}  // namespace

std::string review_counts(const ReviewQueue* q) {
  if (!q) return {};
  return "; review: " + std::to_string(q->open_count()) + " open in " +
         std::to_string(q->images_open()) + " image(s), " + std::to_string(q->resolved_count()) +
         " resolved";
}

std::vector<std::string> ModelPanel::keys() {
  std::vector<std::string> out;
  if (!proposals_) return out;
  for (const BoxProposal& b : proposals_->boxes(session_)) out.push_back(std::to_string(b.number));
  for (const ListedRelation& l : proposals_->relations(session_)) {
    if (l.ready()) out.push_back("r" + std::to_string(l.proposal.number));
  }
  return out;
}

std::string ModelPanel::describe(const std::string& key) {
  for (const BoxProposal& b : proposals_->boxes(session_)) {
    if (std::to_string(b.number) == key) {
      return "proposal " + key + ": " + b.label + " " + format_number(b.score) +
             " (Enter: accept, Delete: reject, Tab: next)";
    }
  }
  for (const ListedRelation& l : proposals_->relations(session_)) {
    if ("r" + std::to_string(l.proposal.number) == key && l.ready()) {
      return "proposal " + key + ": " + std::to_string(*l.child_object) + " rests on " +
             std::to_string(*l.parent_object) + " " + format_number(l.proposal.score) +
             " (Enter: accept, Delete: reject, Tab: next)";
    }
  }
  return {};
}

void ModelPanel::fill(CanvasState& state) {
  state.proposals.clear();
  state.selected_proposal.reset();
  state.proposal_link.reset();
  try {
    if (proposals_) {
      for (const BoxProposal& b : proposals_->boxes(session_)) {
        if (std::to_string(b.number) == selected_) state.selected_proposal = state.proposals.size();
        state.proposals.push_back(
            {b.box, std::to_string(b.number) + "? " + b.label + " " + format_decimals(b.score, 2)});
      }
      for (const ListedRelation& l : proposals_->relations(session_)) {
        if (!l.ready() || "r" + std::to_string(l.proposal.number) != selected_) continue;
        const Object* c = find_object(session_, *l.child_object);
        const Object* p = find_object(session_, *l.parent_object);
        if (c && p) state.proposal_link = std::pair{box_centre(c->box), box_centre(p->box)};
      }
    }
    if (disagreements_) {
      const std::vector<Disagreement> found = disagreements_->current(session_);
      for (const Disagreement& d : found) {
        state.flagged.insert(state.flagged.end(), d.objects.begin(), d.objects.end());
      }
      if (!found.empty()) {
        state.review += (state.review.empty() ? "" : "  ") + std::to_string(found.size()) +
                        " disagreement(s), score " + format_decimals(disagreement_score(found), 3) +
                        " (l: next)";
      }
    }
  } catch (const std::exception&) {
    // An unreadable annotation: the window has said so.
  }
}

Said ModelPanel::act(Action action) {
  switch (action) {
    case Action::next_proposal:
      return next_proposal();
    case Action::accept_proposal:
      return accept();
    case Action::accept_all:
      return accept_all();
    case Action::next_disagreement:
      return next_disagreement();
    default:
      return {};
  }
}

Said ModelPanel::next_proposal() {
  if (!proposals_) return {"no model proposals (vmrd annotate ROOT --pred PRED.json)", true};
  return said_or_refused([&]() -> Said {
    const std::vector<std::string> all = keys();
    if (all.empty()) {
      selected_.clear();
      return {"no proposals on " + session_.current_id(), true};
    }
    auto it = std::find(all.begin(), all.end(), selected_);
    selected_ = it == all.end() || it + 1 == all.end() ? all.front() : *(it + 1);
    return {describe(selected_)};
  });
}

Said ModelPanel::accept() {
  if (!proposals_ || selected_.empty()) return {"select a proposal first (Tab)", true};
  return said_or_refused([&]() -> Said {
    const std::string key = selected_;
    const std::string done = proposals_->accept(session_, key);
    selected_.clear();
    return {"accepted proposal " + key + ": " + (key[0] == 'r' ? done : "added " + done)};
  });
}

Said ModelPanel::reject() {
  return said_or_refused([&]() -> Said {
    const std::string key = selected_;
    proposals_->reject(session_, key);
    selected_.clear();
    return {"rejected proposal " + key};
  });
}

Said ModelPanel::accept_all() {
  if (!proposals_) return {"no model proposals (vmrd annotate ROOT --pred PRED.json)", true};
  return said_or_refused([&]() -> Said {
    const std::vector<std::string> lines = proposals_->accept_all(session_);
    selected_.clear();
    std::string refused;
    for (const std::string& l : lines) {
      if (l.find(": refused: ") != std::string::npos) refused += "; " + l;
    }
    return {lines.back() + refused, !refused.empty()};
  });
}

Said ModelPanel::next_disagreement() {
  if (!disagreements_) {
    return {"no disagreement ranking (vmrd annotate ROOT --review-pred PRED.json)", true};
  }
  return said_or_refused([&]() -> Said {
    const std::optional<std::size_t> next = disagreements_->next(session_);
    if (!next) {
      return {"no image is ranked after " + session_.current_id() + " (" +
                  std::to_string(disagreements_->ranking().size()) + " ranked)",
              true};
    }
    session_.go_to(*next);
    selected_.clear();
    return on_image();
  });
}

Said ModelPanel::on_image() const {
  if (!disagreements_) return {};
  return said_or_refused([&]() -> Said {
    const std::string line = disagreements_->summary_line(session_);
    return {disagreements_->current(session_).empty() ? std::string() : line, true};
  });
}

}  // namespace vmrd::annotator::window_detail

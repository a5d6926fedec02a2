// The window's view of a model (private to the window): the proposals of --pred (the selected
// one, Tab to the next, Enter, Delete, accept-all) and the label-error ranking of --review-pred
// (the next image, the disagreeing objects framed, the message). Everything it changes goes
// through Proposals and so through the session.
#pragma once

#include <string>

#include "vmrd/annotator/canvas.hpp"
#include "vmrd/annotator/disagreements.hpp"
#include "vmrd/annotator/keymap.hpp"
#include "vmrd/annotator/proposals.hpp"
#include "vmrd/annotator/review.hpp"
#include "vmrd/annotator/session.hpp"

namespace vmrd::annotator::window_detail {

// A status message: what was done, or why it was refused.
struct Said {
  std::string text;
  bool error = false;
};

// "; review: 2 open in 2 image(s), 1 resolved", or "" without a queue.
std::string review_counts(const ReviewQueue* queue);

class ModelPanel {
 public:
  ModelPanel(Session& session, Proposals* proposals, const DisagreementQueue* disagreements)
      : session_(session), proposals_(proposals), disagreements_(disagreements) {}

  bool active() const { return proposals_ || disagreements_; }
  bool has_selection() const { return !selected_.empty(); }
  void clear_selection() { selected_.clear(); }

  // The proposals, the selected one, its link, the disagreeing objects (added to
  // state.flagged) and the counts (after state.review).
  void fill(CanvasState& state);

  // next_proposal, accept_proposal, accept_all, next_disagreement: the one below.
  Said act(Action action);
  Said next_proposal();  // Tab: the next shown box proposal, then the relations ready to accept
  Said accept();         // Enter
  Said reject();         // Delete with a proposal selected
  Said accept_all();
  Said next_disagreement();
  // What the status line says on arriving at an image: its first disagreement, or none.
  Said on_image() const;

 private:
  std::vector<std::string> keys();  // the selectable proposals, in Tab order
  std::string describe(const std::string& key);

  Session& session_;
  Proposals* proposals_;
  const DisagreementQueue* disagreements_;
  std::string selected_;  // "3" or "r1"; empty: none
};

}  // namespace vmrd::annotator::window_detail

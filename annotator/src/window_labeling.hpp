// The window's quick labelling (private to the window): the sticky class of new boxes, the class
// hotlist (keys 1-9), nudging the selected box with the arrow keys and the class prompt's
// candidates (and, for window.cpp's size, the screenshot file). Everything it changes goes through
// the session; the rules are labeling.hpp's.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vmrd/annotator/labeling.hpp"
#include "vmrd/annotator/session.hpp"

#include "window_model.hpp"

namespace vmrd::annotator::window_detail {

// The classes the class prompt offers for `typed`: those whose class_key starts with it, then
// those that contain it, in list order (all of them when `typed` is blank).
std::vector<std::string> class_candidates(const std::vector<std::string>& classes,
                                          const std::string& typed);

// The class prompt's line: "class: cu_   [cup]  ...", the choice and its neighbours.
std::string class_prompt_text(const std::vector<std::string>& list, const std::string& typed,
                              std::size_t choice);

// The first five ids of `images`, "00001, 00002, ...".
std::string join_ids(const std::vector<RecoveredImage>& images);

// Writes `shown` (the canvas) to DIR/vmrd-annotate-<id>.png (-2, -3, ... when that exists).
Said write_screenshot(const cv::Mat& shown, const std::filesystem::path& dir,
                      const std::string& id);

class QuickLabel {
 public:
  QuickLabel(Session& session, std::vector<std::string> hotlist)
      : session_(session), hotlist_(std::move(hotlist)) {}

  // A class was chosen for a box (prompt, `c`): new boxes take it from now on.
  void used(const std::string& class_name) { sticky_.use(class_name); }
  const std::optional<std::string>& sticky() const { return sticky_.for_new_box(); }

  // Hotlist key k (1-9): the selected box's class, or the next box's with no selection.
  Said hotkey(int k, const std::optional<int>& selected);
  // An arrow key (keymap.hpp code, kShift for 10 px) on the selected box: Session::move.
  Said nudge(int index, int key);
  // The image of id `typed` (the go-to prompt's text; refused ids say the session's message).
  Said jump(const std::string& typed);

  // After the mode on the status line: "next box: cup  hotlist 1 pen  2 cup" ("" when neither).
  std::string status() const;

 private:
  Session& session_;
  std::vector<std::string> hotlist_;
  StickyClass sticky_;
};

}  // namespace vmrd::annotator::window_detail

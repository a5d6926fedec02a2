// The annotator's window: an OpenCV (highgui) window over a Session. Everything it changes goes
// through the session; the window adds only the view (canvas.hpp), the modes and the prompts.
//
// Keys are those of keymap.hpp (`h` shows them in the window). The mouse:
// - click selects a box (the smallest under the pointer) or an arrow; Esc clears the selection;
// - dragging the selected box moves it, dragging one of its handles resizes it (one undo step
//   per drag);
// - after `w`, a drag draws a box (kept inside the image), then the class is chosen on the
//   status line: type to filter the dataset's classes, Left/Right (or Up/Down) to choose,
//   Enter to accept, Esc to drop the box. Only classes of the list are offered; `n` adds one;
// - after `r`, a click on A and a click on B links "A rests on B".
// Refusals of the session (Refused) and errors are shown on the status line, never thrown.
//
// Prompts on the status line: on start when the session has recovered edits (y: restore, n:
// discard); on `q` with unsaved changes (y: save and quit, n: quit and keep the edits in the
// recovery journal, Esc: stay); on `e` when the export file exists (y: overwrite); on `g` (go to
// image: an id, Tab completes it to the first id that starts with it).
//
// The window title reads "vmrd annotate - <id> (<i>/<N>)", with " *" while the current image
// has unsaved changes.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vmrd/annotator/disagreements.hpp"
#include "vmrd/annotator/proposals.hpp"
#include "vmrd/annotator/review.hpp"
#include "vmrd/annotator/session.hpp"

namespace vmrd::annotator {

struct WindowOptions {
  std::string title = "vmrd annotate";          // also the start of the window's title bar
  int max_width = 1280;                         // the image is scaled down to fit, never up
  int max_height = 960;                         // (the status line is below, 50 pixels)
  std::filesystem::path screenshot_dir;         // where `p` writes (empty: the current folder)
  std::function<void(const std::string&)> log;  // each status message, e.g. to stderr; or none
  // The review queue (--review), or none: the window starts at its first image with open
  // findings, `f` goes to the next, the status line shows the image's open findings, the objects
  // they name are outlined, and Ctrl+S re-checks the saved images.
  ReviewQueue* review = nullptr;
  // The model proposals (--pred), or none: dashed boxes; Tab selects the next, Enter accepts it,
  // Delete rejects it, y accepts every one shown.
  Proposals* proposals = nullptr;
  // The label-error ranking (--review-pred), or none: the window starts at its worst image, `l`
  // goes to the next, the disagreeing objects are framed and the status line says why.
  const DisagreementQueue* disagreements = nullptr;
  // The class hotlist (--classes-hotlist, labeling.hpp): keys 1-9 give the selected box (or the
  // next box) the k-th class. A new box takes the last class used without the class prompt.
  std::vector<std::string> hotlist;
};

// Opens the window on the session's current image and runs until the user quits or closes the
// window. The session is left open (unsaved edits still in it: the caller's close() journals
// them). Returns the exit status: 0.
int run_window(Session& session, const WindowOptions& options);

}  // namespace vmrd::annotator

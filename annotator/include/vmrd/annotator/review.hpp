// The review queue: the findings of `vmrd validate ROOT --json` as a to-do list for the annotator.
// It holds, per image with findings, what the validator said about its annotation file, steps
// from one image with open findings to the next, and re-checks an image after it was saved: the
// validator's own checks (validators::validate_annotation_text) run again on the saved file, with
// the context `vmrd validate` gives them (the session's class list, the image's header, the
// grasp file), and each queued finding is resolved when its code, on its object where it named
// one, no longer appears. What the edit broke is added to the image's list.
//
// Queued are the findings on `Annotations/<id>.xml` of an image the session has, of the checks a
// re-check runs (every check of one annotation file; not `not-in-split`, which is about the split
// files, nor `annotation-unreadable` and the file name's `invalid-utf8`, which an edit cannot
// change). The others are not queued, and notes() says so.
//
// Images are in the session's order (ids sorted); findings in the file's order, then those a
// re-check added. The queue never changes the session: it reads the saved files.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vmrd/annotator/session.hpp"
#include "vmrd/validators/finding.hpp"

namespace vmrd::annotator {

struct ReviewFinding {
  std::string code;  // the check's code, e.g. "unknown-class"
  validators::Severity severity = validators::Severity::error;
  std::optional<int> object;  // the object's node index, where the finding names one
  std::optional<int> line;    // in the annotation file, as last found
  std::string message;        // as last found (a re-check updates it while the finding stays)
  bool resolved = false;      // the last re-check did not find it
  bool added = false;         // not in the findings file: a re-check found it
  bool operator==(const ReviewFinding&) const = default;
};

struct ReviewImage {
  std::string id;
  std::size_t position = 0;  // in the session
  std::vector<ReviewFinding> findings;
  std::size_t open() const;  // findings not resolved
};

class ReviewQueue {
 public:
  // Reads a findings file (what `vmrd validate ROOT --json` prints) for `session`'s dataset.
  // Throws vmrd::ParseError: `FILE:LINE:COLUMN: why` for bad JSON syntax; `FILE: why` for JSON
  // that is not a findings file (`FILE: findings[3]: "file" is not a string`).
  static ReviewQueue read(const std::filesystem::path& file, const Session& session);
  // The same, from the file's text; `name` is the file named in errors and notes.
  static ReviewQueue parse(const std::string& text, const std::string& name,
                           const Session& session);

  // What was read but not queued, one line per reason: "FILE: 2 findings not queued: not on an
  // annotation file (classes.txt, JPEGImages/00002.jpg)".
  const std::vector<std::string>& notes() const { return notes_; }

  const std::vector<ReviewImage>& images() const { return images_; }  // session order
  std::size_t size() const { return images_.size(); }                 // images in the queue
  const ReviewImage* find(const std::string& id) const;               // nullptr: no findings for it
  std::size_t open_count() const;                                     // over every image
  std::size_t resolved_count() const;
  std::size_t images_open() const;  // images with open findings

  // The image's open findings, in order (none for an image not in the queue).
  std::vector<ReviewFinding> open_findings(const std::string& id) const;

  // The session position of the first image with open findings; of the next after the current
  // image (or the previous before it). None when there is none.
  std::optional<std::size_t> first_open() const;
  std::optional<std::size_t> next_open(const Session& session) const;
  std::optional<std::size_t> previous_open(const Session& session) const;

  // Re-checks image `id` from its saved annotation file (nothing when there is none): resolves
  // the findings that are gone, opens again those that are back, adds the new ones (an image not
  // in the queue joins it when it has some). Returns the image's open findings after it.
  std::size_t recheck(const Session& session, const std::string& id);

 private:
  std::vector<ReviewImage> images_;
  std::vector<std::string> notes_;
};

// Session::save() with the saved images re-checked (queue may be null: a plain save). Returns
// what save() returns.
std::size_t save_and_recheck(Session& session, ReviewQueue* queue);

// "unknown-class object 4: class 'spoon' is not in the class list" (no " object K" without one).
std::string describe(const ReviewFinding& finding);
// What `next-finding` prints: "00003: 2 open: CODE object K: MESSAGE; CODE: MESSAGE".
std::string open_findings_line(const ReviewQueue& queue, const std::string& id);
// What `findings` prints: "00003: 2 findings, 1 open", then one line per finding,
// "  open: ...", "  resolved: ..." (" (new)" after the state of one a re-check added).
std::vector<std::string> findings_lines(const ReviewQueue& queue, const std::string& id);

}  // namespace vmrd::annotator

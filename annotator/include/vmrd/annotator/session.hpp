// The annotation session: everything the annotator's window and script mode do, as a library
// with no UI. One Session edits one dataset folder (ROOT/Annotations, ROOT/JPEGImages), one image
// at a time, with unlimited undo and redo per image, atomic saves and a recovery journal.
//
// Conventions (those of vmrd/types.hpp):
// - Boxes are 1-based inclusive pixels; a box must lie inside the image (1..width, 1..height)
//   with xmin <= xmax and ymin <= ymax.
// - Objects are named by their node index (`<index>`), never by their position in the file.
//   A new object gets the largest index in the image plus one (1 in an empty image).
// - link(child, parent) means "child rests on parent": parent joins child's <father> list and
//   child joins parent's <children> list. Both lists are always written on both sides.
// - The class list is ROOT/classes.txt, else the 31 VMRD classes. It changes only through
//   add_class (written to ROOT/classes.txt on save); a class name not in the list is refused.
// - "Verified" is the attribute verified="yes" on <annotation>, as LabelImg writes it.
//
// Errors: an operation that cannot be done throws Refused with a message for the user (the
// window shows it on the status line; script mode prints it) and changes nothing. Bad files
// throw vmrd::ParseError (file, line, column) from the call that first needs them.
//
// One session per dataset: a session takes the lock ROOT/.vmrd-annotate/lock (flock, released
// with the process however it ends) before it reads or removes anything, with or without a
// journal, and a second session on the folder is refused (SessionLocked). Saves go through names
// of the session's own (`.<file>.vmrd-annotate` beside the file, renamed over it), so that a
// session removes what a dead session left of its saves and never touches another program's
// temporaries (`vmrd fix --in-place` writing `.<file>.tmp.XXXXXX` at the same time).
//
// Recovery journal: ROOT/.vmrd-annotate/journal/<id>.xml holds the unsaved state of each image
// with unsaved changes (written atomically on switching images, every `autosave_interval`
// while there are changes, and on close). save() writes the annotation file atomically, then
// removes its journal entry, so a crash at any point leaves either the old or the new
// annotation file, whole, and the last journalled edits. On open, entries equal to the saved
// files are dropped; the others are offered through recovery() and restore() / discard().
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vmrd/types.hpp"

namespace vmrd::annotator {

// An operation that was refused; the message says why, for the user.
class Refused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by Session's constructor when another session holds the dataset's lock:
// "ROOT: another vmrd annotate session (pid 1234) has this dataset open".
class SessionLocked : public std::runtime_error {
 public:
  SessionLocked(const std::string& message, long holder)
      : std::runtime_error(message), holder_(holder) {}
  long holder() const { return holder_; }  // the holder's pid, 0 when unknown

 private:
  long holder_;
};

struct SessionOptions {
  // Journal unsaved changes at most this long after they were made (tick() checks; 0: after
  // every change). Switching images and close() journal at once whatever this is.
  std::chrono::milliseconds autosave_interval{std::chrono::seconds(30)};
  bool journal = true;  // false: no recovery journal (the lock is taken all the same)
};

// One image's unsaved edits found in the journal when the session opened.
struct RecoveredImage {
  std::string id;
  std::filesystem::path journal_file;
  Annotation annotation;  // as journalled
  bool had_file = false;  // whether ROOT/Annotations/<id>.xml exists
};

class Session {
 public:
  // Opens ROOT without reading any annotation or image: takes the lock, lists the ids of
  // Annotations/*.xml and of the images the toolkit reads, JPEGImages/<id>.jpg (vmrd::image_id;
  // an image without an annotation starts empty; an annotation without an image is listed too),
  // sorted, and the class list. The first image is current. Throws SessionLocked when another
  // session has ROOT open, std::runtime_error when ROOT is not a folder, has neither
  // Annotations nor JPEGImages or the lock cannot be created, vmrd::ParseError for a bad
  // classes.txt.
  explicit Session(const std::filesystem::path& root, SessionOptions options = {});
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;

  const std::filesystem::path& root() const;
  // The files of JPEGImages/ that are not images of the dataset (not <id>.jpg: "00004.png",
  // "00005.jpeg"; a folder gets a "/"), sorted; hidden files are not named.
  const std::vector<std::string>& skipped_images() const;

  // Images.
  std::size_t size() const;                    // number of images
  const std::string& id(std::size_t i) const;  // the i-th id (sorted)
  std::size_t position() const;                // the current image's position
  const std::string& current_id() const;
  std::optional<std::size_t> find(const std::string& id) const;
  // Switching journals the current image's unsaved changes first. go_to refuses a position or
  // id that is not there; next/prev refuse past the ends ("already at the last image").
  void go_to(std::size_t i);
  void go_to(const std::string& id);
  void next();
  void prev();
  std::filesystem::path image_file() const;  // of the current image (may not exist)

  // The current image's annotation (read on first visit; a new one, sized from the image's
  // header, when there is no file). Throws vmrd::ParseError for an unreadable file.
  const Annotation& annotation() const;

  // Classes.
  const std::vector<std::string>& classes() const;
  bool classes_changed() const;  // added since the last save
  // Appends a class (refused when empty, or already there as compared by class_key).
  void add_class(const std::string& name);

  // Edits of the current image; each is one undo step. Indices are node indices.
  int add_box(const std::string& class_name, const Box& box);  // returns the new index
  void set_class(int index, const std::string& class_name);    // the list's spelling is kept
  void move(int index, double dx, double dy);
  void resize(int index, const Box& box);
  void remove(int index);  // also removes the index from the other objects' relation lists
  // "child rests on parent". Refused for an unknown index, an object on itself, a link that is
  // already there, or one that would close a cycle (the message names it: "3 cannot rest on 1:
  // that would make the cycle 1 -> 3 -> 1").
  void link(int child, int parent);
  void unlink(int child, int parent);  // refused when child does not rest on parent
  void set_verified(bool verified);
  bool verified() const;
  // An object's <difficult> (0 or 1) and <truncated> (written 0 or 1).
  void set_difficult(int index, bool difficult);
  void set_truncated(int index, bool truncated);
  // A copy of an object (class, box, difficult, truncated, pose, unknown elements; no
  // relations) moved kDuplicateOffset pixels right and down, less where the image ends; returns
  // its index (the largest plus one).
  static constexpr double kDuplicateOffset = 10;
  int duplicate(int index);
  // The previous image's objects (in its current, maybe unsaved, state) added to this one, as one
  // undo step: boxes, classes and the relations among them, under new indices (after this
  // image's largest, in the previous image's order); returns them. Boxes are cut to this image
  // where it is smaller. Refused at the first image, when the previous image has no objects, or
  // when a box lies wholly outside this image.
  std::vector<int> copy_previous();
  // The position of the next image after the current one that is not marked verified (reading
  // annotations as it goes), or none.
  std::optional<std::size_t> next_unverified() const;

  // Undo and redo of the current image's edits, without limit, across saves and image switches.
  bool can_undo() const;
  bool can_redo() const;
  void undo();  // refused when there is nothing to undo
  void redo();

  // Unsaved changes.
  bool modified() const;                          // the current image differs from its file
  std::vector<std::string> modified_ids() const;  // every image that differs, sorted
  // Writes every modified annotation (and classes.txt when classes were added) atomically and
  // drops their journal entries. Returns the number of annotation files written.
  std::size_t save();
  // Journals the modified images now.
  void write_journal();
  // Called by the window's loop and by script mode after each command: journals when changes
  // are older than autosave_interval. Returns true when it journalled.
  bool tick();
  // Ends the session: journals what is unsaved (unless `discard`, which drops those edits and
  // their journal entries) and releases the lock. After it, edits, save() and discard() are
  // refused ("the session has ended"). The destructor does close(false) if close was not called.
  void close(bool discard = false);

  // Recovery: the journal entries found on open that differ from the saved files.
  const std::vector<RecoveredImage>& recovery() const;
  // Makes the recovered edits the images' current (unsaved) state: undo goes back to the file.
  void restore();
  // Drops the recovered edits and their journal entries.
  void discard();

  // Writes the training tensors of the saved dataset (vmrd::export_tensors, every annotation).
  // Refused while there are unsaved changes ("save first").
  void export_tensors(const std::filesystem::path& output, int size = 300, bool force = false);

  // Called after every change of the session's state (edits, undo, switching, saves), for the
  // window to redraw.
  void on_change(std::function<void()> callback);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What the window and script mode say about session.skipped_images(): "3 images skipped: only
// JPEGImages/<id>.jpg are read (00004.png, 00005.jpeg, 00006.JPG)" (the first 10 named, then
// "..."), or "" when none was skipped.
std::string skipped_images_note(const Session& session);

}  // namespace vmrd::annotator

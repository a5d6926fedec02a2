// What makes labelling in the window fast, as a library with no UI (the window uses it, the tests
// drive it): prefix completion for the prompts, the class hotlist (keys 1-9) and the sticky class
// of new boxes.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vmrd/annotator/session.hpp"

namespace vmrd::annotator {

// The first class of `classes` (in list order) whose class_key starts with class_key(typed), in
// the list's spelling; none when `typed` is blank or no class starts with it.
std::optional<std::string> complete_class(const std::vector<std::string>& classes,
                                          const std::string& typed);

// The first of the session's ids (sorted) that starts with `typed` (compared exactly); none when
// `typed` is empty or no id starts with it.
std::optional<std::string> complete_id(const Session& session, const std::string& typed);

// At most this many classes in a hotlist: keys 1 to 9.
inline constexpr std::size_t kMaxHotlist = 9;

// A hotlist from "pen,cup, mobile phone" (comma-separated; blanks around names ignored; empty
// items skipped), each name compared with class_key against `classes` and returned in the list's
// spelling. Throws std::invalid_argument naming the first class not in the list ("the hotlist's
// class \"spoon\" is not in the class list"), a class listed twice, or more than 9 classes.
std::vector<std::string> parse_hotlist(const std::string& text,
                                       const std::vector<std::string>& classes);

// ROOT/.vmrd-annotate/hotlist.txt: the remembered hotlist, one class per line.
std::filesystem::path hotlist_file(const std::filesystem::path& root);
// The remembered hotlist of `root`, checked as parse_hotlist does; empty when there is no file.
// A file naming a class no longer in the list is dropped (empty), not an error.
std::vector<std::string> read_hotlist(const std::filesystem::path& root,
                                      const std::vector<std::string>& classes);
// Remembers `hotlist` (written with write_file_atomic; ROOT/.vmrd-annotate is created).
void write_hotlist(const std::filesystem::path& root, const std::vector<std::string>& hotlist);

// The status line's view of a hotlist: "1 pen  2 cup" ("" when empty).
std::string hotlist_text(const std::vector<std::string>& hotlist);

// The sticky class: a new box takes the last class used (chosen for a box, set with `c` or a
// hotlist key) without asking; only while no class was used yet is the class prompt shown.
class StickyClass {
 public:
  void use(const std::string& class_name) { last_ = class_name; }
  // The class a new box gets without the prompt, if any.
  const std::optional<std::string>& for_new_box() const { return last_; }

 private:
  std::optional<std::string> last_;
};

}  // namespace vmrd::annotator

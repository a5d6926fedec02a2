#include "vmrd/classes.hpp"

#include <set>

#include "text.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {

const std::vector<std::string>& vmrd_classes() {
  static const std::vector<std::string> classes = {"box",
                                                   "banana",
                                                   "notebook",
                                                   "screwdriver",
                                                   "toothpaste",
                                                   "apple",
                                                   "stapler",
                                                   "mobile phone",
                                                   "bottle",
                                                   "pen",
                                                   "mouse",
                                                   "umbrella",
                                                   "remote controller",
                                                   "cans",
                                                   "tape",
                                                   "knife",
                                                   "wrench",
                                                   "cup",
                                                   "charger",
                                                   "badminton",
                                                   "wallet",
                                                   "wrist developer",
                                                   "glasses",
                                                   "pliers",
                                                   "headset",
                                                   "toothbrush",
                                                   "card",
                                                   "paper",
                                                   "towel",
                                                   "shaver",
                                                   "watch"};
  return classes;
}

std::string class_key(std::string_view name) {
  std::string key(detail::trim(name));
  for (char& c : key) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return key;
}

std::vector<std::string> read_class_file(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  std::vector<std::string> classes;
  std::set<std::string> seen;
  int blank_line = 0;
  detail::for_each_line(text, [&](int line, std::string_view content) {
    std::string_view name = detail::trim(content);
    if (name.empty()) {
      if (blank_line == 0) blank_line = line;
      return;
    }
    if (blank_line != 0) throw ParseError(path.string(), blank_line, 1, "blank line in class list");
    std::string key = class_key(name);
    if (!seen.insert(key).second) {
      throw ParseError(path.string(), line, 1, "class '" + std::string(name) + "' named twice");
    }
    classes.emplace_back(name);
  });
  if (classes.empty()) throw ParseError(path.string(), 0, 0, "class list is empty");
  return classes;
}

std::vector<std::string> load_class_list(const std::filesystem::path& root, bool* from_file) {
  const std::filesystem::path file = root / "classes.txt";
  std::error_code ec;
  const bool exists = std::filesystem::exists(file, ec);
  if (from_file) *from_file = exists;
  return exists ? read_class_file(file) : vmrd_classes();
}

int class_position(const std::vector<std::string>& classes, std::string_view name) {
  const std::string key = class_key(name);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (class_key(classes[i]) == key) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace vmrd

// Prompt completion, the class hotlist and the sticky class (labeling.hpp).
#include "vmrd/annotator/labeling.hpp"

#include <stdexcept>

#include "vmrd/classes.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd::annotator {

namespace fs = std::filesystem;

std::optional<std::string> complete_class(const std::vector<std::string>& classes,
                                          const std::string& typed) {
  const std::string key = class_key(typed);
  if (key.empty()) return std::nullopt;
  for (const std::string& c : classes) {
    if (class_key(c).rfind(key, 0) == 0) return c;
  }
  return std::nullopt;
}

std::optional<std::string> complete_id(const Session& session, const std::string& typed) {
  if (typed.empty()) return std::nullopt;
  for (std::size_t i = 0; i < session.size(); ++i) {
    if (session.id(i).rfind(typed, 0) == 0) return session.id(i);
  }
  return std::nullopt;
}

namespace {

std::vector<std::string> parse_items(const std::string& text, char separator,
                                     const std::vector<std::string>& classes) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(separator, start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    if (class_key(item).empty()) continue;
    const int p = class_position(classes, item);
    if (p < 0) {
      const std::size_t first = item.find_first_not_of(" \t\r");
      const std::size_t last = item.find_last_not_of(" \t\r");
      throw std::invalid_argument("the hotlist's class \"" + item.substr(first, last - first + 1) +
                                  "\" is not in the class list");
    }
    const std::string& name = classes[static_cast<std::size_t>(p)];
    if (class_position(out, name) >= 0) {
      throw std::invalid_argument("the hotlist names \"" + name + "\" twice");
    }
    out.push_back(name);
  }
  if (out.size() > kMaxHotlist) {
    throw std::invalid_argument("the hotlist has " + std::to_string(out.size()) +
                                " classes: at most 9 (keys 1 to 9)");
  }
  return out;
}

}  // namespace

std::vector<std::string> parse_hotlist(const std::string& text,
                                       const std::vector<std::string>& classes) {
  return parse_items(text, ',', classes);
}

fs::path hotlist_file(const fs::path& root) {
  return root / ".vmrd-annotate" / "hotlist.txt";
}

std::vector<std::string> read_hotlist(const fs::path& root,
                                      const std::vector<std::string>& classes) {
  const fs::path file = hotlist_file(root);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return {};
  try {
    return parse_items(read_file(file), '\n', classes);
  } catch (const std::invalid_argument&) {
    return {};
  }
}

void write_hotlist(const fs::path& root, const std::vector<std::string>& hotlist) {
  std::string text;
  for (const std::string& c : hotlist) text += c + "\n";
  fs::create_directories(hotlist_file(root).parent_path());
  write_file_atomic(hotlist_file(root), text);
}

std::string hotlist_text(const std::vector<std::string>& hotlist) {
  std::string s;
  for (std::size_t k = 0; k < hotlist.size(); ++k) {
    s += (k ? "  " : "") + std::to_string(k + 1) + " " + hotlist[k];
  }
  return s;
}

}  // namespace vmrd::annotator

// The window's quick labelling: sticky class, hotlist, nudge, jump (window_labeling.hpp).
#include "window_labeling.hpp"

#include <exception>

#include <opencv2/imgcodecs.hpp>

#include "vmrd/annotator/keymap.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/number.hpp"

namespace vmrd::annotator::window_detail {

std::vector<std::string> class_candidates(const std::vector<std::string>& classes,
                                          const std::string& typed_text) {
  const std::string typed = class_key(typed_text);
  if (typed.empty()) return classes;
  std::vector<std::string> starts, contains;
  for (const std::string& c : classes) {
    const std::string key = class_key(c);
    const auto at = key.find(typed);
    if (at == 0) {
      starts.push_back(c);
    } else if (at != std::string::npos) {
      contains.push_back(c);
    }
  }
  starts.insert(starts.end(), contains.begin(), contains.end());
  return starts;
}

std::string class_prompt_text(const std::vector<std::string>& list, const std::string& typed,
                              std::size_t choice_at) {
  std::string s = "class: " + typed + "_  ";
  if (list.empty()) return s + " no class matches (n adds one; Backspace, Esc)";
  const std::size_t choice = choice_at % list.size();
  // The choice and its neighbours, as many as fit.
  const std::size_t first = choice >= 2 ? choice - 2 : 0;
  for (std::size_t k = first; k < list.size() && k < first + 7; ++k) {
    s += k == choice ? " [" + list[k] + "]" : "  " + list[k] + " ";
  }
  if (first + 7 < list.size()) s += " ...";
  return s + "   (type to filter, Tab: complete, Left/Right, Enter, Esc)";
}

std::string join_ids(const std::vector<RecoveredImage>& images) {
  std::string s;
  for (std::size_t k = 0; k < images.size() && k < 5; ++k) {
    if (k) s += ", ";
    s += images[k].id;
  }
  if (images.size() > 5) s += ", ...";
  return s;
}

Said write_screenshot(const cv::Mat& shown, const std::filesystem::path& dir,
                      const std::string& id) {
  namespace fs = std::filesystem;
  fs::path file = dir / ("vmrd-annotate-" + id + ".png");
  std::error_code ec;
  for (int k = 2; fs::exists(file, ec); ++k) {
    file = dir / ("vmrd-annotate-" + id + "-" + std::to_string(k) + ".png");
  }
  bool ok = false;
  try {
    ok = cv::imwrite(file.string(), shown);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (ok) return {"wrote " + file.string()};
  return {"cannot write " + file.string(), true};
}

Said QuickLabel::hotkey(int k, const std::optional<int>& selected) {
  if (k < 1 || static_cast<std::size_t>(k) > hotlist_.size()) {
    return {"no class on key " + std::to_string(k) +
                (hotlist_.empty() ? std::string(" (vmrd annotate ROOT --classes-hotlist pen,cup)")
                                  : " (hotlist " + hotlist_text(hotlist_) + ")"),
            true};
  }
  const std::string& name = hotlist_[static_cast<std::size_t>(k - 1)];
  if (!selected) {
    sticky_.use(name);
    return {"the next box is a " + name};
  }
  try {
    session_.set_class(*selected, name);
  } catch (const std::exception& e) {
    return {e.what(), true};
  }
  sticky_.use(name);
  return {std::to_string(*selected) + " is now " + name};
}

Said QuickLabel::nudge(int index, int key) {
  const double step = (key & kShift) ? 10 : 1;
  double dx = 0, dy = 0;
  switch (key & ~kShift) {
    case keys::left:
      dx = -step;
      break;
    case keys::right:
      dx = step;
      break;
    case keys::up:
      dy = -step;
      break;
    case keys::down:
      dy = step;
      break;
    default:
      return {};
  }
  try {
    session_.move(index, dx, dy);
  } catch (const std::exception& e) {
    return {e.what(), true};
  }
  return {"moved " + std::to_string(index) + " by (" + format_number(dx) + ", " +
          format_number(dy) + ")"};
}

Said QuickLabel::jump(const std::string& typed) {
  try {
    session_.go_to(typed);
  } catch (const std::exception& e) {
    return {e.what(), true};
  }
  return {"went to " + typed};
}

std::string QuickLabel::status() const {
  std::string s;
  if (sticky()) s = "next box: " + *sticky();
  if (!hotlist_.empty())
    s += (s.empty() ? "" : "  ") + std::string("hotlist ") + hotlist_text(hotlist_);
  return s;
}

}  // namespace vmrd::annotator::window_detail

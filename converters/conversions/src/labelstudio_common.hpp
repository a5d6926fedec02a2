// What the Label Studio writer (labelstudio.cpp) and reader (labelstudio_read.cpp) share: the
// boxes in percent of the image size (labelstudio.hpp) and the text the JSON and the labeling
// config can hold.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>

#include "vmrd/classes.hpp"
#include "vmrd/types.hpp"
#include "vmrd/utf8.hpp"

namespace vmrd::labelstudio_detail {

constexpr const char* kRestsOn = "rests on";
constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD

struct Percent {
  double x = 0, y = 0, width = 0, height = 0;
};

inline Percent to_percent(const Box& b, double w, double h) {
  return {100 * (b.xmin - 1) / w, 100 * (b.ymin - 1) / h, 100 * (b.xmax - b.xmin + 1) / w,
          100 * (b.ymax - b.ymin + 1) / h};
}

// A pixel edge: within 1e-6 of a whole number, that number (percent arithmetic is not exact).
inline double pixel_edge(double v) {
  const double r = std::round(v);
  return std::fabs(v - r) <= 1e-6 ? r : v;
}

inline Box from_percent(const Percent& p, double w, double h) {
  return {pixel_edge(p.x * w / 100) + 1, pixel_edge(p.y * h / 100) + 1,
          pixel_edge((p.x + p.width) * w / 100), pixel_edge((p.y + p.height) * h / 100)};
}

inline bool near(double a, double b) {
  return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b));
}

// `s` as JSON can hold it: each byte that is not part of a valid UTF-8 sequence as U+FFFD.
inline std::string valid_utf8(std::string_view s, bool* replaced = nullptr) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t k = 0; k < s.size();) {
    const std::size_t n = utf8_sequence_length(s, k);
    if (n == 0) {
      out += kReplacement;
      ++k;
      if (replaced) *replaced = true;
    } else {
      out.append(s.substr(k, n));
      k += n;
    }
  }
  return out;
}

// The label of a class, the same in the tasks and the config: valid UTF-8, and U+FFFD for the
// control characters that XML cannot hold (tab and line ends it can, as character references).
inline std::string label_of(std::string_view name) {
  std::string out;
  for (char c : valid_utf8(name)) {
    const auto u = static_cast<unsigned char>(c);
    out += u < 0x20 && c != '\t' && c != '\n' && c != '\r' ? std::string(kReplacement)
                                                           : std::string(1, c);
  }
  return out;
}

// An image id that can name Annotations/<id>.xml and a line of a split list.
inline bool usable_id(std::string_view id) {
  if (id.empty() || id == "." || id == "..") return false;
  for (char c : id) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '/' || c == '\\' || u <= ' ' || u == 0x7f) return false;
  }
  return true;
}

// A class name that classes.txt can hold.
inline bool usable_class(std::string_view name) {
  if (class_key(name).empty()) return false;
  return name.find_first_of(std::string_view("\n\r\0", 3)) == std::string_view::npos;
}

}  // namespace vmrd::labelstudio_detail

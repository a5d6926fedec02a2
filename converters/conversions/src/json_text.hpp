// JSON as the converters read and write it.
// - json_number: a coordinate as the JSON writers (COCO, scene graphs) write it: integral values
//   as JSON integers, so that files read as COCO's usual integers, others as doubles (nlohmann
//   writes the shortest form that reads back exactly).
// - parse_json_text: parses a whole file's text; any nlohmann error becomes a ParseError with the
//   file, line and column, so that no reader can let a library exception escape.
// - indexed: an entry's name in the readers' errors, "annotations[17]".
// - relative_to: a picture's path as the writers (COCO, Label Studio) put it in the file.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "vmrd/error.hpp"

namespace vmrd {

inline std::string indexed(std::string_view name, std::size_t k) {
  return std::string(name) + "[" + std::to_string(k) + "]";
}

// The path of `file` relative to `folder` (symbolic links resolved, so that ".." means what the
// file system makes of it); `file` absolute when the two share no folder but the root (or there
// is no relative path).
inline std::filesystem::path relative_to(const std::filesystem::path& file,
                                         const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path f = fs::weakly_canonical(fs::absolute(file), ec);
  const fs::path d = fs::weakly_canonical(fs::absolute(folder), ec);
  auto fi = f.begin(), di = d.begin();
  if (fi == f.end() || di == d.end() || *fi != *di) return f;      // another root
  if (++fi == f.end() || ++di == d.end() || *fi != *di) return f;  // only the root in common
  const fs::path rel = f.lexically_relative(d);
  return rel.empty() ? f : rel;
}

inline nlohmann::json json_number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9007199254740992.0) {
    return nlohmann::json(static_cast<std::int64_t>(v));
  }
  return nlohmann::json(v);
}

// Json is nlohmann::json or nlohmann::ordered_json.
template <class Json>
Json parse_json_text(std::string_view text, const std::string& source) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the count of bytes read, the offending one included.
    const TextPosition at = position_of(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    const std::size_t column = what.find("column ");
    const std::size_t colon =
        column == std::string::npos ? what.find("] ") : what.find(": ", column);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw ParseError(source, at.line, at.column, "not valid JSON: " + what);
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double: "[json.exception.out_of_range.406] number overflow
    // parsing '1e999'". The parser gives no position; the number's first occurrence is it.
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    TextPosition at{0, 0};
    const std::size_t open = what.find('\'');
    const std::size_t close = what.rfind('\'');
    if (open != std::string::npos && close > open + 1) {
      const std::size_t found = text.find(what.substr(open + 1, close - open - 1));
      if (found != std::string_view::npos) at = position_of(text, found);
    }
    throw ParseError(source, at.line, at.column, "not valid JSON: " + what);
  }
}

}  // namespace vmrd

// JSON as the converters read and write it.
// - json_number: a coordinate as the JSON writers (COCO, scene graphs) write it: integral values
//   as JSON integers, so that files read as COCO's usual integers, others as doubles (nlohmann
//   writes the shortest form that reads back exactly).
// - parse_json_text: parses a whole file's text; any nlohmann error becomes a ParseError with the
//   file, line and column, so that no reader can let a library exception escape.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "vmrd/error.hpp"

namespace vmrd {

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

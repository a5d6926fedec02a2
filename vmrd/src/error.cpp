#include "vmrd/error.hpp"

#include <algorithm>

namespace vmrd {

namespace {
std::string format_message(const std::string& path, int line, int column, const std::string& what) {
  if (line <= 0) return path + ": " + what;
  return path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what;
}
}  // namespace

ParseError::ParseError(std::string path, int line, int column, std::string what)
    : std::runtime_error(format_message(path, line, column, what)),
      path_(std::move(path)),
      line_(line),
      column_(column),
      reason_(std::move(what)) {}

TextPosition position_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  TextPosition pos;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++pos.line;
      line_start = i + 1;
    }
  }
  pos.column = static_cast<int>(offset - line_start) + 1;
  return pos;
}

std::string in_quotes(std::string_view s) {
  return "\"" + std::string(s) + "\"";
}

}  // namespace vmrd

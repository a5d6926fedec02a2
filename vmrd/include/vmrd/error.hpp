// Errors in input data: an exception whose message reads like a compiler's,
// `path:line:col: what is wrong` (line and column 1-based; both omitted when the problem is the
// file as a whole, e.g. it cannot be opened).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vmrd {

class ParseError : public std::runtime_error {
 public:
  ParseError(std::string path, int line, int column, std::string what);
  const std::string& path() const { return path_; }
  int line() const { return line_; }      // 0 when the error is not at a position
  int column() const { return column_; }  // 0 when the error is not at a position
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  int line_;
  int column_;
  std::string reason_;
};

// 1-based line and column of a byte offset in `text` (the column counts bytes).
struct TextPosition {
  int line = 1;
  int column = 1;
};
TextPosition position_of(std::string_view text, std::size_t offset);

// `s` between double quotes, as messages name a value: "pen". Nothing is escaped (messages that
// quote JSON text use vmrd::json_string, vmrd/json_text.hpp).
std::string in_quotes(std::string_view s);

}  // namespace vmrd

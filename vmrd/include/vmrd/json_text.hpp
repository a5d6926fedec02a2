// JSON text written by hand, for the `--json` output that the libraries build (validate, stats):
// vmrd::core depends on the standard library and pugixml only, so it cannot use nlohmann_json,
// and this writes exactly what the commands printed with nlohmann's dump(2) after
// escape_invalid_utf8 on every string (apps/common/json_output.hpp): the same bytes.
//
// Every string, keys included, goes out with each byte that is not part of a valid UTF-8
// sequence written as `\xFF` (vmrd/utf8.hpp), then with ", \ and the control characters escaped
// as nlohmann does (\b \t \n \f \r, the others \u00hh), every other byte as it is.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vmrd {

// `s` as a JSON string, quotes included: "pen\\xFF" for the bytes pen, 0xFF.
std::string json_string(std::string_view s);

// The JSON array of `items` (each JSON text) as dump(2) writes it: "[]" when empty, otherwise one
// item a line, indented by two spaces (the lines of a nested value too).
std::string json_array(const std::vector<std::string>& items);

// A JSON object's members in order, as nlohmann::ordered_json keeps them: a key set again keeps
// its place and takes the new value. Written as dump(2) writes it (like json_array); a key that
// is the same as an earlier one once escaped also keeps the earlier one's place and replaces its
// value, as escaping the keys of an ordered_json does.
class JsonObject {
 public:
  // Sets `key` to `value`, which is JSON text (json_string, std::to_string, "null", ...).
  JsonObject& set(std::string_view key, std::string value);
  std::string text() const;

 private:
  std::vector<std::pair<std::string, std::string>> members_;  // key as given, value as JSON
  std::map<std::string, std::size_t> position_;               // key -> its place in members_
};

}  // namespace vmrd

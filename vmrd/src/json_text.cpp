#include "vmrd/json_text.hpp"

#include <cstdio>
#include <map>

#include "vmrd/utf8.hpp"

namespace vmrd {

namespace {

// `text` with two spaces after each line break, for a value nested one level deeper (a JSON
// string holds no raw line break, so every one is between lines of the layout).
std::string indented(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    out += c;
    if (c == '\n') out += "  ";
  }
  return out;
}

// "{...}" or "[...]" of `lines` (each a member or item, JSON text), as dump(2) writes it.
std::string block(char open, char close, const std::vector<std::string>& lines) {
  if (lines.empty()) return std::string{open, close};
  std::string out(1, open);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    out += k == 0 ? "\n  " : ",\n  ";
    out += indented(lines[k]);
  }
  out += '\n';
  out += close;
  return out;
}

}  // namespace

std::string json_string(std::string_view s) {
  const std::string text = escape_invalid_utf8(s);
  std::string out = "\"";
  out.reserve(text.size() + 2);
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (byte) {
      case 0x08:
        out += "\\b";
        break;
      case 0x09:
        out += "\\t";
        break;
      case 0x0A:
        out += "\\n";
        break;
      case 0x0C:
        out += "\\f";
        break;
      case 0x0D:
        out += "\\r";
        break;
      case 0x22:
        out += "\\\"";
        break;
      case 0x5C:
        out += "\\\\";
        break;
      default:
        if (byte <= 0x1F) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(byte));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

std::string json_array(const std::vector<std::string>& items) {
  return block('[', ']', items);
}

JsonObject& JsonObject::set(std::string_view key, std::string value) {
  auto [it, inserted] = position_.emplace(std::string(key), members_.size());
  if (inserted) {
    members_.emplace_back(std::string(key), std::move(value));
  } else {
    members_[it->second].second = std::move(value);
  }
  return *this;
}

std::string JsonObject::text() const {
  // The keys escaped, in order; one that escapes to an earlier one's text replaces its value.
  std::vector<std::pair<std::string, std::string>> escaped;
  std::map<std::string, std::size_t> position;
  for (const auto& [key, value] : members_) {
    auto [it, inserted] = position.emplace(json_string(key), escaped.size());
    if (inserted) {
      escaped.emplace_back(it->first, value);
    } else {
      escaped[it->second].second = value;
    }
  }
  std::vector<std::string> lines;
  lines.reserve(escaped.size());
  for (const auto& [k, v] : escaped) lines.push_back(k + ": " + v);
  return block('{', '}', lines);
}

}  // namespace vmrd

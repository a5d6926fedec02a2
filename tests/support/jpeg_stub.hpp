// The smallest file that reads as a JPEG of a given size: SOI and a baseline frame header, no
// image data. Enough for header checks; not decodable.
#pragma once

#include <string>

namespace vmrd::testing {

inline std::string jpeg_header_stub(int width, int height, std::size_t padding = 0) {
  std::string s = {'\xFF', '\xD8', '\xFF', '\xC0', '\x00', '\x11', '\x08'};
  s += static_cast<char>(height >> 8);
  s += static_cast<char>(height & 0xFF);
  s += static_cast<char>(width >> 8);
  s += static_cast<char>(width & 0xFF);
  s += '\x03';
  s += std::string(9, '\0');
  s += std::string(padding, '\0');
  s += "\xFF\xD9";
  return s;
}

}  // namespace vmrd::testing

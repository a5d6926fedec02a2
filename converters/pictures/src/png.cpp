#include "vmrd/pictures/png.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cctype>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "vmrd/file_io.hpp"

namespace vmrd {

void write_png(const std::filesystem::path& path, const cv::Mat& picture) {
  std::vector<unsigned char> png;
  bool encoded = false;
  try {
    encoded =
        !picture.empty() && cv::imencode(".png", picture, png, {cv::IMWRITE_PNG_COMPRESSION, 9});
  } catch (const cv::Exception&) {
    encoded = false;  // e.g. a picture too large for PNG
  }
  if (!encoded) {
    throw std::runtime_error(path.string() + ": cannot encode the picture as PNG");
  }
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

void check_png_name(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".png") {
    throw std::invalid_argument(path.string() + ": the picture is a PNG file: name it FILE.png");
  }
}

}  // namespace vmrd

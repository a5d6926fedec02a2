#include "vmrd/image_header.hpp"

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {
namespace {

std::string bytes(std::initializer_list<int> b) {
  std::string s;
  for (int c : b) s += static_cast<char>(c);
  return s;
}

// A JPEG made of SOI, an APP1 segment of `app_size` bytes, and a baseline frame header.
std::string jpeg(int width, int height, std::size_t app_size) {
  std::string s = bytes({0xFF, 0xD8, 0xFF, 0xE1});
  const std::size_t len = app_size + 2;
  s += static_cast<char>(len >> 8);
  s += static_cast<char>(len & 0xFF);
  s += std::string(app_size, 'x');
  s += bytes(
      {0xFF, 0xC0, 0x00, 0x11, 0x08, height >> 8, height & 0xFF, width >> 8, width & 0xFF, 3});
  s += std::string(9, '\0');
  return s;
}

std::string header_error_of(const std::string& data) {
  try {
    parse_image_header(data, "i.jpg");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ImageHeader, SampleJpegs) {
  const auto root = testing::test_data_dir() / "sample";
  for (const std::string& id : list_annotation_ids(root)) {
    EXPECT_EQ(read_image_header(image_path(root, id)), (ImageHeader{"jpeg", 640, 480, 3})) << id;
  }
}

TEST(ImageHeader, JpegWithLargeSegmentsBeforeTheFrame) {
  testing::TempDir dir;
  for (std::size_t app : {0u, 100u, 4090u, 4096u, 10000u, 65000u}) {
    testing::write_text(dir / "a.jpg", jpeg(1280, 960, app));
    EXPECT_EQ(read_image_header(dir / "a.jpg"), (ImageHeader{"jpeg", 1280, 960, 3})) << app;
    EXPECT_EQ(parse_image_header(jpeg(7, 9, app), "m.jpg"), (ImageHeader{"jpeg", 7, 9, 3}));
  }
}

TEST(ImageHeader, Png) {
  const std::string png = bytes({0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0,    13, 'I',
                                 'H',  'D', 'R', 0,   0,    2,    0x80, 0,    0, 1, 0xE0, 8,  2});
  EXPECT_EQ(parse_image_header(png, "a.png"), (ImageHeader{"png", 640, 480, 3}));
  EXPECT_EQ(header_error_of(png.substr(0, 20)), "i.jpg: truncated PNG: no IHDR");
}

TEST(ImageHeader, Errors) {
  EXPECT_EQ(header_error_of(""), "i.jpg: image file is empty");
  EXPECT_EQ(header_error_of("GIF89a..."), "i.jpg: not a JPEG or PNG image");
  EXPECT_EQ(header_error_of(jpeg(640, 480, 100).substr(0, 50)),
            "i.jpg: truncated JPEG: no frame header");
  EXPECT_EQ(
      header_error_of(bytes({0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x04, 0, 0, 0x12, 0x34, 0x56, 0x78})),
      "i.jpg: JPEG is corrupt: marker expected at byte 8");
  EXPECT_EQ(header_error_of(jpeg(0, 480, 10)), "i.jpg: JPEG frame header has a zero size");
  try {
    read_image_header("/nonexistent.jpg");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent.jpg: cannot read: No such file or directory");
  }
}

TEST(ImageHeader, ADirectoryIsSaidToBeOne) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "00001.jpg");
  try {
    read_image_header(dir / "00001.jpg");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "00001.jpg").string() + ": is a directory, not an image file");
  }
}

}  // namespace
}  // namespace vmrd

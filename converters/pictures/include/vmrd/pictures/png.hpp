// PNG files: every picture the project writes goes through write_png, and every command that
// takes the name of a picture to write checks it with check_png_name first.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>

namespace vmrd {

// Writes an 8-bit picture (1, 3 or 4 channels, BGR) to `path` as a PNG, atomically (the old file
// or the new one, never half of one). Throws std::runtime_error naming `path` when OpenCV cannot
// encode the picture or the file cannot be written. Every picture the project writes goes
// through it (render, stats --plot, training curves, reports).
void write_png(const std::filesystem::path& path, const cv::Mat& picture);

// Throws std::invalid_argument("<path>: the picture is a PNG file: name it FILE.png") when the
// extension of `path` is not .png (in any case: .PNG and .Png are fine).
void check_png_name(const std::filesystem::path& path);

}  // namespace vmrd

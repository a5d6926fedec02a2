// Training augmentation of an image and its boxes (no libtorch): photometric distortion,
// expansion onto a larger canvas, crops that keep every box, horizontal flip, and rotations by
// 90, 180 or 270 degrees. The geometric steps transform the boxes exactly; relations and classes
// do not change (a rotated stack is still a stack, and every box is kept).
//
// Boxes are normalised corner form (x0, y0, x1, y1) relative to the current image's width and
// height, with continuous edges: pixel column c spans [c, c + 1), so a box's normalised x0 is
// its left edge in pixels divided by the width (the tensor file's convention).
#pragma once

#include <array>
#include <random>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace vmrn {

using NormalisedBoxes = std::vector<std::array<float, 4>>;

struct AugmentOptions {
  bool photometric = true;     // brightness, contrast, saturation, hue, each with chance 0.5
  bool flip = true;            // horizontal flip with chance 0.5
  bool rotate = true;          // 0, 90, 180 or 270 degrees clockwise, equally likely
  double expand_chance = 0.5;  // place the image on a canvas up to max_expand times each side
  double max_expand = 2.0;
  double crop_chance = 0.5;  // crop to a window holding every box, sides >= min_crop of the image
  double min_crop = 0.5;
};

// Mirrors left and right: x -> 1 - x.
void flip_horizontal(cv::Mat& image, NormalisedBoxes& boxes);

// Rotates clockwise by `turns` quarter turns (any integer; taken modulo 4). One turn maps the
// point (x, y) of a W x H image to (H - y, x) of the H x W result: normalised,
// (x0, y0, x1, y1) -> (1 - y1, x0, 1 - y0, x1).
void rotate_quarter_turns(cv::Mat& image, NormalisedBoxes& boxes, int turns);

// Puts the image on a `canvas` (width x height, filled with `fill`) with its top-left pixel at
// (left, top). Throws std::invalid_argument when the image does not fit.
void expand(cv::Mat& image, NormalisedBoxes& boxes, cv::Size canvas, cv::Point top_left,
            const cv::Scalar& fill);

// Crops to `window` (pixels, inside the image; throws std::invalid_argument otherwise). Boxes
// are re-expressed in the window; they are not clamped.
void crop(cv::Mat& image, NormalisedBoxes& boxes, const cv::Rect& window);

// A random window of an image of `size` pixels holding every box (their parts inside the image),
// each side at least min_side times the image's (or what the boxes need).
cv::Rect random_window_keeping_boxes(cv::Size size, const NormalisedBoxes& boxes, double min_side,
                                     std::mt19937_64& rng);

// Random brightness (+-32), contrast (x 0.5..1.5), saturation (x 0.5..1.5) and hue (+-18
// degrees) changes of an 8-bit RGB image, each with chance 0.5.
void photometric_distort(cv::Mat& image, std::mt19937_64& rng);

// The whole chain on an 8-bit RGB image, in this order: photometric, expand (filled with the
// mean colour), crop, flip, rotate. The result has the size the chain gives it (the loader
// resizes it).
void augment(cv::Mat& image, NormalisedBoxes& boxes, const AugmentOptions& options,
             std::mt19937_64& rng);

}  // namespace vmrn

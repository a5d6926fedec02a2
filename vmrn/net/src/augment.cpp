#include "vmrn/net/augment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace vmrn {

namespace {

bool chance(std::mt19937_64& rng, double p) {
  return std::uniform_real_distribution<double>(0, 1)(rng) < p;
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

int uniform_int(std::mt19937_64& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

}  // namespace

void flip_horizontal(cv::Mat& image, NormalisedBoxes& boxes) {
  cv::Mat out;
  cv::flip(image, out, 1);
  image = out;
  for (auto& b : boxes) b = {1 - b[2], b[1], 1 - b[0], b[3]};
}

void rotate_quarter_turns(cv::Mat& image, NormalisedBoxes& boxes, int turns) {
  turns = ((turns % 4) + 4) % 4;
  for (int t = 0; t < turns; ++t) {
    cv::Mat out;
    cv::rotate(image, out, cv::ROTATE_90_CLOCKWISE);
    image = out;
    for (auto& b : boxes) b = {1 - b[3], b[0], 1 - b[1], b[2]};
  }
}

void expand(cv::Mat& image, NormalisedBoxes& boxes, cv::Size canvas, cv::Point top_left,
            const cv::Scalar& fill) {
  const int w = image.cols, h = image.rows;
  if (top_left.x < 0 || top_left.y < 0 || top_left.x + w > canvas.width ||
      top_left.y + h > canvas.height)
    throw std::invalid_argument("expand: the image does not fit on the canvas");
  cv::Mat out(canvas, image.type(), fill);
  image.copyTo(out(cv::Rect(top_left.x, top_left.y, w, h)));
  image = out;
  for (auto& b : boxes) {
    b = {static_cast<float>((double{b[0]} * w + top_left.x) / canvas.width),
         static_cast<float>((double{b[1]} * h + top_left.y) / canvas.height),
         static_cast<float>((double{b[2]} * w + top_left.x) / canvas.width),
         static_cast<float>((double{b[3]} * h + top_left.y) / canvas.height)};
  }
}

void crop(cv::Mat& image, NormalisedBoxes& boxes, const cv::Rect& window) {
  const int w = image.cols, h = image.rows;
  if (window.x < 0 || window.y < 0 || window.width < 1 || window.height < 1 ||
      window.x + window.width > w || window.y + window.height > h)
    throw std::invalid_argument("crop: the window is not inside the image");
  image = image(window).clone();
  for (auto& b : boxes) {
    b = {static_cast<float>((double{b[0]} * w - window.x) / window.width),
         static_cast<float>((double{b[1]} * h - window.y) / window.height),
         static_cast<float>((double{b[2]} * w - window.x) / window.width),
         static_cast<float>((double{b[3]} * h - window.y) / window.height)};
  }
}

cv::Rect random_window_keeping_boxes(cv::Size size, const NormalisedBoxes& boxes, double min_side,
                                     std::mt19937_64& rng) {
  // The pixels the boxes need, clamped to the image: [lo, hi) per axis.
  const auto axis = [&](int extent, int first, int last, double min_fraction) {
    int lo = extent, hi = 0;
    for (const auto& b : boxes) {
      lo = std::min(lo,
                    std::clamp(static_cast<int>(std::floor(double{b[first]} * extent)), 0, extent));
      hi = std::max(hi,
                    std::clamp(static_cast<int>(std::ceil(double{b[last]} * extent)), 0, extent));
    }
    const int need = std::max(hi - lo, 0);
    const int min_len = std::clamp(static_cast<int>(std::ceil(min_fraction * extent)), 1, extent);
    const int len = uniform_int(rng, std::max(need, min_len), extent);
    const int start_lo = std::max(0, hi - len), start_hi = std::min(lo, extent - len);
    return std::pair<int, int>{uniform_int(rng, start_lo, std::max(start_lo, start_hi)), len};
  };
  const auto [x, w] = axis(size.width, 0, 2, min_side);
  const auto [y, h] = axis(size.height, 1, 3, min_side);
  return {x, y, w, h};
}

void photometric_distort(cv::Mat& image, std::mt19937_64& rng) {
  cv::Mat f;
  image.convertTo(f, CV_32FC3);
  if (chance(rng, 0.5)) f += cv::Scalar::all(uniform(rng, -32, 32));
  if (chance(rng, 0.5)) f *= uniform(rng, 0.5, 1.5);
  const bool saturation = chance(rng, 0.5), hue = chance(rng, 0.5);
  if (saturation || hue) {
    cv::Mat hsv;
    cv::Mat unit = cv::max(cv::min(f, 255.0), 0.0) / 255.0;
    cv::cvtColor(unit, hsv, cv::COLOR_RGB2HSV);  // H in [0, 360), S and V in [0, 1]
    std::vector<cv::Mat> ch;
    cv::split(hsv, ch);
    if (saturation) ch[1] = cv::min(ch[1] * uniform(rng, 0.5, 1.5), 1.0);
    if (hue) {
      ch[0] += uniform(rng, -18, 18);
      // Back into [0, 360).
      cv::Mat below = ch[0] < 0, above = ch[0] >= 360;
      cv::add(ch[0], 360, ch[0], below);
      cv::subtract(ch[0], 360, ch[0], above);
    }
    cv::merge(ch, hsv);
    cv::cvtColor(hsv, f, cv::COLOR_HSV2RGB);
    f *= 255.0;
  }
  f.convertTo(image, CV_8UC3);  // saturating: clamps to [0, 255]
}

void augment(cv::Mat& image, NormalisedBoxes& boxes, const AugmentOptions& options,
             std::mt19937_64& rng) {
  if (options.photometric) photometric_distort(image, rng);
  if (options.max_expand > 1 && chance(rng, options.expand_chance)) {
    const double ratio = uniform(rng, 1, options.max_expand);
    const cv::Size canvas(static_cast<int>(image.cols * ratio),
                          static_cast<int>(image.rows * ratio));
    const cv::Point at(uniform_int(rng, 0, canvas.width - image.cols),
                       uniform_int(rng, 0, canvas.height - image.rows));
    expand(image, boxes, canvas, at, cv::mean(image));
  }
  if (chance(rng, options.crop_chance))
    crop(image, boxes, random_window_keeping_boxes(image.size(), boxes, options.min_crop, rng));
  if (options.flip && chance(rng, 0.5)) flip_horizontal(image, boxes);
  if (options.rotate) rotate_quarter_turns(image, boxes, uniform_int(rng, 0, 3));
}

}  // namespace vmrn

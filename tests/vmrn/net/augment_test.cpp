// Augmentation moves boxes exactly with the pixels: a red rectangle drawn at a known box is found
// where the transformed box says, after each geometric step and after whole random chains.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vmrd/geometry.hpp"
#include "vmrn/net/augment.hpp"

namespace vmrn {
namespace {

// A black W x H RGB image with a pure red rectangle over pixel columns [x0, x1) and rows
// [y0, y1), and its normalised box.
struct Scene {
  cv::Mat image;
  NormalisedBoxes boxes;
};

Scene red_rectangle(int w, int h, int x0, int y0, int x1, int y1) {
  Scene s{cv::Mat(h, w, CV_8UC3, cv::Scalar(0, 0, 0)), {}};
  s.image(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(cv::Scalar(255, 0, 0));
  s.boxes.push_back({static_cast<float>(x0) / w, static_cast<float>(y0) / h,
                     static_cast<float>(x1) / w, static_cast<float>(y1) / h});
  return s;
}

// The pixel edges of the red pixels, [x0, x1) x [y0, y1), normalised.
std::array<float, 4> red_box(const cv::Mat& image) {
  cv::Mat channels[3];
  cv::split(image, channels);
  const cv::Rect r = cv::boundingRect(channels[0] > 128);
  return {static_cast<float>(r.x) / image.cols, static_cast<float>(r.y) / image.rows,
          static_cast<float>(r.x + r.width) / image.cols,
          static_cast<float>(r.y + r.height) / image.rows};
}

void expect_box(const std::array<float, 4>& got, const std::array<float, 4>& want, double tol) {
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], tol) << "coordinate " << k;
}

TEST(Augment, HorizontalFlipMirrorsKnownBox) {
  Scene s = red_rectangle(40, 30, 5, 3, 15, 10);
  flip_horizontal(s.image, s.boxes);
  expect_box(s.boxes[0], {25 / 40.f, 3 / 30.f, 35 / 40.f, 10 / 30.f}, 1e-6);
  expect_box(red_box(s.image), s.boxes[0], 1e-6);
}

TEST(Augment, QuarterTurnsRotateKnownBoxClockwise) {
  // One turn of a 40 x 30 image: pixel edges x in [5, 15), y in [3, 10) go to x in [20, 27),
  // y in [5, 15) of the 30 x 40 result.
  Scene s = red_rectangle(40, 30, 5, 3, 15, 10);
  rotate_quarter_turns(s.image, s.boxes, 1);
  ASSERT_EQ(s.image.cols, 30);
  ASSERT_EQ(s.image.rows, 40);
  expect_box(s.boxes[0], {20 / 30.f, 5 / 40.f, 27 / 30.f, 15 / 40.f}, 1e-6);
  expect_box(red_box(s.image), s.boxes[0], 1e-6);
  for (int turns : {2, 3, 4, -1, 7}) {
    SCOPED_TRACE(turns);
    Scene t = red_rectangle(40, 30, 5, 3, 15, 10);
    rotate_quarter_turns(t.image, t.boxes, turns);
    expect_box(red_box(t.image), t.boxes[0], 1e-6);
  }
  // Four turns give the box back.
  Scene u = red_rectangle(40, 30, 5, 3, 15, 10);
  const auto original = u.boxes[0];
  rotate_quarter_turns(u.image, u.boxes, 4);
  expect_box(u.boxes[0], original, 1e-6);
}

// The tensor file's boxes, x0 = (xmin - 1) / width, ..., x1 = xmax / width (docs/tensors.md).
std::array<float, 4> normalised(const vmrd::Box& b, vmrd::ImageSize size) {
  return {static_cast<float>((b.xmin - 1) / size.width),
          static_cast<float>((b.ymin - 1) / size.height), static_cast<float>(b.xmax / size.width),
          static_cast<float>(b.ymax / size.height)};
}

TEST(Augment, AgreesWithTheCoreGeometryOnVmrdBoxes) {
  // vmrd::rotate_box turns 1-based pixel boxes counter-clockwise; a clockwise turn here is
  // -1 there.
  const vmrd::ImageSize size{40, 30, 3};
  const vmrd::Box box{6, 4, 15, 10};
  for (int turns = 0; turns < 4; ++turns) {
    SCOPED_TRACE(turns);
    cv::Mat image(size.height, size.width, CV_8UC3, cv::Scalar(0, 0, 0));
    NormalisedBoxes boxes{normalised(box, size)};
    rotate_quarter_turns(image, boxes, turns);
    expect_box(boxes[0],
               normalised(vmrd::rotate_box(box, size, -turns), vmrd::rotate_size(size, -turns)),
               1e-6);
  }
  cv::Mat image(size.height, size.width, CV_8UC3, cv::Scalar(0, 0, 0));
  NormalisedBoxes boxes{normalised(box, size)};
  flip_horizontal(image, boxes);
  expect_box(boxes[0], normalised(vmrd::flip_box(box, size), size), 1e-6);
}

TEST(Augment, ExpandAndCropMoveBoxesWithThePixels) {
  Scene s = red_rectangle(40, 30, 5, 3, 15, 10);
  expand(s.image, s.boxes, {70, 50}, {12, 9}, cv::Scalar(0, 0, 0));
  expect_box(s.boxes[0], {17 / 70.f, 12 / 50.f, 27 / 70.f, 19 / 50.f}, 1e-6);
  expect_box(red_box(s.image), s.boxes[0], 1e-6);
  crop(s.image, s.boxes, cv::Rect(10, 4, 30, 20));
  expect_box(s.boxes[0], {7 / 30.f, 8 / 20.f, 17 / 30.f, 15 / 20.f}, 1e-6);
  expect_box(red_box(s.image), s.boxes[0], 1e-6);
  EXPECT_THROW(crop(s.image, s.boxes, cv::Rect(10, 4, 30, 20)), std::invalid_argument);
  EXPECT_THROW(expand(s.image, s.boxes, {20, 20}, {0, 0}, {}), std::invalid_argument);
}

TEST(Augment, RandomWindowsHoldEveryBox) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(0, 1);
  for (int trial = 0; trial < 500; ++trial) {
    NormalisedBoxes boxes;
    for (int k = 0; k < 3; ++k) {
      const float x = u(rng) * 0.8f, y = u(rng) * 0.8f;
      boxes.push_back({x, y, x + 0.05f + u(rng) * 0.3f, y + 0.05f + u(rng) * 0.3f});
    }
    const cv::Size size(120, 90);
    const cv::Rect w = random_window_keeping_boxes(size, boxes, 0.3, rng);
    ASSERT_GE(w.x, 0);
    ASSERT_GE(w.y, 0);
    ASSERT_LE(w.x + w.width, size.width);
    ASSERT_LE(w.y + w.height, size.height);
    for (const auto& b : boxes) {
      EXPECT_LE(w.x, std::floor(b[0] * size.width));
      EXPECT_LE(w.y, std::floor(b[1] * size.height));
      EXPECT_GE(w.x + w.width, std::min<double>(size.width, std::ceil(b[2] * size.width)));
      EXPECT_GE(w.y + w.height, std::min<double>(size.height, std::ceil(b[3] * size.height)));
    }
  }
}

TEST(Augment, WholeChainsKeepTheBoxOnItsPixels) {
  AugmentOptions options;
  options.photometric = false;  // keeps the red pure, so the rectangle can be found again
  options.expand_chance = 0.7;
  options.crop_chance = 0.7;
  int changed = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937_64 rng(seed);
    Scene s = red_rectangle(64, 48, 20, 10, 35, 30);
    const auto before = s.boxes[0];
    augment(s.image, s.boxes, options, rng);
    expect_box(red_box(s.image), s.boxes[0], 1e-5);
    if (std::abs(s.boxes[0][0] - before[0]) > 1e-3) ++changed;
  }
  EXPECT_GT(changed, 30);  // the chains do move the box
}

// Without quarter turns the chain keeps the image's up: a rectangle 15 pixels wide and 20 tall
// stays so through expansion, crops and flips (none of them scales), where the turns make it 20
// wide and 15 tall about half the time.
TEST(Augment, WithoutRotationTheImageKeepsItsUp) {
  AugmentOptions options;
  options.photometric = false;
  options.expand_chance = 0.7;
  options.crop_chance = 0.7;
  for (const bool rotate : {true, false}) {
    SCOPED_TRACE(rotate ? "rotate" : "no rotation");
    options.rotate = rotate;
    int upright = 0, turned = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
      SCOPED_TRACE(seed);
      std::mt19937_64 rng(seed);
      Scene s = red_rectangle(64, 48, 20, 10, 35, 30);
      augment(s.image, s.boxes, options, rng);
      cv::Mat channels[3];
      cv::split(s.image, channels);
      const cv::Rect red = cv::boundingRect(channels[0] > 128);
      expect_box(red_box(s.image), s.boxes[0], 1e-5);
      if (red.size() == cv::Size(15, 20)) ++upright;
      if (red.size() == cv::Size(20, 15)) ++turned;
    }
    EXPECT_EQ(upright + turned, 60);
    if (rotate) {
      EXPECT_GT(turned, 15);  // one or three quarter turns: chance 1/2
      EXPECT_GT(upright, 15);
    } else {
      EXPECT_EQ(turned, 0);
    }
  }
}

// The zoom-out puts the image on a canvas at most max_expand times each side, the same ratio
// for both, and spans that range; max_expand 1 never zooms out (the image keeps its size).
TEST(Augment, ZoomOutStaysWithinMaxExpand) {
  AugmentOptions options;
  options.photometric = false;
  options.crop_chance = 0;
  options.flip = false;
  options.rotate = false;
  options.expand_chance = 1;
  for (const double max_expand : {1.0, 1.5, 3.0}) {
    SCOPED_TRACE(max_expand);
    options.max_expand = max_expand;
    double largest = 1;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
      SCOPED_TRACE(seed);
      std::mt19937_64 rng(seed);
      Scene s = red_rectangle(64, 48, 20, 10, 35, 30);
      augment(s.image, s.boxes, options, rng);
      expect_box(red_box(s.image), s.boxes[0], 1e-5);
      const double ratio = s.image.cols / 64.0;
      EXPECT_GE(ratio, 1);
      EXPECT_LE(ratio, max_expand);
      EXPECT_NEAR(s.image.rows / 48.0, ratio, 1 / 48.0);  // both sides, up to the rounding
      largest = std::max(largest, ratio);
    }
    if (max_expand == 1)
      EXPECT_EQ(largest, 1);
    else
      EXPECT_GT(largest, 1 + 0.8 * (max_expand - 1));
  }
}

TEST(Augment, PhotometricDistortionChangesColoursNotGeometry) {
  std::mt19937_64 rng(5);
  cv::Mat image(20, 30, CV_8UC3);
  cv::randu(image, 0, 255);
  int differing = 0;
  for (int k = 0; k < 10; ++k) {
    cv::Mat copy = image.clone();
    photometric_distort(copy, rng);
    ASSERT_EQ(copy.size(), image.size());
    ASSERT_EQ(copy.type(), CV_8UC3);
    if (cv::norm(copy, image, cv::NORM_L1) > 0) ++differing;
  }
  EXPECT_GE(differing, 8);  // each of the four changes is skipped with chance 0.5
}

}  // namespace
}  // namespace vmrn

// The scene the picture tests draw (tests/converters/pictures, tests/vmrn/report): a pen on a
// notebook and a cup apart, over a grey image.
#pragma once

#include <opencv2/core.hpp>

#include "support/objects.hpp"
#include "vmrd/types.hpp"

namespace vmrd::testing {

inline const cv::Vec3b kGrey(128, 128, 128);

inline cv::Mat grey_image(int width = 640, int height = 480) {
  return cv::Mat(height, width, CV_8UC3, cv::Scalar(kGrey[0], kGrey[1], kGrey[2]));
}

// A pen (index 2) on a notebook (index 1), a cup (index 3) apart; the notebook is listed last, so
// that colours follow <index>, not the file.
inline Annotation picture_scene() {
  Annotation a;
  a.size = {640, 480, 3};
  a.objects.push_back(object("pen", 2, {150, 240, 330, 260}, {1}, {}));
  a.objects.push_back(object("cup", 3, {481, 101, 580, 200}));
  a.objects.push_back(object("notebook", 1, {101, 201, 400, 420}, {}, {2}));
  return a;
}

}  // namespace vmrd::testing

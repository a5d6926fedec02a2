// Bar charts, drawn with OpenCV's plot module, and the picture of `vmrd stats --plot FILE.png`:
// the category distribution and the relation statistics of a dataset in one picture (as in
// Fig. 5a of the VMRN paper).
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "vmrd/stats.hpp"

namespace vmrd {

struct Bar {
  std::string label;
  double value = 0;
};

// One bar chart drawn into `picture` (8-bit BGR) at `area`: the title, y ticks at round steps,
// the bars (kBarColor, vmrd/pictures/palette.hpp), the value over each bar and its label under
// it, turned to read upwards when `vertical_labels`. The plot inside (`area` less 60 pixels of
// width and 74 of height, 164 with vertical labels) must be at least 400 x 300 (the least size
// of OpenCV's Plot2d).
void draw_bar_chart(cv::Mat& picture, cv::Rect area, const std::string& title,
                    const std::vector<Bar>& bars, bool vertical_labels);

// The picture of `vmrd stats --plot` (1400 x 980, 8-bit BGR): `title`, the counts, objects per
// category, and the histograms of relations, objects and pick layers per image.
cv::Mat plot_dataset_stats(const DatasetStats& stats, const std::string& title);

}  // namespace vmrd

// The PNG name check, the palette and the bar charts of vmrd::pictures (render_test.cpp: the
// pictures of annotated images).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "vmrd/pictures/palette.hpp"
#include "vmrd/pictures/plot.hpp"
#include "vmrd/pictures/png.hpp"
#include "vmrd/pictures/render.hpp"

namespace vmrd {
namespace {

TEST(PngName, APngExtensionInAnyCaseIsFine) {
  EXPECT_NO_THROW(check_png_name("a.png"));
  EXPECT_NO_THROW(check_png_name("dir/B.PNG"));
  EXPECT_NO_THROW(check_png_name("c.Png"));
}

TEST(PngName, AnyOtherNameIsRefusedWithTheSameMessage) {
  for (const std::string name : {"a.jpg", "picture", "png", "a.png.txt", "dir.png/x"}) {
    try {
      check_png_name(name);
      ADD_FAILURE() << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), name + ": the picture is a PNG file: name it FILE.png");
    }
  }
}

TEST(Palette, PicturesOfAnnotationsUseTheFirstEightObjectColours) {
  for (std::size_t rank = 0; rank < 20; ++rank) {
    EXPECT_EQ(render_object_color(rank), vec3b(kObjectColors[rank % kAnnotationColors]));
  }
  EXPECT_EQ(scalar(kBarColor), cv::Scalar(170, 90, 30));
  EXPECT_EQ(kRunColors.front().b, okabe_ito::kBlue.b);
}

TEST(BarChart, StatsPictureIsDeterministicAndHasItsSize) {
  DatasetStats s;
  s.images = 3;
  s.objects = 7;
  s.relations = 4;
  s.objects_per_class = {{"apple", 4}, {"box", 3}};
  s.objects_per_image = {{2, 1}, {5, 2}};
  s.relations_per_image = {{0, 1}, {2, 2}};
  s.pick_layers = {{1, 1}, {3, 2}};
  const cv::Mat a = plot_dataset_stats(s, "ds");
  EXPECT_EQ(a.size(), cv::Size(1400, 980));
  EXPECT_EQ(a.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(a, plot_dataset_stats(s, "ds"), cv::NORM_INF), 0);
  EXPECT_EQ(a.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));

  cv::Mat chart(400, 480, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_bar_chart(chart, {0, 0, 480, 400}, "title", {{"a", 1}, {"b", 3}}, false);
  EXPECT_GT(cv::countNonZero(chart.reshape(1) != 255), 0);
}

}  // namespace
}  // namespace vmrd

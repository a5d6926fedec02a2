// Pictures of annotated images: the size of the picture, what is drawn where (box outlines on the
// 1-based pixel convention, the panel), determinism, cycles, the limits, and the PNG writer.
// Pictures with predictions: tests/vmrn/report/prediction_picture_test.cpp.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "support/picture_scene.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_header.hpp"
#include "vmrd/pictures/render.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;

using testing::grey_image;
using testing::kGrey;
using testing::object;

Annotation scene() {
  return testing::picture_scene();
}

int count_color(const cv::Mat& img, cv::Vec3b color) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) == color;
  }
  return n;
}

TEST(RenderAnnotation, IsTheImageWidePlusThePanelAndAsHighAsTheHigher) {
  const Rendering r = render_annotation(grey_image(), scene(), {});
  EXPECT_EQ(r.image.type(), CV_8UC3);
  EXPECT_EQ(r.image_area, cv::Rect(0, 0, 640, 480));
  EXPECT_EQ(r.panel_area.x, 640);
  EXPECT_EQ(r.panel_area.y, 0);
  EXPECT_GE(r.panel_area.width, 400);
  EXPECT_EQ(r.image.cols, 640 + r.panel_area.width);
  EXPECT_EQ(r.image.rows, std::max(480, r.panel_area.height));
  EXPECT_EQ(r.panel_area.height, r.image.rows);
  EXPECT_TRUE(r.warnings.empty());

  // A small image: the panel is higher, the picture takes its height.
  const Rendering small = render_annotation(grey_image(200, 150), Annotation{}, {});
  EXPECT_EQ(small.image.rows, small.panel_area.height);
  EXPECT_GT(small.image.rows, 150);
  EXPECT_EQ(small.image.cols, 200 + small.panel_area.width);
}

TEST(RenderAnnotation, DrawsBoxOutlinesOnTheOneBasedPixels) {
  const Rendering r = render_annotation(grey_image(), scene(), {});
  // The notebook (101, 201, 400, 420) has the smallest index: the first colour. Its left edge is
  // pixel column 100, its right edge 399, its bottom row 419.
  const cv::Vec3b notebook = render_object_color(0);
  EXPECT_EQ(r.image.at<cv::Vec3b>(400, 100), notebook);
  EXPECT_EQ(r.image.at<cv::Vec3b>(400, 399), notebook);
  EXPECT_EQ(r.image.at<cv::Vec3b>(419, 300), notebook);
  // A dark outline on both sides of the line, and the image untouched beyond it.
  EXPECT_LT(r.image.at<cv::Vec3b>(400, 98)[0], 60);
  EXPECT_LT(r.image.at<cv::Vec3b>(400, 102)[0], 60);
  EXPECT_EQ(r.image.at<cv::Vec3b>(400, 95), kGrey);
  EXPECT_EQ(r.image.at<cv::Vec3b>(400, 110), kGrey);
  // The cup (index 3) has the third colour; the pen (index 2) the second.
  EXPECT_EQ(r.image.at<cv::Vec3b>(180, 579), render_object_color(2));
  EXPECT_EQ(r.image.at<cv::Vec3b>(259, 200), render_object_color(1));
  // Far from every box, the image is as it was.
  EXPECT_EQ(r.image.at<cv::Vec3b>(470, 5), kGrey);
  EXPECT_EQ(r.image.at<cv::Vec3b>(470, 630), kGrey);
}

TEST(RenderAnnotation, ThePanelShowsTheTreeInTheObjectsColours) {
  const Rendering r = render_annotation(grey_image(), scene(), {});
  const cv::Mat panel = r.image(r.panel_area);
  EXPECT_EQ(panel.at<cv::Vec3b>(3, 3), cv::Vec3b(247, 245, 243));  // its background
  for (std::size_t rank = 0; rank < 3; ++rank) {
    EXPECT_GT(count_color(panel, render_object_color(rank)), 500) << rank;  // a node per object
  }
  // Text: dark pixels.
  int dark = 0;
  for (int y = 0; y < panel.rows; ++y) {
    for (int x = 0; x < panel.cols; ++x) dark += panel.at<cv::Vec3b>(y, x)[1] < 60;
  }
  EXPECT_GT(dark, 2000);
}

TEST(RenderAnnotation, ACycleIsDrawnMarkedAndReported) {
  Annotation a;
  a.size = {640, 480, 3};
  a.objects.push_back(object("box", 1, {101, 101, 300, 300}, {2}, {2}));
  a.objects.push_back(object("box", 2, {201, 201, 400, 400}, {1}, {1}));
  const Rendering r = render_annotation(grey_image(), a, {});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0],
            "the relations form a cycle (each rests on the next): 1 -> 2 -> 1; the objects on or "
            "under it have no pick layer (\"?\")");
  EXPECT_GT(count_color(r.image(r.panel_area), cv::Vec3b(36, 28, 215)), 300);  // red marks
  EXPECT_EQ(r.image.at<cv::Vec3b>(350, 200), render_object_color(1));          // boxes drawn
}

// A long closed chain: each object rests on the next and the last on the first. The layering
// keeps its own stack (no call frame per object), every object is on the cycle, and the cycle is
// named by its ends.
TEST(RenderAnnotation, ALongClosedChainIsDrawnAsOneCycle) {
  Annotation a;
  a.size = {640, 480, 3};
  const int n = 300;
  for (int i = 1; i <= n; ++i) {
    const double x = 1 + (i % 600), y = 1 + (i % 440);
    a.objects.push_back(
        object("box", i, {x, y, x + 30, y + 30}, {i == n ? 1 : i + 1}, {i == 1 ? n : i - 1}));
  }
  const Rendering r = render_annotation(grey_image(), a, {});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0],
            "the relations form a cycle (each rests on the next): 1 -> 2 -> 3 -> 4 -> ... (294 "
            "more) -> 299 -> 300 -> 1 (300 objects); the objects on or under it have no pick "
            "layer (\"?\")");
}

// More objects than a picture can show is refused with what it is, not drawn for minutes into a
// picture too tall for PNG; at the limit it is drawn.
TEST(RenderAnnotation, RefusesMoreObjectsThanAPictureShows) {
  Annotation a;
  a.size = {640, 480, 3};
  for (std::size_t i = 1; i <= kMaxRenderedObjects + 1; ++i) {
    const double x = static_cast<double>(1 + i % 600);
    a.objects.push_back(object("box", static_cast<int>(i), {x, 1, x + 10, 11}));
  }
  try {
    render_annotation(grey_image(), a, {});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "501 objects: a picture shows at most 500 (more would be boxes, labels and arrows "
              "covering one another); vmrd stats, order and validate handle the image");
  }
  a.objects.pop_back();
  EXPECT_EQ(render_annotation(grey_image(), a, {}).warnings.size(), 0u);
}

TEST(RenderAnnotation, IsDeterministic) {
  const Rendering a = render_annotation(grey_image(), scene(), {});
  const Rendering a2 = render_annotation(grey_image(), scene(), {});
  ASSERT_EQ(a.image.size(), a2.image.size());
  EXPECT_EQ(cv::norm(a.image, a2.image, cv::NORM_INF), 0);
}

TEST(RenderAnnotation, TakesGreyAndFourChannelImagesAndRefusesAnEmptyOne) {
  const cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(128));
  EXPECT_EQ(render_annotation(grey, scene(), {}).image.type(), CV_8UC3);
  const cv::Mat bgra(480, 640, CV_8UC4, cv::Scalar(128, 128, 128, 255));
  EXPECT_EQ(render_annotation(bgra, scene(), {}).image.at<cv::Vec3b>(400, 100),
            render_object_color(0));
  EXPECT_THROW(render_annotation(cv::Mat(), scene(), {}), std::invalid_argument);
}

// write_png: the picture reads back equal; what cannot be written names the file and leaves
// nothing behind.
TEST(WritePng, RoundTripsAndRefusesWithThePath) {
  testing::TempDir dir;
  cv::Mat picture(20, 30, CV_8UC3, cv::Scalar(10, 200, 30));
  picture.at<cv::Vec3b>(5, 7) = {1, 2, 3};
  write_png(dir / "p.png", picture);
  const cv::Mat back = cv::imread((dir / "p.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.size(), picture.size());
  EXPECT_EQ(cv::norm(back, picture, cv::NORM_INF), 0);
  try {
    write_png(dir / "p2.png", cv::Mat());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "p2.png").string() + ": cannot encode the picture as PNG");
  }
  EXPECT_THROW(write_png(dir / "missing" / "p.png", picture), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "p2.png"));
}

}  // namespace
}  // namespace vmrd

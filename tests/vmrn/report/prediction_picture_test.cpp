// Pictures of predictions: the detections drawn dashed in the colour of the object they match,
// the threshold, the warnings of the matching, and `vmrd render`'s file front end and its errors.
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
#include "vmrn/report/prediction_picture.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;

using testing::grey_image;
using testing::kGrey;
using testing::object;

Annotation scene() {
  return testing::picture_scene();
}

vmrn::ImagePredictions predictions() {
  vmrn::ImagePredictions p;
  p.id = "x";
  p.detections.push_back({"notebook", 0.9, {111, 211, 390, 410}});  // matches the notebook
  p.detections.push_back({"pen", 0.8, {152, 238, 328, 262}});       // matches the pen
  p.detections.push_back({"cup", 0.3, {501, 301, 600, 400}});       // below the threshold
  p.relations.push_back({0, 1, Relation::parent});                  // the pen rests on the notebook
  return p;
}

// The picture with the predictions `p` (none: nullptr) of score >= `threshold`.
Rendering render(const cv::Mat& image, const Annotation& a, const vmrn::ImagePredictions* p,
                 double threshold = 0.5) {
  if (p == nullptr) return render_annotation(image, a, {});
  const PredictionOverlay overlay = vmrn::prediction_overlay(a, *p, {}, threshold);
  return render_annotation(image, a, {}, &overlay);
}

// A dataset with the sample's image 00002 under id `id` and the given annotation.
fs::path dataset(const testing::TempDir& dir, const std::string& id, const Annotation& a,
                 bool image = true) {
  fs::create_directories(dir / "ds/Annotations");
  write_annotation(dir / ("ds/Annotations/" + id + ".xml"), a);
  if (image) {
    fs::create_directories(dir / "ds/JPEGImages");
    fs::copy_file(testing::test_data_dir() / "sample/JPEGImages/00002.jpg",
                  dir / ("ds/JPEGImages/" + id + ".jpg"));
  }
  return dir / "ds";
}

TEST(RenderAnnotation, IsDeterministic) {
  const Rendering a = render(grey_image(), scene(), nullptr);
  const vmrn::ImagePredictions p = predictions();
  const Rendering b = render(grey_image(), scene(), &p);
  const Rendering a2 = render(grey_image(), scene(), nullptr);
  const Rendering b2 = render(grey_image(), scene(), &p);
  ASSERT_EQ(a.image.size(), a2.image.size());
  ASSERT_EQ(b.image.size(), b2.image.size());
  EXPECT_EQ(cv::norm(a.image, a2.image, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(b.image, b2.image, cv::NORM_INF), 0);
}

TEST(RenderAnnotation, DrawsPredictionsAboveTheThresholdDashed) {
  const vmrn::ImagePredictions p = predictions();
  const Rendering plain = render_annotation(grey_image(), scene(), {});
  const Rendering r = render(grey_image(), scene(), &p);
  EXPECT_TRUE(r.warnings.empty());
  // The predicted tree makes the panel higher.
  EXPECT_GT(r.panel_area.height, plain.panel_area.height);
  // The notebook's detection (111, 211, 390, 410) matches it and takes its colour, dashed: along
  // its left edge (column 110) the colour alternates with the dark outline between dashes.
  const cv::Vec3b notebook = render_object_color(0);
  int colored = 0, dark = 0;
  for (int y = 300; y < 400; ++y) {
    const cv::Vec3b px = r.image.at<cv::Vec3b>(y, 110);
    colored += px == notebook;
    dark += px[0] + px[1] + px[2] < 150;
  }
  EXPECT_GT(colored, 40);
  EXPECT_GT(dark, 5);
  EXPECT_EQ(plain.image.at<cv::Vec3b>(350, 110), kGrey);  // not there without predictions
  // The cup's detection (score 0.3) is below 0.5: not drawn.
  for (int y = 300; y < 400; ++y) EXPECT_EQ(r.image.at<cv::Vec3b>(y, 500), kGrey) << y;
  // With a threshold of 0.25 it is, in grey (it matches no cup: IoU 0).
  const Rendering all = render(grey_image(), scene(), &p, 0.25);
  int changed = 0;
  for (int y = 300; y < 400; ++y) changed += all.image.at<cv::Vec3b>(y, 500) != kGrey;
  EXPECT_GT(changed, 20);
}

TEST(RenderAnnotation, ReportsWhatDoesNotFit) {
  Annotation a = scene();
  a.size = {800, 600, 3};
  vmrn::ImagePredictions p = predictions();
  p.detections[0].label = "notebok";
  const Rendering r = render(grey_image(), a, &p);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0], "the annotation's <size> is 800x600, the image is 640x480");
  EXPECT_EQ(r.warnings[1], "detection d0: class \"notebok\" is not in the class list");
}

// A predicted scene drawn as what the robot sees: its objects in the image, no ground truth, and
// a panel that says so ("Predicted"), with the first pick. The image part is the image with the
// scene's boxes, as the annotation made of the scene draws them.
TEST(PredictedScenePicture, DrawsTheSceneAsAnAnnotationLabelledPredicted) {
  vmrn::ImagePredictions p = predictions();
  p.relations.push_back({1, 0, Relation::parent});  // and the notebook on the pen: a cycle
  const vmrn::PredictedScene s = vmrn::predicted_scene(p, 0.5);
  ASSERT_EQ(s.annotation.objects.size(), 2u);
  EXPECT_EQ(vmrn::scene_object_label(s, 2), "2 (pen)");
  EXPECT_EQ(vmrn::scene_object_label(s, 3), "3");
  const Rendering picture = vmrn::predicted_scene_picture(grey_image(), s, "x");
  EXPECT_TRUE(picture.warnings.empty());
  Annotation as_annotation = s.annotation;
  as_annotation.size = {grey_image().cols, grey_image().rows, 3};
  RenderOptions options;
  options.title = "x";
  options.source = "Predicted";
  const Rendering plain = render_annotation(grey_image(), as_annotation, options);
  EXPECT_EQ(
      cv::norm(picture.image(picture.image_area), plain.image(plain.image_area), cv::NORM_INF), 0);
  // The panels differ: the first pick, the scores and the support left out are its notes.
  EXPECT_GT(cv::norm(picture.image(picture.panel_area).rowRange(0, plain.panel_area.height),
                     plain.image(plain.panel_area), cv::NORM_INF),
            0);
}

TEST(RenderToFile, WritesThePngItDescribesTheSameEachTime) {
  testing::TempDir dir;
  vmrn::RenderFileOptions o;
  o.root = testing::test_data_dir() / "sample";
  o.id = "00002";
  o.output = dir / "a.png";
  const vmrn::RenderFileResult r = vmrn::render_to_file(o);
  EXPECT_EQ(read_image_header(o.output), (ImageHeader{"png", r.width, r.height, 3}));
  EXPECT_GT(r.width, 640);
  EXPECT_GE(r.height, 480);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.relation_score_threshold, 0.5);
  const std::string first = read_file(o.output);
  vmrn::render_to_file(o);  // replaces it
  EXPECT_EQ(read_file(o.output), first);
}

TEST(RenderToFile, UsesTheThresholdOfTheFileUnlessOverridden) {
  testing::TempDir dir;
  const fs::path root = dataset(dir, "x", scene());
  testing::write_text(dir / "pred.json",
                      R"({"format": "vmrd-predictions", "version": 1,
                          "relation_score_threshold": 0.25, "images": [{"id": "x",
                          "detections": [{"label": "cup", "score": 0.3, "box": [1, 2, 30, 40]}]}]})");
  vmrn::RenderFileOptions o;
  o.root = root;
  o.id = "x";
  o.output = dir / "p.png";
  o.predictions = dir / "pred.json";
  EXPECT_EQ(vmrn::render_to_file(o).relation_score_threshold, 0.25);
  o.relation_score_threshold = 0.75;
  EXPECT_EQ(vmrn::render_to_file(o).relation_score_threshold, 0.75);
  // An image the file does not mention: a warning (and a note in the picture).
  o.id = "y";
  write_annotation(root / "Annotations/y.xml", scene());
  fs::copy_file(root / "JPEGImages/x.jpg", root / "JPEGImages/y.jpg");
  const vmrn::RenderFileResult r = vmrn::render_to_file(o);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0],
            (dir / "pred.json").string() + " has no image \"y\": no predictions drawn");
}

TEST(RenderToFile, NamesWhatItCannotRead) {
  testing::TempDir dir;
  const fs::path root = dataset(dir, "x", scene(), false);
  vmrn::RenderFileOptions o;
  o.root = root;
  o.id = "x";
  o.output = dir / "a.png";
  try {
    vmrn::render_to_file(o);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), (root / "JPEGImages/x.jpg").string() +
                                         ": cannot read the image: No such file or directory");
  }
  testing::write_text(root / "JPEGImages/x.jpg", "not a JPEG");
  try {
    vmrn::render_to_file(o);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), (root / "JPEGImages/x.jpg").string() +
                                         ": cannot read the image: not a picture OpenCV decodes");
  }
  o.id = "nope";
  EXPECT_THROW(vmrn::render_to_file(o), ParseError);
  EXPECT_FALSE(fs::exists(o.output));
}

TEST(RenderToFile, RefusesToWriteOverAnInputOrAnythingButPng) {
  testing::TempDir dir;
  const fs::path root = dataset(dir, "x", scene());
  const std::string image = read_file(root / "JPEGImages/x.jpg");
  vmrn::RenderFileOptions o;
  o.root = root;
  o.id = "x";
  o.output = root / "JPEGImages/../JPEGImages/x.jpg";
  try {
    vmrn::render_to_file(o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              o.output.string() + ": refusing to write over the input image");
  }
  EXPECT_EQ(read_file(root / "JPEGImages/x.jpg"), image);
  o.output = dir / "a.jpg";
  EXPECT_THROW(vmrn::render_to_file(o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(o.output));
}

}  // namespace
}  // namespace vmrd

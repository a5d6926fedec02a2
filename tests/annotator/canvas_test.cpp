#include "vmrd/annotator/canvas.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <random>

#include "vmrd/classes.hpp"

namespace vmrd::annotator {
namespace {

Object obj(int index, std::string name, Box box, std::vector<int> parents = {},
           std::vector<int> children = {}) {
  Object o;
  o.name = std::move(name);
  o.index = index;
  o.box = box;
  o.parents = std::move(parents);
  o.children = std::move(children);
  return o;
}

Annotation scene(std::vector<Object> objects, int width = 640, int height = 480) {
  Annotation a;
  a.size = {width, height, 3};
  a.objects = std::move(objects);
  return a;
}

// A pen (3) on a notebook (1); an apple (2) apart; as in tests/data/sample/Annotations/00001.xml.
Annotation desk() {
  return scene({obj(3, "pen", {150, 220, 360, 245}, {1}, {}),
                obj(1, "notebook", {120, 140, 380, 330}, {}, {3}),
                obj(2, "apple", {440, 200, 530, 290})});
}

cv::Vec3b bgr(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

// --- the viewport -------------------------------------------------------------------------------

TEST(Viewport, FitsWithoutEnlarging) {
  const Viewport same = Viewport::fit(640, 480, 1280, 960);
  EXPECT_EQ(same.width, 640);
  EXPECT_EQ(same.height, 480);
  EXPECT_DOUBLE_EQ(same.scale(), 1.0);
  const Viewport half = Viewport::fit(2560, 1920, 1280, 960);
  EXPECT_EQ(half.width, 1280);
  EXPECT_EQ(half.height, 960);
  const Viewport wide = Viewport::fit(3000, 1000, 1280, 960);
  EXPECT_EQ(wide.width, 1280);
  EXPECT_EQ(wide.height, 426);  // 1000 * 1280 / 3000 = 426.7, rounded down to fit
  const Viewport tall = Viewport::fit(500, 4000, 1280, 960);
  EXPECT_EQ(tall.width, 120);
  EXPECT_EQ(tall.height, 960);
}

TEST(Viewport, MouseToImagePixelsAtTheEdges) {
  const Viewport one = Viewport::fit(640, 480, 1280, 960);
  EXPECT_EQ(one.to_image(0, 0), (Point{1, 1}));
  EXPECT_EQ(one.to_image(639, 479), (Point{640, 480}));
  EXPECT_EQ(one.to_image(100, 150), (Point{101, 151}));
  // Outside the image: clamped to its border (a drag that leaves the image).
  EXPECT_EQ(one.to_image(-7, 900), (Point{1, 480}));
  EXPECT_EQ(one.to_image(640, -1), (Point{640, 1}));
  EXPECT_FALSE(one.contains(640, 0));
  EXPECT_TRUE(one.contains(639, 479));

  const Viewport half = Viewport::fit(1280, 960, 640, 480);
  EXPECT_EQ(half.to_image(0, 0), (Point{1, 1}));
  EXPECT_EQ(half.to_image(1, 1), (Point{3, 3}));
  EXPECT_EQ(half.to_image(639, 479), (Point{1279, 959}));

  // 1000 pixels shown on 640: column c covers [c * 1000/640, (c+1) * 1000/640).
  const Viewport odd = Viewport::fit(1000, 750, 640, 480);
  ASSERT_EQ(odd.width, 640);
  EXPECT_EQ(odd.to_image(0, 0), (Point{1, 1}));
  EXPECT_EQ(odd.to_image(1, 0).x, 2);      // [1.5625, 3.125): 0-based 1
  EXPECT_EQ(odd.to_image(2, 0).x, 4);      // [3.125, 4.6875): 0-based 3
  EXPECT_EQ(odd.to_image(639, 0).x, 999);  // [998.4375, 1000)
  EXPECT_EQ(odd.to_image(320, 0).x, 501);  // [500, 501.5625): exactly on a pixel edge
}

TEST(Viewport, TheBoxOfThePixelUnderTheMouseCoversTheMouse) {
  std::mt19937 rng(5);
  for (const auto& [w, h, mw, mh] : {std::array<int, 4>{640, 480, 1280, 960},
                                     {1000, 750, 640, 480},
                                     {1920, 1080, 1280, 960},
                                     {333, 777, 200, 300}}) {
    const Viewport v = Viewport::fit(w, h, mw, mh);
    for (int k = 0; k < 500; ++k) {
      const int c = static_cast<int>(rng() % static_cast<unsigned>(v.width));
      const int r = static_cast<int>(rng() % static_cast<unsigned>(v.height));
      const Point p = v.to_image(c, r);
      const cv::Rect shown = v.to_canvas(Box{p.x, p.y, p.x, p.y});
      EXPECT_TRUE(shown.contains({c, r})) << w << "x" << h << " at " << c << "," << r;
    }
    // The whole image covers the whole view.
    const cv::Rect all = v.to_canvas(Box{1, 1, static_cast<double>(w), static_cast<double>(h)});
    EXPECT_EQ(all, cv::Rect(0, 0, v.width, v.height));
  }
}

TEST(Viewport, BoxesAtScaleOneCoverTheirPixels) {
  const Viewport v = Viewport::fit(640, 480, 1280, 960);
  EXPECT_EQ(v.to_canvas(Box{101, 151, 201, 251}), cv::Rect(100, 150, 101, 101));
  EXPECT_EQ(v.to_canvas(Box{1, 1, 1, 1}), cv::Rect(0, 0, 1, 1));
}

// --- geometry -----------------------------------------------------------------------------------

TEST(Geometry, SpanBoxIsInclusiveInAnyOrder) {
  EXPECT_EQ(span_box({30, 40}, {10, 50}), (Box{10, 40, 30, 50}));
  EXPECT_EQ(span_box({7, 7}, {7, 7}), (Box{7, 7, 7, 7}));
}

TEST(Geometry, ArrowsGoFromTheChildToItsSupport) {
  const Annotation a =
      scene({obj(1, "cup", {11, 11, 31, 31}, {2}, {}), obj(2, "box", {101, 11, 121, 31}, {}, {1})});
  const std::vector<Arrow> list = arrows(a);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].child, 1);
  EXPECT_EQ(list[0].parent, 2);
  EXPECT_EQ(list[0].from, (Point{21, 21}));
  EXPECT_EQ(list[0].to, (Point{111, 21}));
}

TEST(Geometry, AnArrowLeavesAChildLyingInsideItsSupport) {
  // The pen lies across the notebook's centre: the arrow ends in the widest band of the
  // notebook outside the pen (below it: rows 246..330).
  const std::vector<Arrow> list = arrows(desk());
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].child, 3);
  EXPECT_EQ(list[0].parent, 1);
  EXPECT_EQ(list[0].from, (Point{255, 232.5}));
  EXPECT_EQ(list[0].to, (Point{250, 288}));
  const Annotation d = desk();
  EXPECT_GT(list[0].to.y, d.find(3)->box.ymax);
}

TEST(Geometry, OneSidedRelationsStillHaveAnArrow) {
  const Annotation a =
      scene({obj(1, "cup", {11, 11, 31, 31}, {2}, {}), obj(2, "box", {101, 11, 121, 31}, {}, {})});
  ASSERT_EQ(arrows(a).size(), 1u);
}

TEST(HitTest, NestedBoxesTheSmallestWins) {
  const Annotation a = desk();
  EXPECT_EQ(hit_test(a, 200, 230, 3), (Hit{Hit::Kind::box, 3, 0, 0}));  // pen on notebook
  EXPECT_EQ(hit_test(a, 130, 150, 3), (Hit{Hit::Kind::box, 1, 0, 0}));  // notebook only
  EXPECT_EQ(hit_test(a, 485, 245, 3), (Hit{Hit::Kind::box, 2, 0, 0}));  // apple
  EXPECT_EQ(hit_test(a, 600, 50, 3), Hit{});                            // nothing
  EXPECT_EQ(hit_test(a, 120, 140, 3), (Hit{Hit::Kind::box, 1, 0, 0}));  // corner pixel
  EXPECT_EQ(hit_test(a, 119, 140, 3), Hit{});                           // left of it
  EXPECT_EQ(hit_box(a, 150, 245), (Hit{Hit::Kind::box, 3, 0, 0}));
}

TEST(HitTest, EqualBoxesTheOneDrawnOnTopWins) {
  const Annotation a = scene({obj(5, "cup", {10, 10, 50, 50}), obj(2, "box", {10, 10, 50, 50})});
  EXPECT_EQ(hit_test(a, 30, 30, 3).index, 2);
}

TEST(HitTest, ArrowsWinOverBoxesWithinTheTolerance) {
  // A cup (1) rests on a box (2) far to its right; a tray (3) lies under the arrow's middle.
  const Annotation a =
      scene({obj(1, "cup", {11, 91, 31, 111}, {2}, {}), obj(2, "box", {211, 91, 231, 111}, {}, {1}),
             obj(3, "tray", {100, 60, 140, 140})});
  const Hit link{Hit::Kind::link, 0, 1, 2};
  EXPECT_EQ(hit_test(a, 121, 101, 4), link);     // on the segment, inside the tray
  EXPECT_EQ(hit_test(a, 121, 104.5, 4), link);   // 3.5 pixels off
  EXPECT_EQ(hit_test(a, 121, 106, 4).index, 3);  // 5 off: the tray
  EXPECT_EQ(hit_test(a, 60, 101, 4), link);      // between the boxes
  EXPECT_EQ(hit_test(a, 60, 110, 4), Hit{});     // too far, on nothing
  // Near the arrow's ends (the boxes' centres) a click means the box.
  EXPECT_EQ(hit_test(a, 23, 101, 4).index, 1);
  EXPECT_EQ(hit_test(a, 217, 101, 4).index, 2);
}

TEST(HitTest, TheNearestArrowWins) {
  const Annotation a =
      scene({obj(1, "cup", {11, 11, 31, 31}, {3}, {}), obj(2, "cup", {11, 51, 31, 71}, {3}, {}),
             obj(3, "box", {211, 11, 231, 71}, {}, {1, 2})});
  // Arrows from (21, 21) and (21, 61) to (221, 41).
  EXPECT_EQ(hit_test(a, 121, 33, 8), (Hit{Hit::Kind::link, 0, 1, 3}));
  EXPECT_EQ(hit_test(a, 121, 49, 8), (Hit{Hit::Kind::link, 0, 2, 3}));
}

TEST(Handles, FoundNearTheBordersCornersFirst) {
  const Viewport v = Viewport::fit(640, 480, 1280, 960);
  const Box b{101, 101, 201, 151};  // canvas columns 100..200, rows 100..150
  EXPECT_EQ(handle_at(v, b, 100, 100, 4), Handle::top_left);
  EXPECT_EQ(handle_at(v, b, 203, 98, 4), Handle::top_right);
  EXPECT_EQ(handle_at(v, b, 150, 150, 4), Handle::bottom);
  EXPECT_EQ(handle_at(v, b, 96, 125, 4), Handle::left);
  EXPECT_EQ(handle_at(v, b, 150, 125, 4), Handle::none);
  EXPECT_EQ(handle_at(v, b, 130, 100, 4), Handle::none);  // on the border, not on a handle
}

TEST(Handles, DraggingKeepsTheBoxInsideTheImageAndUncrossed) {
  const Box b{101, 101, 201, 151};
  EXPECT_EQ(drag_handle(b, Handle::right, {250, 10}, 640, 480), (Box{101, 101, 250, 151}));
  EXPECT_EQ(drag_handle(b, Handle::top_left, {-20, 0}, 640, 480), (Box{1, 1, 201, 151}));
  EXPECT_EQ(drag_handle(b, Handle::bottom_right, {900, 900}, 640, 480), (Box{101, 101, 640, 480}));
  EXPECT_EQ(drag_handle(b, Handle::left, {300, 120}, 640, 480), (Box{201, 101, 201, 151}));
  EXPECT_EQ(drag_handle(b, Handle::top, {120, 160}, 640, 480), (Box{101, 151, 201, 151}));
}

TEST(Handles, MovesStopAtTheImagesEdges) {
  const Box b{101, 101, 201, 151};
  EXPECT_EQ(clamp_move(b, 10, -20, 640, 480), (Point{10, -20}));
  EXPECT_EQ(clamp_move(b, -500, 0, 640, 480), (Point{-100, 0}));
  EXPECT_EQ(clamp_move(b, 0, 1000, 640, 480), (Point{0, 329}));
}

// --- pick order ---------------------------------------------------------------------------------

TEST(PickLabels, LayerZeroIsOne) {
  const auto labels = pick_labels(desk());
  EXPECT_EQ(labels, (std::vector<std::pair<int, std::string>>{{3, "1"}, {1, "2"}, {2, "1"}}));
}

TEST(PickLabels, ACycleIsMarkedAndTheRestCounted) {
  // 1 and 2 rest on each other; 4 rests on 1 (free to pick); 6 rests on 5.
  const Annotation a =
      scene({obj(1, "box", {1, 1, 10, 10}, {2}, {2, 4}), obj(2, "box", {20, 1, 30, 10}, {1}, {1}),
             obj(4, "cup", {1, 20, 10, 30}, {1}, {}), obj(5, "box", {40, 1, 60, 10}, {}, {6}),
             obj(6, "pen", {40, 20, 60, 30}, {5}, {})});
  EXPECT_EQ(pick_labels(a), (std::vector<std::pair<int, std::string>>{
                                {1, "!"}, {2, "!"}, {4, "1"}, {5, "2"}, {6, "1"}}));
}

// --- drawing ------------------------------------------------------------------------------------

cv::Mat gradient(int width, int height) {
  cv::Mat m(height, width, CV_8UC3);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      m.at<cv::Vec3b>(r, c) = {static_cast<uchar>(c % 256), static_cast<uchar>(r % 256), 90};
    }
  }
  return m;
}

TEST(Canvas, ScalesOnceAndNeverEnlarges) {
  Canvas canvas;
  canvas.set_image(gradient(320, 200));
  EXPECT_EQ(canvas.scaled_image().size(), cv::Size(320, 200));
  EXPECT_EQ(canvas.size(), cv::Size(Canvas::kMinWidth, 480 + canvas.status_height()));
  canvas.set_image(gradient(2560, 1920));
  EXPECT_EQ(canvas.scaled_image().size(), cv::Size(1280, 960));
  EXPECT_EQ(canvas.size(), cv::Size(1280, 960 + canvas.status_height()));
  cv::Mat grey(100, 100, CV_8UC1, cv::Scalar(7));
  canvas.set_image(grey);
  EXPECT_EQ(canvas.scaled_image().type(), CV_8UC3);
}

TEST(Canvas, TheSelectedBoxHasTheSelectionColourOnItsBorder) {
  Canvas canvas;
  canvas.set_image(gradient(640, 480));
  const Annotation a = desk();
  const std::vector<std::string>& classes = vmrd_classes();
  CanvasState state;
  state.selected = 2;  // the apple: columns 439..529, rows 199..289
  cv::Mat out;
  canvas.draw(a, classes, state, out);
  ASSERT_EQ(out.size(), canvas.size());
  const cv::Vec3b selected = bgr(kSelectedColour);
  for (const cv::Point p : {cv::Point(439, 260), cv::Point(529, 260), cv::Point(470, 289),
                            cv::Point(440, 260), cv::Point(470, 288)}) {
    EXPECT_EQ(out.at<cv::Vec3b>(p), selected) << p;
  }
  // The notebook, not selected, has its class colour there; inside, the image is untouched.
  const cv::Vec3b notebook = bgr(class_colour(classes, "notebook"));
  EXPECT_NE(notebook, selected);
  EXPECT_EQ(out.at<cv::Vec3b>(200, 119), notebook);
  EXPECT_EQ(out.at<cv::Vec3b>(200, 379), notebook);
  EXPECT_EQ(out.at<cv::Vec3b>(300, 200), canvas.scaled_image().at<cv::Vec3b>(300, 200));
  // Outside every box, nothing is drawn.
  EXPECT_EQ(out.at<cv::Vec3b>(50, 600), canvas.scaled_image().at<cv::Vec3b>(50, 600));

  // Selecting the notebook instead moves the colour.
  state.selected = 1;
  canvas.draw(a, classes, state, out);
  EXPECT_EQ(out.at<cv::Vec3b>(200, 119), selected);
  EXPECT_EQ(out.at<cv::Vec3b>(260, 439), bgr(class_colour(classes, "apple")));
}

// The review queue's objects: a dashed frame in kFlaggedColour 3 pixels outside the box (2 wide,
// dashes of 8 with gaps of 4, counted from the frame's corner), on the flagged object only.
TEST(Canvas, AFlaggedObjectHasADashedFrame) {
  Canvas canvas;
  canvas.set_image(gradient(640, 480));
  const Annotation a = desk();
  CanvasState state;
  cv::Mat plain, flagged;
  canvas.draw(a, vmrd_classes(), state, plain);
  state.flagged = {2, 77};  // the apple (columns 439..529, rows 199..289) and no object
  canvas.draw(a, vmrd_classes(), state, flagged);
  const cv::Vec3b red = bgr(kFlaggedColour);
  const cv::Mat& image = canvas.scaled_image();
  // The frame: columns 434..534, rows 194..294. Left side from row 194: rows 230, 231 on a dash,
  // 238 in a gap.
  for (const cv::Point p : {cv::Point(434, 230), cv::Point(435, 230), cv::Point(434, 231),
                            cv::Point(434, 294), cv::Point(441, 293), cv::Point(534, 254)}) {
    EXPECT_EQ(flagged.at<cv::Vec3b>(p), red) << p;
    EXPECT_EQ(plain.at<cv::Vec3b>(p), image.at<cv::Vec3b>(p)) << p;
  }
  for (const cv::Point p : {cv::Point(434, 238), cv::Point(436, 230), cv::Point(443, 294)}) {
    EXPECT_EQ(flagged.at<cv::Vec3b>(p), image.at<cv::Vec3b>(p)) << p;
  }
  // The notebook is not flagged: nothing outside its box (its frame would be on column 114).
  EXPECT_EQ(flagged.at<cv::Vec3b>(182, 114), image.at<cv::Vec3b>(182, 114));
  state.flagged = {1};
  canvas.draw(a, vmrd_classes(), state, flagged);
  EXPECT_EQ(flagged.at<cv::Vec3b>(182, 114), red);
}

// A model's box proposals: dashed on the box's border pixels (2 wide, dashes of 8 and gaps of 4
// from the corner), in kProposalColour, the selected one in kSelectedColour.
TEST(Canvas, ProposalsAreDrawnDashed) {
  Canvas canvas;
  canvas.set_image(gradient(640, 480));
  const Annotation none;
  CanvasState state;
  state.proposals = {{Box{101, 201, 300, 300}, "1? cup 0.9"}};  // columns 100..299, rows 200..299
  cv::Mat out;
  canvas.draw(none, vmrd_classes(), state, out);
  const cv::Vec3b cyan = bgr(kProposalColour);
  const cv::Mat& image = canvas.scaled_image();
  // On a dash: the left side at rows 200 + 30 (30 mod 12 < 8), both of its columns; the bottom
  // at column 105; the right side at row 212.
  for (const cv::Point p : {cv::Point(100, 230), cv::Point(101, 230), cv::Point(105, 299),
                            cv::Point(299, 212), cv::Point(298, 212)}) {
    EXPECT_EQ(out.at<cv::Vec3b>(p), cyan) << p;
  }
  // In a gap (rows 209, column 110: 9 and 10 mod 12), and inside the 2-pixel border.
  for (const cv::Point p : {cv::Point(100, 209), cv::Point(110, 299), cv::Point(102, 230)}) {
    EXPECT_EQ(out.at<cv::Vec3b>(p), image.at<cv::Vec3b>(p)) << p;
  }
  state.selected_proposal = 0;
  canvas.draw(none, vmrd_classes(), state, out);
  EXPECT_EQ(out.at<cv::Vec3b>(230, 100), bgr(kSelectedColour));
  EXPECT_EQ(out.at<cv::Vec3b>(209, 100), image.at<cv::Vec3b>(209, 100));
}

TEST(Canvas, ClassesHaveDistinctColoursAndUnknownOnesAreGrey) {
  const std::vector<std::string>& classes = vmrd_classes();
  EXPECT_NE(class_colour(classes, "pen"), class_colour(classes, "notebook"));
  EXPECT_EQ(class_colour(classes, " Pen "), class_colour(classes, "pen"));
  EXPECT_EQ(class_colour(classes, "no such class"), class_colour(classes, "another one"));
}

TEST(Canvas, PickNumbersAreDrawnInTheirCircles) {
  Canvas canvas;
  canvas.set_image(gradient(640, 480));
  // Two objects free to pick (1) on different backgrounds, one under them (2).
  const Annotation a = scene({obj(1, "box", {51, 251, 351, 451}, {}, {2, 3}),
                              obj(2, "cup", {61, 61, 161, 161}, {1}, {}),
                              obj(3, "cup", {401, 61, 501, 161}, {1}, {})});
  cv::Mat out;
  canvas.draw(a, vmrd_classes(), CanvasState{}, out);
  const int r = 6;  // a square inside the disc
  auto patch = [&](int index) {
    const cv::Point c = canvas.pick_centre(a.find(index)->box);
    return out(cv::Rect(c.x - r, c.y - r, 2 * r + 1, 2 * r + 1)).clone();
  };
  const cv::Mat one_a = patch(2), one_b = patch(3), two = patch(1);
  auto same = [](const cv::Mat& x, const cv::Mat& y) { return cv::norm(x, y, cv::NORM_INF) == 0; };
  EXPECT_TRUE(same(one_a, one_b));  // the same number, whatever the image behind
  EXPECT_FALSE(same(one_a, two));   // another number
  // A white disc with dark digit strokes.
  cv::Mat grey;
  cv::cvtColor(two, grey, cv::COLOR_BGR2GRAY);
  double lo = 0, hi = 0;
  cv::minMaxLoc(grey, &lo, &hi);
  EXPECT_EQ(hi, 255);
  EXPECT_LT(lo, 80);
  // The circle sits inside the box's top-right corner.
  const cv::Point c = canvas.pick_centre(a.find(2)->box);
  EXPECT_EQ(c, cv::Point(160 - Canvas::kPickRadius - 3, 60 + Canvas::kPickRadius + 3));
}

TEST(Canvas, ACycleIsDrawnInTheCycleColour) {
  Canvas canvas;
  canvas.set_image(cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0)));
  const Annotation a = scene(
      {obj(1, "box", {11, 201, 61, 251}, {2}, {2}), obj(2, "box", {411, 201, 461, 251}, {1}, {1})});
  cv::Mat out;
  canvas.draw(a, vmrd_classes(), CanvasState{}, out);
  // The arrows run along row 225 between the boxes; the middle of the line is red.
  EXPECT_EQ(out.at<cv::Vec3b>(225, 236), bgr(kCycleColour));
  // The "!" circles are red too.
  const cv::Point c = canvas.pick_centre(a.find(1)->box);
  EXPECT_EQ(out.at<cv::Vec3b>(c.y - Canvas::kPickRadius + 2, c.x), bgr(kCycleColour));
}

TEST(Canvas, TheSelectedArrowIsHighlighted) {
  Canvas canvas;
  canvas.set_image(cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0)));
  const Annotation a = scene(
      {obj(1, "cup", {11, 201, 61, 251}, {2}, {}), obj(2, "box", {411, 201, 461, 251}, {}, {1})});
  CanvasState state;
  cv::Mat out;
  canvas.draw(a, vmrd_classes(), state, out);
  EXPECT_EQ(out.at<cv::Vec3b>(225, 236), bgr(kArrowColour));
  state.selected_link = std::pair{1, 2};
  canvas.draw(a, vmrd_classes(), state, out);
  EXPECT_EQ(out.at<cv::Vec3b>(225, 236), bgr(kSelectedColour));
}

TEST(Canvas, TheStatusLineIsBelowTheImageAndTheHelpOverIt) {
  Canvas canvas;
  canvas.set_image(gradient(640, 480));
  const Annotation a = desk();
  CanvasState state;
  state.position = 2;
  state.count = 8;
  state.id = "00003";
  state.mode = "select";
  cv::Mat saved, unsaved;
  canvas.draw(a, vmrd_classes(), state, saved);
  state.modified = true;
  canvas.draw(a, vmrd_classes(), state, unsaved);
  const cv::Rect image(0, 0, 640, 480);
  const cv::Rect band(0, 480, canvas.size().width, canvas.status_height());
  EXPECT_EQ(cv::norm(saved(image), unsaved(image), cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(saved(band), unsaved(band), cv::NORM_INF), 0);

  state.message = "3 cannot rest on 1: that would make the cycle 1 -> 3 -> 1";
  cv::Mat with_message;
  canvas.draw(a, vmrd_classes(), state, with_message);
  const cv::Rect second_line(0, 480 + canvas.status_height() / 2, canvas.size().width,
                             canvas.status_height() / 2);
  EXPECT_GT(cv::norm(unsaved(second_line), with_message(second_line), cv::NORM_INF), 0);

  state.show_help = true;
  cv::Mat help;
  canvas.draw(a, vmrd_classes(), state, help);
  // The overlay darkens the middle of the canvas.
  EXPECT_LT(cv::mean(help(cv::Rect(300, 200, 40, 40)))[0],
            cv::mean(unsaved(cv::Rect(300, 200, 40, 40)))[0]);
}

TEST(Canvas, RedrawReusesTheOutputAndIsRepeatable) {
  Canvas canvas;
  canvas.set_image(gradient(1280, 960));
  const Annotation a = desk();
  cv::Mat out;
  canvas.draw(a, vmrd_classes(), CanvasState{}, out);
  const uchar* data = out.data;
  const cv::Mat first = out.clone();
  canvas.draw(a, vmrd_classes(), CanvasState{}, out);
  EXPECT_EQ(out.data, data);
  EXPECT_EQ(cv::norm(first, out, cv::NORM_INF), 0);
}

TEST(Canvas, RubberBandAndBlankImage) {
  Canvas canvas;
  canvas.set_blank(640, 480);
  CanvasState state;
  state.rubber_band = Box{21, 361, 101, 441};
  cv::Mat out;
  canvas.draw(scene({}), vmrd_classes(), state, out);
  EXPECT_EQ(out.at<cv::Vec3b>(400, 20), bgr(kSelectedColour));
  EXPECT_EQ(out.at<cv::Vec3b>(400, 100), bgr(kSelectedColour));
  EXPECT_EQ(out.at<cv::Vec3b>(400, 60), canvas.scaled_image().at<cv::Vec3b>(400, 60));
}

}  // namespace
}  // namespace vmrd::annotator

// The annotator on pathological data: one annotation of 100,000 objects where each rests on the
// next (a 30 MB file), through the session (open, select, a refused cycle, edits, undo and redo,
// save, recovery from the journal), and a 20,000-object image through the canvas. These tests
// prove that nothing recurses as deep as the input and that every step finishes; they never
// time anything (tests/bench/annotator_bench.cpp has the figures).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <chrono>

#include "annotator/session_support.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/annotator/canvas.hpp"
#include "vmrd/annotator/session.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::annotator {
namespace {

namespace fs = std::filesystem;
using test_support::refusal;

// n objects (at most 160,000) on a 4000x4000 image, index k (1..n) an 8x8 box in cell k - 1 of a
// grid of 400 x 400 cells of 10 pixels, row by row; k rests on k + 1.
Annotation chain(int n) {
  Annotation a;
  a.filename = "00001.jpg";
  a.size = {4000, 4000, 3};
  a.objects.reserve(static_cast<std::size_t>(n));
  const auto& classes = vmrd_classes();
  for (int k = 1; k <= n; ++k) {
    Object o;
    o.name = classes[static_cast<std::size_t>(k) % classes.size()];
    const int cell = k - 1;
    const double x = 1 + (cell % 400) * 10, y = 1 + (cell / 400) * 10;
    o.box = {x, y, x + 7, y + 7};
    o.index = k;
    if (k < n) o.parents = {k + 1};
    if (k > 1) o.children = {k - 1};
    a.objects.push_back(std::move(o));
  }
  return a;
}

// A cycle of more than 8 objects is named by its ends (a whole file of them would make a message
// of megabytes).
TEST(Scale, ALongCycleIsNamedShortly) {
  testing::TempDir dir;
  SessionOptions options;
  options.journal = false;
  for (const int n : {8, 9}) {
    const fs::path root = dir / ("ds" + std::to_string(n));
    fs::create_directories(root / "Annotations");
    write_annotation(annotation_path(root, "00001"), chain(n));
    Session s(root, options);
    EXPECT_EQ(refusal([&] { s.link(n, 1); }),
              n == 8
                  ? "8 cannot rest on 1: that would make the cycle 8 -> 1 -> 2 -> 3 -> 4 -> 5 -> "
                    "6 -> 7 -> 8"
                  : "9 cannot rest on 1: that would make the cycle 9 -> 1 -> 2 -> 3 -> ... (3 "
                    "more) -> 7 -> 8 -> 9 (9 objects)");
  }
}

TEST(Scale, AChainOf100000ObjectsThroughTheSession) {
  constexpr int kN = 100000;
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  const Annotation original = chain(kN);
  fs::create_directories(root / "Annotations");
  write_annotation(annotation_path(root, "00001"), original, /*durable=*/false);
  ASSERT_GT(fs::file_size(annotation_path(root, "00001")), 20'000'000u);

  SessionOptions options;
  options.autosave_interval = std::chrono::hours(1);
  Annotation edited;
  {
    Session s(root, options);
    ASSERT_EQ(s.annotation().objects.size(), static_cast<std::size_t>(kN));
    // Select: the box under a pixel (the window's click).
    const Hit hit = hit_box(s.annotation(), 15, 15);  // cell (1, 1): object 402
    EXPECT_EQ(hit.index, 402);
    // The cycle through every object is refused and named, shortly.
    EXPECT_EQ(refusal([&] { s.link(kN, 1); }),
              "100000 cannot rest on 1: that would make the cycle 100000 -> 1 -> 2 -> 3 -> ... "
              "(99994 more) -> 99998 -> 99999 -> 100000 (100000 objects)");
    EXPECT_FALSE(s.modified());
    // Cut the chain in the middle and hang its top on the lower half's top.
    s.unlink(50000, 50001);
    s.link(kN, 50000);
    EXPECT_EQ(refusal([&] { s.link(50000, kN); }),
              "50000 cannot rest on 100000: that would make the cycle 50000 -> 100000 -> 50000");
    edited = s.annotation();
    EXPECT_EQ(edited.find(kN)->parents, std::vector<int>{50000});
    EXPECT_EQ(edited.find(50000)->children, (std::vector<int>{49999, kN}));
    EXPECT_TRUE(edited.find(50000)->parents.empty());
    s.undo();
    s.undo();
    EXPECT_EQ(s.annotation(), original);
    EXPECT_FALSE(s.modified());
    s.redo();
    s.redo();
    EXPECT_EQ(s.annotation(), edited);
    EXPECT_EQ(s.save(), 1u);  // the file is checked below: undoing the recovered edit reads it
    // One more edit, left unsaved: the end of the session journals it.
    s.remove(1);
    s.close();
  }
  Annotation unsaved = edited;
  unsaved.objects.erase(unsaved.objects.begin());
  unsaved.find(2)->children.clear();

  Session s(root, options);
  ASSERT_EQ(s.recovery().size(), 1u);
  s.restore();
  EXPECT_EQ(s.annotation(), unsaved);
  s.undo();  // back to the file
  EXPECT_EQ(s.annotation(), edited);
  EXPECT_FALSE(s.modified());
  s.close(true);
}

TEST(Scale, ACanvasOf20000Objects) {
  constexpr int kN = 20000;
  Annotation a = chain(kN);
  // Labels: 1 for the top of the chain (nothing rests on it), 20000 for its bottom.
  const auto labels = pick_labels(a);
  ASSERT_EQ(labels.size(), static_cast<std::size_t>(kN));
  EXPECT_EQ(labels.front(), (std::pair<int, std::string>{1, "1"}));
  EXPECT_EQ(labels.back(), (std::pair<int, std::string>{kN, "20000"}));
  EXPECT_EQ(arrows(a).size(), static_cast<std::size_t>(kN - 1));
  Canvas canvas;
  canvas.set_blank(4000, 4000);
  CanvasState state;
  state.selected = 5;
  cv::Mat out;
  canvas.draw(a, vmrd_classes(), state, out);
  EXPECT_EQ(out.size(), canvas.size());
  const Hit link = hit_test(a, 1009.5, 4.5, 2);  // between 101's centre and 102's
  EXPECT_EQ(link.kind, Hit::Kind::link);
  EXPECT_EQ(std::pair(link.child, link.parent), std::pair(101, 102));

  // A cycle through everything: every object is on it and has no pick order.
  a.objects.back().parents = {1};
  a.objects.front().children = {kN};
  for (const auto& [index, label] : pick_labels(a)) ASSERT_EQ(label, "!") << index;
  // Half of it: the objects above the cycle keep their layer.
  a.objects.back().parents = {kN / 2};
  a.objects.front().children = {};
  a.objects[kN / 2 - 1].children = {kN / 2 - 1, kN};
  const auto half = pick_labels(a);
  EXPECT_EQ(half.front(), (std::pair<int, std::string>{1, "1"}));
  EXPECT_EQ(half[kN / 2 - 2], (std::pair<int, std::string>{kN / 2 - 1, "9999"}));
  EXPECT_EQ(half[kN / 2 - 1], (std::pair<int, std::string>{kN / 2, "!"}));
  EXPECT_EQ(half.back(), (std::pair<int, std::string>{kN, "!"}));
}

}  // namespace
}  // namespace vmrd::annotator

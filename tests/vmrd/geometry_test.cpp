// The training geometry against the formulas of docs/format.md.
#include "vmrd/geometry.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/random_annotation.hpp"

namespace vmrd {
namespace {

const ImageSize kSize{640, 480, 3};

TEST(Geometry, RotatePointFormulas) {
  const Point p{10, 20};
  // r=1: (x, y) -> (y, w-1-x); r=2: (w-1-x, h-1-y); r=3: (h-1-y, x).
  EXPECT_EQ(rotate_point(p, kSize, 1), (Point{20, 629}));
  EXPECT_EQ(rotate_point(p, kSize, 2), (Point{629, 459}));
  EXPECT_EQ(rotate_point(p, kSize, 3), (Point{459, 10}));
  EXPECT_EQ(rotate_point(p, kSize, 0), p);
  EXPECT_EQ(rotate_point(p, kSize, 4), p);
  EXPECT_EQ(rotate_point(p, kSize, -1), rotate_point(p, kSize, 3));
  EXPECT_EQ(flip_point(p, kSize), (Point{629, 20}));
}

TEST(Geometry, RotateBoxIsOneBasedAndSorted) {
  // 1-based box (11..31, 21..41) is 0-based (10..30, 20..40).
  const Box b{11, 21, 31, 41};
  // r=1: x' = y, y' = w-1-x (0-based): x in [20, 40], y in [609, 629] -> 1-based +1.
  EXPECT_EQ(rotate_box(b, kSize, 1), (Box{21, 610, 41, 630}));
  EXPECT_EQ(rotate_box(b, kSize, 2), (Box{610, 440, 630, 460}));
  EXPECT_EQ(rotate_box(b, kSize, 3), (Box{440, 11, 460, 31}));
  EXPECT_EQ(flip_box(b, kSize), (Box{610, 21, 630, 41}));
  // The whole image maps to the whole rotated image.
  EXPECT_EQ(rotate_box(Box{1, 1, 640, 480}, kSize, 1), (Box{1, 1, 480, 640}));
}

TEST(Geometry, RotateAnnotationSwapsSizeKeepsRelations) {
  std::mt19937_64 rng(5);
  Annotation a = testing::random_annotation(rng);
  const Annotation r = rotate(a, 1);
  EXPECT_EQ(r.size, (ImageSize{480, 640, 3}));
  ASSERT_EQ(r.objects.size(), a.objects.size());
  for (std::size_t k = 0; k < a.objects.size(); ++k) {
    EXPECT_EQ(r.objects[k].index, a.objects[k].index);
    EXPECT_EQ(r.objects[k].parents, a.objects[k].parents);
    EXPECT_EQ(r.objects[k].children, a.objects[k].children);
    EXPECT_EQ(r.objects[k].name, a.objects[k].name);
    EXPECT_DOUBLE_EQ(r.objects[k].box.width(), a.objects[k].box.height());
  }
  EXPECT_EQ(rotate(a, 2).size, a.size);
}

TEST(Geometry, FourQuarterTurnsAndTwoFlipsAreTheIdentity) {
  // Integral coordinates: with those the arithmetic is exact.
  std::mt19937_64 rng(6);
  testing::RandomOptions options;
  options.decimals = false;
  for (int k = 0; k < 200; ++k) {
    const Annotation a = testing::random_annotation(rng, options);
    EXPECT_EQ(rotate(rotate(rotate(rotate(a, 1), 1), 1), 1), a);
    EXPECT_EQ(rotate(rotate(a, 1), 3), a);
    EXPECT_EQ(rotate(rotate(a, 2), 2), a);
    EXPECT_EQ(flip_horizontal(flip_horizontal(a)), a);
    const auto g = testing::random_grasps(rng, a);
    EXPECT_EQ(rotate(rotate(g, a.size, 1), rotate_size(a.size, 1), 3), g);
    EXPECT_EQ(flip_horizontal(flip_horizontal(g, a.size), a.size), g);
    // A half turn is a horizontal and a vertical flip.
    for (std::size_t m = 0; m < a.objects.size(); ++m) {
      const Box h = rotate(a, 2).objects[m].box;
      const Box f = flip_horizontal(a).objects[m].box;
      EXPECT_EQ(h.xmin, f.xmin);
      EXPECT_EQ(h.xmax, f.xmax);
    }
  }
}

TEST(Geometry, GraspCornersAreNotShifted) {
  std::vector<Grasp> g(1);
  g[0].corners = {Point{0, 0}, Point{10, 0}, Point{10, 5}, Point{0, 5}};
  g[0].object_index = 2;
  const auto r = rotate(g, kSize, 1);
  EXPECT_EQ(r[0].corners[0], (Point{0, 639}));
  EXPECT_EQ(r[0].corners[2], (Point{5, 629}));
  EXPECT_EQ(r[0].object_index, 2);
  EXPECT_EQ(flip_horizontal(g, kSize)[0].corners[1], (Point{629, 0}));
}

TEST(Geometry, NeedsAnImageSize) {
  Annotation a;
  a.filename = "x.jpg";
  a.size = {0, 0, 3};
  EXPECT_THROW(rotate(a, 1), std::invalid_argument);
  EXPECT_THROW(flip_horizontal(a), std::invalid_argument);
}

}  // namespace
}  // namespace vmrd

#include "vmrd/grasp_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/temp_dir.hpp"
#include "vmrd/error.hpp"

namespace vmrd {
namespace {

std::string grasp_error_of(const std::string& text) {
  try {
    parse_grasps(text, "g.txt");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GraspIo, ReadsLines) {
  const auto g =
      parse_grasps("299.9 57.3 319.9 57.3 319.9 67.3 299.9 67.3 3\n1 2 3 4 5 6 7 8 1\n", "g.txt");
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].corners[0], (Point{299.9, 57.3}));
  EXPECT_EQ(g[0].corners[3], (Point{299.9, 67.3}));
  EXPECT_EQ(g[0].object_index, 3);
  EXPECT_EQ(g[1].corners[2], (Point{5, 6}));
  EXPECT_EQ(g[1].object_index, 1);
}

TEST(GraspIo, TrailingNewlineOptionalAndCrLfAccepted) {
  EXPECT_EQ(parse_grasps("1 2 3 4 5 6 7 8 1", "g.txt").size(), 1u);
  EXPECT_EQ(parse_grasps("1 2 3 4 5 6 7 8 1\r\n", "g.txt").size(), 1u);
  EXPECT_EQ(parse_grasps("1 2 3 4 5 6 7 8 1\n\n", "g.txt").size(), 1u);  // blank lines at the end
  EXPECT_TRUE(parse_grasps("", "g.txt").empty());
}

TEST(GraspIo, Errors) {
  EXPECT_EQ(grasp_error_of("1 2 3 4 5 6 7 8 1\n1 2 3 4 5 6 7 8\n"),
            "g.txt:2:1: grasp line has 8 fields, expected 9 (x1 y1 x2 y2 x3 y3 x4 y4 index)");
  EXPECT_EQ(grasp_error_of("1 2 3 4 5 6 7 8 1 9\n"),
            "g.txt:1:1: grasp line has 10 fields, expected 9 (x1 y1 x2 y2 x3 y3 x4 y4 index)");
  EXPECT_EQ(grasp_error_of("1 2 3 4 5 6 7 8 1\n\n1 2 3 4 5 6 7 8 1\n"),
            "g.txt:2:1: blank line in grasp file");
  EXPECT_EQ(grasp_error_of("1 2 3 x 5 6 7 8 1\n"),
            "g.txt:1:7: grasp coordinate is not a finite number: 'x'");
  EXPECT_EQ(grasp_error_of("10 20 30 40 nan 6 7 8 1\n"),
            "g.txt:1:13: grasp coordinate is not a finite number: 'nan'");
  EXPECT_EQ(grasp_error_of("1 2 3 4 5 6 7 8 1.5\n"),
            "g.txt:1:17: grasp object index is not an integer: '1.5'");
}

TEST(GraspIo, DetailedParseRecordsEveryBadLineAndKeepsTheGoodOnes) {
  const std::string text =
      "1 2 3 4 5 6 7 8 1\n"  // 1: good
      "1 2 3 4 5 6 7 8\n"    // 2: 8 fields
      "1 2 3 x 5 6 7 8 2\n"  // 3: a coordinate; the index reads
      "\n\n"                 // 4, 5: blank lines before the end: one problem
      "1 2 3 4 5 6 7 8 a\n"  // 6: the index
      "1 2 3 4 5 6 7 8 4\n"  // 7: good
      "\n";                  // a blank line at the end is fine
  GraspDetails details;
  const std::vector<Grasp> g = parse_grasps_detailed(text, "g.txt", details);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].object_index, 1);
  EXPECT_EQ(g[1].object_index, 4);
  EXPECT_EQ(details.lines, (std::vector<int>{1, 7}));
  EXPECT_EQ(details.problems,
            (std::vector<GraspProblem>{
                {2, 1, "grasp line has 8 fields, expected 9 (x1 y1 x2 y2 x3 y3 x4 y4 index)",
                 std::nullopt},
                {3, 7, "grasp coordinate is not a finite number: 'x'", 2},
                {4, 1, "blank line in grasp file", std::nullopt},
                {6, 17, "grasp object index is not an integer: 'a'", std::nullopt}}));
  // The strict parse stops at the first.
  EXPECT_EQ(grasp_error_of(text),
            "g.txt:2:1: grasp line has 8 fields, expected 9 (x1 y1 x2 y2 x3 y3 x4 y4 index)");
  // A good file: no problems, and the same grasps as the strict parse.
  const std::string good = "1 2 3 4 5 6 7 8 1\n9 8 7 6 5 4 3 2 2\n";
  EXPECT_EQ(parse_grasps_detailed(good, "g.txt", details), parse_grasps(good, "g.txt"));
  EXPECT_TRUE(details.problems.empty());
  EXPECT_EQ(details.lines, (std::vector<int>{1, 2}));
}

TEST(GraspIo, Geometry) {
  Grasp g;
  g.corners = {Point{0, 0}, Point{3, 4}, Point{-1, 7}, Point{-4, 3}};
  EXPECT_EQ(g.center(), (Point{-0.5, 3.5}));
  EXPECT_DOUBLE_EQ(g.width(), 5);
  EXPECT_DOUBLE_EQ(g.height(), 5);
  EXPECT_DOUBLE_EQ(g.angle(), std::atan(4.0 / 3.0));
  g.corners[1] = Point{0, 2};
  EXPECT_DOUBLE_EQ(g.angle(), std::numbers::pi / 2);
}

TEST(GraspIo, WriteSingleSpacesShortestNumbersAndReadBack) {
  std::vector<Grasp> g(1);
  g[0].corners = {Point{299.9, 57.3}, Point{320, 57.3}, Point{319.9, 67.25}, Point{1e-3, 67.3}};
  g[0].object_index = 3;
  EXPECT_EQ(format_grasps(g), "299.9 57.3 320 57.3 319.9 67.25 0.001 67.3 3\n");
  testing::TempDir dir;
  write_grasps(dir / "00001.txt", g);
  EXPECT_EQ(read_grasps(dir / "00001.txt"), g);
}

}  // namespace
}  // namespace vmrd

#include "vmrd/error.hpp"

#include <gtest/gtest.h>

namespace vmrd {
namespace {

TEST(Error, PositionOfOffset) {
  const std::string text = "ab\ncd\n\nef";
  EXPECT_EQ(position_of(text, 0).line, 1);
  EXPECT_EQ(position_of(text, 0).column, 1);
  EXPECT_EQ(position_of(text, 4).line, 2);
  EXPECT_EQ(position_of(text, 4).column, 2);
  EXPECT_EQ(position_of(text, 7).line, 4);
  EXPECT_EQ(position_of(text, 7).column, 1);
  EXPECT_EQ(position_of(text, 100).line, 4);  // clamped to the end
  EXPECT_EQ(position_of(text, 100).column, 3);
}

TEST(Error, MessageLikeACompiler) {
  EXPECT_STREQ(ParseError("a.xml", 17, 5, "<bndbox> has no <xmax>").what(),
               "a.xml:17:5: <bndbox> has no <xmax>");
  EXPECT_STREQ(ParseError("a.xml", 0, 0, "cannot read: gone").what(), "a.xml: cannot read: gone");
}

}  // namespace
}  // namespace vmrd

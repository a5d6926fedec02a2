#include "vmrd/classes.hpp"

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "vmrd/error.hpp"

namespace vmrd {
namespace {

TEST(Classes, ThirtyOneInReferenceOrder) {
  const auto& c = vmrd_classes();
  ASSERT_EQ(c.size(), 31u);
  EXPECT_EQ(c.front(), "box");
  EXPECT_EQ(c[7], "mobile phone");
  EXPECT_EQ(c[12], "remote controller");
  EXPECT_EQ(c[21], "wrist developer");
  EXPECT_EQ(c.back(), "watch");
}

TEST(Classes, KeyTrimsAndLowerCases) {
  EXPECT_EQ(class_key("  Remote Controller \t"), "remote controller");
  EXPECT_EQ(class_position(vmrd_classes(), " BOX"), 0);
  EXPECT_EQ(class_position(vmrd_classes(), "watch "), 30);
  EXPECT_EQ(class_position(vmrd_classes(), "spoon"), -1);
}

TEST(Classes, ClassFile) {
  testing::TempDir dir;
  testing::write_text(dir / "c.txt", "mug\n plate\n\n");
  EXPECT_EQ(read_class_file(dir / "c.txt"), (std::vector<std::string>{"mug", "plate"}));
  auto error = [&](const std::string& text) {
    testing::write_text(dir / "c.txt", text);
    try {
      read_class_file(dir / "c.txt");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string path = (dir / "c.txt").string();
  EXPECT_EQ(error("mug\n\nplate\n"), path + ":2:1: blank line in class list");
  EXPECT_EQ(error("mug\nplate\nMug\n"), path + ":3:1: class 'Mug' named twice");
  EXPECT_EQ(error("\n"), path + ": class list is empty");
}

}  // namespace
}  // namespace vmrd

#include "vmrd/annotator/labeling.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "session_support.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd::annotator {
namespace {

using test_support::copy_sample;

const std::vector<std::string> kClasses = {"box", "cup", "Mobile Phone", "cupboard", "pen"};

std::string invalid(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Labeling, CompletesAClassToTheFirstOfTheListThatStartsWithTheTypedText) {
  EXPECT_EQ(complete_class(kClasses, "cu"), "cup");  // before cupboard: list order
  EXPECT_EQ(complete_class(kClasses, "cupb"), "cupboard");
  EXPECT_EQ(complete_class(kClasses, "  MOB"), "Mobile Phone");  // class_key: trimmed, any case
  EXPECT_EQ(complete_class(kClasses, "mobile p"), "Mobile Phone");
  EXPECT_EQ(complete_class(kClasses, "x"), std::nullopt);
  EXPECT_EQ(complete_class(kClasses, "up"), std::nullopt);  // a prefix, not a part
  EXPECT_EQ(complete_class(kClasses, " "), std::nullopt);
}

TEST(Labeling, CompletesAnIdToTheFirstSortedIdThatStartsWithIt) {
  vmrd::testing::TempDir dir;
  Session session(copy_sample(dir));
  EXPECT_EQ(complete_id(session, "0000"), "00001");
  EXPECT_EQ(complete_id(session, "00007"), "00007");
  EXPECT_EQ(complete_id(session, "1"), std::nullopt);
  EXPECT_EQ(complete_id(session, ""), std::nullopt);
}

TEST(Labeling, ParsesAHotlistInTheListsSpelling) {
  EXPECT_EQ(parse_hotlist("pen,CUP, mobile phone ,,", kClasses),
            (std::vector<std::string>{"pen", "cup", "Mobile Phone"}));
  EXPECT_TRUE(parse_hotlist("", kClasses).empty());
  EXPECT_EQ(invalid([] { parse_hotlist("pen, Spoon", kClasses); }),
            "the hotlist's class \"Spoon\" is not in the class list");
  EXPECT_EQ(invalid([] { parse_hotlist("pen,PEN", kClasses); }), "the hotlist names \"pen\" twice");
  std::vector<std::string> many;
  std::string ten;
  for (int k = 0; k < 10; ++k) {
    many.push_back("c" + std::to_string(k));
    ten += (k ? "," : "") + many.back();
  }
  EXPECT_EQ(invalid([&] { parse_hotlist(ten, many); }),
            "the hotlist has 10 classes: at most 9 (keys 1 to 9)");
  EXPECT_EQ(parse_hotlist(ten.substr(0, ten.rfind(',')), many).size(), kMaxHotlist);
}

TEST(Labeling, RemembersTheHotlistInTheSessionFolder) {
  vmrd::testing::TempDir dir;
  const std::filesystem::path root = dir / "ds";
  std::filesystem::create_directories(root);
  EXPECT_TRUE(read_hotlist(root, kClasses).empty());  // no file yet
  write_hotlist(root, {"pen", "Mobile Phone"});
  EXPECT_EQ(hotlist_file(root), root / ".vmrd-annotate" / "hotlist.txt");
  EXPECT_EQ(read_file(hotlist_file(root)), "pen\nMobile Phone\n");
  EXPECT_EQ(read_hotlist(root, kClasses), (std::vector<std::string>{"pen", "Mobile Phone"}));
  // A class no longer in the list: the remembered hotlist is dropped, not an error.
  EXPECT_TRUE(read_hotlist(root, {"pen"}).empty());
  // No temporary is left beside it.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(root / ".vmrd-annotate")) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u);
  EXPECT_EQ(hotlist_text({"pen", "cup"}), "1 pen  2 cup");
  EXPECT_EQ(hotlist_text({}), "");
}

TEST(Labeling, ANewBoxTakesTheLastClassUsedOnceOneWasUsed) {
  StickyClass sticky;
  EXPECT_EQ(sticky.for_new_box(), std::nullopt);  // the first box of the session: the prompt
  sticky.use("cup");
  EXPECT_EQ(sticky.for_new_box(), "cup");
  sticky.use("pen");  // `c`, a hotlist key or the prompt for a box
  EXPECT_EQ(sticky.for_new_box(), "pen");
}

}  // namespace
}  // namespace vmrd::annotator

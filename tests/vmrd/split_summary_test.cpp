#include <gtest/gtest.h>

#include "vmrd/split.hpp"

namespace vmrd {
namespace {

// An image with one object of each class named.
Annotation image_of(std::initializer_list<const char*> classes) {
  Annotation a;
  int index = 0;
  for (const char* c : classes) {
    Object o;
    o.name = c;
    o.index = ++index;
    a.objects.push_back(o);
  }
  return a;
}

TEST(SplitSummary, ExactText) {
  Dataset ds;
  ds.ids = {"a", "b", "c", "d"};
  ds.annotations = {image_of({"box", "pen"}), image_of({"box"}), image_of({"Pen", "cup"}),
                    image_of({"cup", "box"})};
  SplitResult r;
  r.train = {"a", "b", "d"};
  r.test = {"c"};
  EXPECT_EQ(format_split_summary(ds, r, "trainval", "test"),
            "trainval        3 images (75.0%)\n"
            "test            1 images (25.0%)\n"
            "\n"
            "objects per image    trainval      test\n"
            "    1                   33.3%      0.0%\n"
            "    2                   66.7%    100.0%\n"
            "\n"
            "classes in both splits: 2 of 3 (classes in at least 2 images); not in both: box\n");
}

}  // namespace
}  // namespace vmrd

#include <gtest/gtest.h>

#include "vmrd/stats.hpp"

namespace vmrd {
namespace {

DatasetStats small_stats() {
  DatasetStats s;
  s.images = 2;
  s.objects = 3;
  s.difficult = 1;
  s.relations = 1;
  s.objects_per_class = {{"box", 2}, {"pen\xFF", 1}};
  s.objects_per_image = {{1, 1}, {2, 1}};
  s.pick_layers = {{1, 2}};
  return s;
}

TEST(StatsJson, ExactText) {
  Dataset ds;
  ds.splits["test"] = {"00002"};
  ds.splits["trainval"] = {"00001"};
  EXPECT_EQ(format_stats_json(ds, small_stats(), "data/x", ""),
            "{\n"
            "  \"root\": \"data/x\",\n"
            "  \"split\": null,\n"
            "  \"images\": 2,\n"
            "  \"objects\": 3,\n"
            "  \"difficult\": 1,\n"
            "  \"relations\": 1,\n"
            "  \"images_with_cycles\": 0,\n"
            "  \"objects_per_class\": {\n"
            "    \"box\": 2,\n"
            "    \"pen\\\\xFF\": 1\n"
            "  },\n"
            "  \"objects_per_image\": {\n"
            "    \"1\": 1,\n"
            "    \"2\": 1\n"
            "  },\n"
            "  \"relations_per_image\": {},\n"
            "  \"pick_layers_per_image\": {\n"
            "    \"1\": 2\n"
            "  },\n"
            "  \"splits\": {\n"
            "    \"test\": 1,\n"
            "    \"trainval\": 1\n"
            "  }\n"
            "}");
}

TEST(StatsJson, SplitNamedAndNoSplits) {
  const std::string text = format_stats_json(Dataset{}, DatasetStats{}, "d\"s", "te\tst");
  EXPECT_EQ(text.substr(0, 41), "{\n  \"root\": \"d\\\"s\",\n  \"split\": \"te\\tst\",\n");
  EXPECT_NE(text.find("\"objects_per_class\": {},\n"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 16), "  \"splits\": {}\n}");
}

}  // namespace
}  // namespace vmrd

// Scene graphs: boxes as COCO's, "on" pointing from the object on top to its support, ids unique
// over the file, and what is not carried.
#include "vmrd/conversions/scene_graph.hpp"
#include "support/objects.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vmrd/classes.hpp"

namespace vmrd {
namespace {

using json = nlohmann::json;

using testing::object;

TEST(SceneGraph, OnPointsFromTheObjectOnTopToItsSupport) {
  Dataset d;
  d.classes = vmrd_classes();
  d.ids = {"00001", "00002"};
  Annotation a;
  a.filename = "00001.jpg";
  a.size = {640, 480, 3};
  // The pen rests on the apple and on the box; the apple on the box.
  a.objects = {object("box", 4, {1, 1, 640, 480}, {}, {7, 2}),
               object("Apple ", 7, {50, 20, 120, 80}, {4}, {2}),
               object("pen", 2, {5, 5, 5, 5}, {4, 7}, {})};
  Annotation b;
  b.size = {320, 240, 3};
  b.has_filename = false;
  b.objects = {object("cup", 1, {10, 10, 20, 20}, {}, {}),
               object("knife", 2, {1, 1, 2, 2}, {1}, {})};
  b.objects[1].difficult = true;
  b.attributes = {{"verified", "yes"}};
  d.annotations = {a, b};
  ConversionReport report;
  const json j = json::parse(format_scene_graphs(d, report));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["image_id"], 1);
  EXPECT_EQ(j[0]["width"], 640);
  EXPECT_EQ(j[0]["file_name"], "00001.jpg");
  EXPECT_EQ(j[1]["file_name"], "00002.jpg");
  EXPECT_EQ(j[0]["objects"][0], json::parse(R"({"object_id": 1, "names": ["box"], "x": 0, "y": 0,
                                                "w": 640, "h": 480, "vmrd_index": 4})"));
  EXPECT_EQ(j[0]["objects"][1]["names"], json::parse(R"(["apple"])"));  // the class's name
  EXPECT_EQ(j[0]["objects"][2]["x"], 4);
  EXPECT_EQ(j[0]["objects"][2]["w"], 1);
  const json& rels = j[0]["relationships"];
  ASSERT_EQ(rels.size(), 3u);
  // apple on box, pen on box, pen on apple.
  EXPECT_EQ(rels[0], json::parse(R"({"relationship_id": 1, "predicate": "on", "subject_id": 2,
                                     "object_id": 1})"));
  EXPECT_EQ(rels[1]["subject_id"], 3);
  EXPECT_EQ(rels[1]["object_id"], 1);
  EXPECT_EQ(rels[2]["subject_id"], 3);
  EXPECT_EQ(rels[2]["object_id"], 2);
  // Ids run on over images.
  EXPECT_EQ(j[1]["objects"][0]["object_id"], 4);
  EXPECT_EQ(j[1]["relationships"][0],
            json::parse(R"({"relationship_id": 4, "predicate": "on", "subject_id": 5,
                            "object_id": 4})"));
  const std::vector<std::string> dropped = {
      "the pose/truncated/difficult flags of 1 object (scene graphs have no such fields)",
      "1 attribute of <annotation> (such as verified=\"yes\"; scene graphs have no such field)"};
  EXPECT_EQ(report.dropped, dropped);
}

TEST(SceneGraph, OneSidedAndDanglingRelations) {
  Dataset d;
  d.classes = vmrd_classes();
  d.ids = {"a"};
  Annotation a;
  // Written on the child's side only, and one naming an index no object has.
  a.objects = {object("box", 1, {1, 1, 9, 9}, {}, {}), object("pen", 2, {2, 2, 3, 3}, {1, 5}, {})};
  d.annotations = {a};
  ConversionReport report;
  const json j = json::parse(format_scene_graphs(d, report));
  ASSERT_EQ(j[0]["relationships"].size(), 1u);
  EXPECT_EQ(j[0]["relationships"][0]["subject_id"], 2);
  EXPECT_EQ(report.dropped, std::vector<std::string>{
                                "1 relation naming an <index> that no object of the image has"});
}

}  // namespace
}  // namespace vmrd

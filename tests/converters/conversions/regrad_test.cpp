// REGRAD import: the documented mrt.json example read in the direction REGRAD's generator writes
// it (a key's list = what the key rests on = VMRD <father>), boxes shifted from 0-based to
// 1-based, hidden objects left out with their relations counted, and exact error messages.
#include "vmrd/conversions/regrad.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "vmrd/conversions/conversion.hpp"
#include "vmrd/error.hpp"
#include "vmrd/types.hpp"

namespace vmrd {
namespace {

Object object(const char* name, int index, Box box, std::vector<int> parents,
              std::vector<int> children) {
  Object o;
  o.name = name;
  o.index = index;
  o.box = box;
  o.parents = std::move(parents);
  o.children = std::move(children);
  return o;
}

// REGRAD's README example, verbatim keys and lists.
constexpr const char* kDocumentedMrt =
    R"({"table-1": ["birdhouse-2", "mug-4"], "birdhouse-2": [], "vessel-3": ["mug-4"], "mug-4": []})";

std::string error_of(std::string_view info, std::string_view mrt) {
  try {
    parse_regrad_view(info, mrt, "scene_3/1/info.json", "scene_3/mrt.json");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RegradView, DocumentedExampleListIsWhatTheKeyRestsOn) {
  const char* info = R"([
    {"model_name": "table", "obj_id": 11, "bbox": [10, 20, 109, 119]},
    {"model_name": "birdhouse", "obj_id": 21, "bbox": [0, 0, 49, 59]},
    {"model_name": "vessel", "obj_id": 31, "bbox": [200, 100, 259, 179]},
    {"model_name": "mug", "obj_id": 41, "bbox": [120, 130, 149, 169]}])";
  const RegradView view = parse_regrad_view(info, kDocumentedMrt, "info.json", "mrt.json");
  // "table-1": ["birdhouse-2", "mug-4"]: the table rests on the birdhouse and the mug (two
  // parents); the mug holds up the table and the vessel (two children) and is picked last.
  const std::vector<Object> expected = {object("table", 1, {11, 21, 110, 120}, {2, 4}, {}),
                                        object("birdhouse", 2, {1, 1, 50, 60}, {}, {1}),
                                        object("vessel", 3, {201, 101, 260, 180}, {4}, {}),
                                        object("mug", 4, {121, 131, 150, 170}, {}, {1, 3})};
  EXPECT_EQ(view.annotation.objects, expected);
  EXPECT_EQ(view.hidden_objects, 0u);
  EXPECT_EQ(view.hidden_relations, 0u);
  static_assert(kRegradListNamesSupports, "the tests above assume REGRAD's documented reading");
}

TEST(RegradView, BoxBecomesOneBasedInclusive) {
  const RegradView view =
      parse_regrad_view(R"([{"model_name": "mug", "obj_id": 1, "bbox": [0, 0, 0, 0]}])",
                        R"({"mug-0": []})", "info.json", "mrt.json");
  ASSERT_EQ(view.annotation.objects.size(), 1u);
  EXPECT_EQ(view.annotation.objects[0].box, (Box{1, 1, 1, 1}));  // one pixel: width 1
  EXPECT_EQ(view.annotation.objects[0].box.width(), 1);
  EXPECT_EQ(view.annotation.objects[0].index, 0);
}

TEST(RegradView, SyntaxErrorAtLineAndColumn) {
  EXPECT_EQ(error_of("[\n  {\"obj_id\": 11,,}]", kDocumentedMrt),
            "scene_3/1/info.json:2:17: not valid JSON: syntax error while parsing object key - "
            "unexpected ','; expected string literal");
  EXPECT_EQ(error_of("[]", "{\"mug-1\": [}"),
            "scene_3/mrt.json:1:12: not valid JSON: syntax error while parsing value - "
            "unexpected '}'; expected '[', '{', or a literal");
}

// A number beyond a double is nlohmann's out_of_range, not a parse_error: it must still be a
// ParseError at the number (found by the fuzzer).
TEST(RegradView, NumberTooLargeIsAParseError) {
  EXPECT_EQ(error_of(R"([{"model_name": "mug", "obj_id": 1, "bbox": [0, 0, 1e400, 5]}])",
                     R"({"mug-0": []})"),
            "scene_3/1/info.json:1:52: not valid JSON: number overflow parsing '1e400'");
  EXPECT_EQ(error_of("[]", "{\"mug-1\":\n [2e999]}"),
            "scene_3/mrt.json:2:3: not valid JSON: number overflow parsing '2e999'");
}

TEST(RegradView, SemanticErrorsNameTheEntry) {
  EXPECT_EQ(error_of("[]", R"({"mug-7": ["box-12"]})"),
            "scene_3/mrt.json: \"mug-7\": parent \"box-12\" is not an object of the scene");
  EXPECT_EQ(error_of("[]", R"({"mug": []})"),
            "scene_3/mrt.json: \"mug\": a name must end in -<number>");
  EXPECT_EQ(error_of("[]", R"({"mug-1": [], "box-1": []})"),
            "scene_3/mrt.json: \"box-1\": number 1 is also \"mug-1\"");
  EXPECT_EQ(error_of("[]", R"({"mug-1": "box-2"})"),
            "scene_3/mrt.json: \"mug-1\": the value must be a list of names");
  EXPECT_EQ(error_of(R"([{"model_name": "mug", "obj_id": 51, "bbox": null}])", kDocumentedMrt),
            "scene_3/1/info.json: [0] (obj_id 51): \"mug-5\" is not an object of the scene "
            "(scene_3/mrt.json)");
  EXPECT_EQ(error_of(R"([{"model_name": "mug", "obj_id": 41, "bbox": [1, 2, 3]}])", kDocumentedMrt),
            "scene_3/1/info.json: [0] (obj_id 41): \"bbox\" must be null or four numbers "
            "[x_min, y_min, x_max, y_max]");
  EXPECT_EQ(error_of(R"([{"model_name": "mug", "obj_id": 41}])", kDocumentedMrt),
            "scene_3/1/info.json: [0] (obj_id 41): has no \"bbox\"");
  EXPECT_EQ(error_of(R"([{"model_name": "mug", "obj_id": "41", "bbox": null}])", kDocumentedMrt),
            "scene_3/1/info.json: [0]: \"obj_id\" must be a non-negative integer (10 k + 1)");
  EXPECT_EQ(
      error_of(R"([{"model_name": "mug", "obj_id": 41, "bbox": [5, 0, 4, 0]}])", kDocumentedMrt),
      "scene_3/1/info.json: [0] (obj_id 41): \"bbox\" has x_min > x_max or y_min > y_max");
  EXPECT_EQ(error_of(R"({"mug-4": []})", kDocumentedMrt),
            "scene_3/1/info.json: the top level must be a list of objects");
}

TEST(RegradImport, HandMadeFolder) {
  ConversionReport report;
  const std::filesystem::path input = testing::test_data_dir() / "regrad";
  std::vector<std::filesystem::path> images;
  const Dataset d = import_regrad(input, report, &images);

  const std::vector<std::string> ids = {"00001_1", "00001_2", "00002_1", "00002_2"};
  EXPECT_EQ(d.ids, ids);
  EXPECT_EQ(d.splits.at("all"), ids);
  EXPECT_EQ(d.root, input);
  EXPECT_TRUE(d.has_class_file);
  EXPECT_EQ(d.classes, (std::vector<std::string>{"birdhouse", "book", "box", "mug", "pen", "table",
                                                 "vessel"}));
  ASSERT_EQ(d.annotations.size(), 4u);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(d.annotations[i].filename, ids[i] + ".jpg");
    EXPECT_EQ(d.annotations[i].folder, "REGRAD");
  }
  // Only view 2 of scene 00001 has an rgb.jpg (640x480): it gives the size.
  EXPECT_EQ(images,
            (std::vector<std::filesystem::path>{{}, input / "00001" / "2" / "rgb.jpg", {}, {}}));
  EXPECT_TRUE(d.annotations[1].has_size);
  EXPECT_EQ(d.annotations[1].size, (ImageSize{640, 480, 3}));
  EXPECT_FALSE(d.annotations[0].has_size);
  // The documented example, all visible.
  EXPECT_EQ(d.annotations[0].objects,
            (std::vector<Object>{object("table", 1, {11, 21, 110, 120}, {2, 4}, {}),
                                 object("birdhouse", 2, {1, 1, 50, 60}, {}, {1}),
                                 object("vessel", 3, {201, 101, 260, 180}, {4}, {}),
                                 object("mug", 4, {121, 131, 150, 170}, {}, {1, 3})}));
  // The vessel is hidden ("bbox": null): gone, and the mug holds up only the table.
  EXPECT_EQ(d.annotations[1].objects,
            (std::vector<Object>{object("table", 1, {301, 201, 400.5, 281}, {2, 4}, {}),
                                 object("birdhouse", 2, {251, 211, 311, 291}, {}, {1}),
                                 object("mug", 4, {401, 221, 440, 260}, {}, {1})}));
  // A stack pen on book on box, with node 0; info.json order kept.
  EXPECT_EQ(d.annotations[2].objects,
            (std::vector<Object>{object("pen", 2, {61, 61, 91, 71}, {1}, {}),
                                 object("book", 1, {41, 41, 140, 100}, {0}, {2}),
                                 object("box", 0, {1, 1, 200, 150}, {}, {1})}));
  // The pen is not listed in this view's info.json at all.
  EXPECT_EQ(d.annotations[3].objects,
            (std::vector<Object>{object("box", 0, {6, 6, 205, 155}, {}, {1}),
                                 object("book", 1, {46, 46, 145, 105}, {0}, {})}));

  EXPECT_EQ(report.dropped,
            (std::vector<std::string>{
                "2 objects of a scene not visible in a view (\"bbox\": null or not listed), left "
                "out of it",
                "2 relations with an object not visible in the view", "13 6D poses (\"6D_pose\")",
                "7 segmentation pixel lists (\"segmentation\")",
                "4 minimum-area rectangles (\"MinAreaRect\")", "2 depth images (depth.png)",
                "1 camera parameter files (camera_info.json)",
                "1 scene state files (final_state.json)"}));
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_EQ(report.notes[0],
            "images: looked for <scene>/<view>/rgb.jpg below " + input.string() + ": found 1 of 4");
}

TEST(RegradImport, ErrorsNameTheFileBelowTheInput) {
  testing::TempDir dir;
  testing::write_text(dir.path() / "scene_3" / "mrt.json", R"({"mug-7": ["box-12"]})");
  testing::write_text(dir.path() / "scene_3" / "1" / "info.json", "[]");
  ConversionReport report;
  try {
    import_regrad(dir.path(), report);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(),
                 "scene_3/mrt.json: \"mug-7\": parent \"box-12\" is not an object of the scene");
  }
}

TEST(RegradImport, FolderWithoutScenes) {
  testing::TempDir dir;
  ConversionReport report;
  try {
    import_regrad(dir.path(), report);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.reason(), "no <scene>/mrt.json in this folder");
  }
}

}  // namespace
}  // namespace vmrd

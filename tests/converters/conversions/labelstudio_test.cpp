// Label Studio both ways: exact percents of known boxes, the labeling config, round trips of the
// fixtures and of random datasets (the same Dataset, the same grasps), relations in either
// direction, a box edited in Label Studio winning over its exact copy, an export of Label Studio
// itself without our fields, what is reported as dropped, and error messages with line:column or
// the entry.
#include "vmrd/conversions/labelstudio.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>

#include "support/objects.hpp"
#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::object;

// (Names unlike coco_test.cpp's: the unity build compiles the two together.)
Dataset ls_image(std::vector<Object> objects) {
  Dataset d;
  d.classes = vmrd_classes();
  d.ids = {"00001"};
  Annotation a;
  a.filename = "00001.jpg";
  a.size = {640, 480, 3};
  a.objects = std::move(objects);
  d.annotations = {a};
  d.splits["trainval"] = {"00001"};
  return d;
}

Dataset through_labelstudio(const Dataset& d, ConversionReport* back = nullptr) {
  ConversionReport report;
  const std::string text = format_labelstudio(d, report);
  ConversionReport local;
  return parse_labelstudio(text, "tasks.json", back ? *back : local);
}

std::string labelstudio_error(const std::string& text) {
  ConversionReport report;
  try {
    parse_labelstudio(text, "tasks.json", report);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LabelStudio, PercentsOfKnownBoxes) {
  // A 1-pixel box, a box covering the whole image, and a box of the sample.
  const Dataset d = ls_image({object("pen", 1, {5, 5, 5, 5}), object("paper", 2, {1, 1, 640, 480}),
                              object("notebook", 3, {150, 220, 360, 245})});
  ConversionReport report;
  const json j = json::parse(format_labelstudio(d, report));
  ASSERT_EQ(j.size(), 1u);
  const json& result = j[0]["annotations"][0]["result"];
  ASSERT_EQ(result.size(), 3u);
  // x = 100 (xmin - 1) / W, width = 100 (xmax - xmin + 1) / W (y, height likewise with H).
  EXPECT_EQ(result[0], json::parse(R"({"id": "o1", "type": "rectanglelabels",
    "from_name": "label", "to_name": "image", "original_width": 640, "original_height": 480,
    "image_rotation": 0, "value": {"x": 0.625, "y": 0.8333333333333334, "width": 0.15625,
    "height": 0.20833333333333334, "rotation": 0, "rectanglelabels": ["pen"]}})"));
  EXPECT_EQ(result[1]["value"], json::parse(R"({"x": 0, "y": 0, "width": 100, "height": 100,
    "rotation": 0, "rectanglelabels": ["paper"]})"));
  EXPECT_TRUE(result[1]["value"]["width"].is_number_integer());
  EXPECT_EQ(result[2]["value"], json::parse(R"({"x": 23.28125, "y": 45.625, "width": 32.96875,
    "height": 5.416666666666667, "rotation": 0, "rectanglelabels": ["notebook"]})"));
  // These come back exactly from their percents: no exact copy rides along.
  for (const json& o : j[0]["data"]["vmrd_objects"]) EXPECT_FALSE(o.contains("box")) << o;
  EXPECT_TRUE(report.dropped.empty());
  EXPECT_EQ(through_labelstudio(d), d);
}

TEST(LabelStudio, DecimalsThatBinaryCannotHoldStayExact) {
  const Dataset d = ls_image(
      {object("pen", 1, {10.1, 20.3, 30.7, 40.9}), object("cup", 2, {275.25, 10.5, 300.75, 20})});
  ConversionReport report;
  const json j = json::parse(format_labelstudio(d, report));
  EXPECT_EQ(j[0]["data"]["vmrd_objects"][0]["box"], json::parse("[10.1, 20.3, 30.7, 40.9]"));
  EXPECT_FALSE(j[0]["data"]["vmrd_objects"][1].contains("box"));  // quarters are exact
  const Dataset back = through_labelstudio(d);
  EXPECT_EQ(back.annotations[0].objects[0].box, (Box{10.1, 20.3, 30.7, 40.9}));
  EXPECT_EQ(back, d);
}

TEST(LabelStudio, AnEditedBoxWinsOverItsStaleExactCopy) {
  const Dataset d = ls_image(
      {object("pen", 1, {10.1, 20.3, 30.7, 40.9}), object("cup", 2, {100.1, 100.3, 200.7, 200.9})});
  ConversionReport report;
  json j = json::parse(format_labelstudio(d, report));
  // The pen moved in Label Studio: 10% from the left, 5% wide (64 .. 96 of 640).
  json& value = j[0]["annotations"][0]["result"][0]["value"];
  value["x"] = 10;
  value["width"] = 5;
  const Dataset back = parse_labelstudio(j.dump(), "tasks.json", report);
  EXPECT_EQ(back.annotations[0].objects[0].box, (Box{65, 20.3, 96, 40.9}));
  // Its top and bottom did not move: they stay exact. The cup was not touched: its exact copy
  // stands.
  EXPECT_EQ(back.annotations[0].objects[1].box, (Box{100.1, 100.3, 200.7, 200.9}));
  // Widened to the right only: the left edge stays exact.
  value["x"] = 100 * (10.1 - 1) / 640;
  value["width"] = 50;
  const Box widened =
      parse_labelstudio(j.dump(), "tasks.json", report).annotations[0].objects[0].box;
  EXPECT_EQ(widened.xmin, 10.1);
  EXPECT_NEAR(widened.xmax, 9.1 + 320, 1e-9);
  EXPECT_EQ(widened.ymax, 40.9);
  // A change below a millionth (to 1e-6 relative) is the same box.
  value["x"] = 100 * (10.1 - 1) / 640 * (1 + 1e-9);
  value["width"] = 100 * (30.7 - 10.1 + 1) / 640;
  EXPECT_EQ(parse_labelstudio(j.dump(), "tasks.json", report).annotations[0].objects[0].box,
            (Box{10.1, 20.3, 30.7, 40.9}));
}

TEST(LabelStudio, TheLabelingConfigHasEveryClass) {
  Dataset d = ls_image({object("spoon", 1, {5, 5, 20, 20}), object("Cup", 2, {1, 1, 9, 9})});
  d.classes = {"cup", "a<b & \"c\""};
  d.has_class_file = true;
  EXPECT_EQ(format_labelstudio_config(d),
            "<View>\n"
            "  <Image name=\"image\" value=\"$image\"/>\n"
            "  <RectangleLabels name=\"label\" toName=\"image\">\n"
            "    <Label value=\"cup\"/>\n"
            "    <Label value=\"a&lt;b &amp; &quot;c&quot;\"/>\n"
            "    <Label value=\"spoon\"/>\n"
            "  </RectangleLabels>\n"
            "  <Relations>\n"
            "    <Relation value=\"rests on\"/>\n"
            "  </Relations>\n"
            "</View>\n");
  ConversionReport report;
  const json j = json::parse(format_labelstudio(d, report));
  // The label is the class list's name; the name as written rides along.
  EXPECT_EQ(j[0]["annotations"][0]["result"][1]["value"]["rectanglelabels"], json({"cup"}));
  EXPECT_EQ(j[0]["data"]["vmrd_objects"][1]["name"], "Cup");
  EXPECT_FALSE(j[0]["data"]["vmrd_objects"][0].contains("name"));
  EXPECT_EQ(report.notes,
            std::vector<std::string>{"added 1 label for classes not in the class list: \"spoon\""});
  EXPECT_EQ(labelstudio_config_path("out/tasks.json"), fs::path("out/tasks.labeling.xml"));
  EXPECT_EQ(labelstudio_config_path("tasks"), fs::path("tasks.labeling.xml"));
  // Read back, the class the list lacked is added (and said).
  ConversionReport back_report;
  const Dataset back = through_labelstudio(d, &back_report);
  EXPECT_EQ(back.classes, (std::vector<std::string>{"cup", "a<b & \"c\"", "spoon"}));
  EXPECT_EQ(back.annotations, d.annotations);
  EXPECT_EQ(back_report.notes,
            std::vector<std::string>{"added 1 class for labels not in the class list: \"spoon\""});
}

TEST(LabelStudio, FixturesRoundTripWithTheirGrasps) {
  for (const fs::path& root :
       {testing::test_data_dir() / "sample", testing::fixtures_dir() / "vmrd-small"}) {
    testing::TempDir dir;
    const Dataset original = load_dataset(root);
    ConversionReport report;
    write_labelstudio(original, dir / "tasks.json", report);
    EXPECT_TRUE(report.dropped.empty()) << report.dropped.front();
    EXPECT_TRUE(fs::is_regular_file(dir / "tasks.labeling.xml"));
    EXPECT_EQ(read_file(dir / "tasks.labeling.xml"), format_labelstudio_config(original));
    DatasetFiles files;
    ConversionReport back_report;
    const Dataset imported = read_labelstudio(dir / "tasks.json", back_report, &files);
    EXPECT_TRUE(back_report.dropped.empty()) << back_report.dropped.front();
    Dataset same = imported;
    same.root = original.root;
    EXPECT_EQ(same, original) << root;
    // Each image's path is where the picture is; the grasps come back in their file's order.
    ASSERT_EQ(files.images.size(), original.ids.size());
    ASSERT_EQ(files.grasps.size(), original.ids.size());
    for (std::size_t k = 0; k < original.ids.size(); ++k) {
      EXPECT_EQ(read_file(files.images[k]), read_file(image_path(root, original.ids[k])));
      ASSERT_TRUE(files.grasps[k].has_value()) << original.ids[k];
      EXPECT_EQ(*files.grasps[k], read_grasps(grasp_path(root, original.ids[k])));
    }
    VmrdWriteOptions options;
    options.files = &files;
    write_vmrd_dataset(imported, dir / "back", options, &back_report);
    Dataset again = load_dataset(dir / "back");
    again.root = original.root;
    EXPECT_EQ(again, original);
    EXPECT_EQ(read_file(image_path(dir / "back", original.ids[0])),
              read_file(image_path(root, original.ids[0])));
  }
}

TEST(LabelStudio, RoundTripsRandomDatasets) {
  testing::RandomOptions options;
  options.extras = false;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    options.one_sided = seed % 2 == 0;
    options.odd_names = seed % 3 != 0;
    options.max_objects = seed % 5 == 0 ? 25 : 10;
    std::mt19937_64 rng(seed);
    Dataset d;
    d.classes = vmrd_classes();
    for (int k = 1; k <= 10; ++k) {
      const std::string id = "img" + std::to_string(k);
      Annotation a = testing::random_annotation(rng, options);
      if (k % 7 == 0) a.has_folder = false, a.folder.clear();
      if (k % 4 == 0) a.attributes = {{"verified", "yes"}};
      d.ids.push_back(id);
      d.annotations.push_back(std::move(a));
      d.splits[k % 10 == 0 ? "test" : "trainval"].push_back(id);
    }
    Dataset back = through_labelstudio(d);
    // Classes an odd name has no place for are added after the class list.
    ASSERT_GE(back.classes.size(), d.classes.size());
    back.classes.resize(d.classes.size());
    back.has_class_file = d.has_class_file;
    ASSERT_EQ(back, d) << "seed " << seed;
  }
}

TEST(LabelStudio, ImagePathsAreRelativeToTheJsonFolder) {
  testing::TempDir dir;
  fs::copy(testing::test_data_dir() / "sample", dir / "ds", fs::copy_options::recursive);
  const Dataset d = load_dataset(dir / "ds");
  ConversionReport report;
  fs::create_directories(dir / "ls");
  write_labelstudio(d, dir / "ls" / "tasks.json", report);
  const json j = json::parse(read_file(dir / "ls" / "tasks.json"));
  EXPECT_EQ(j[0]["data"]["image"], "../ds/JPEGImages/00001.jpg");
  EXPECT_EQ(j[0]["data"]["vmrd_id"], "00001");
  EXPECT_EQ(j[0]["id"], 1);
  EXPECT_EQ(j[7]["id"], 8);
  EXPECT_EQ(j[0]["data"]["vmrd_dataset"]["splits"]["test"], json({"00008"}));
  EXPECT_FALSE(j[1]["data"].contains("vmrd_dataset"));  // the first task only
  // A task deleted in Label Studio: its split entry is left out, and said.
  json fewer = j;
  fewer.erase(7);
  ConversionReport back;
  const Dataset read = parse_labelstudio(fewer.dump(), "tasks.json", back);
  EXPECT_EQ(read.splits.at("test"), std::vector<std::string>{});
  EXPECT_EQ(read.splits.at("trainval"), read.ids);
  EXPECT_EQ(back.notes, std::vector<std::string>{
                            "left out 1 split entry naming images that are not among the tasks"});
  // Without a root, the annotation's <filename>.
  EXPECT_EQ(json::parse(format_labelstudio(ls_image({}), report))[0]["data"]["image"], "00001.jpg");
}

TEST(LabelStudio, WithoutASizeThePercentsAreOfThePicture) {
  testing::TempDir dir;
  fs::copy(testing::test_data_dir() / "sample", dir / "ds", fs::copy_options::recursive);
  Dataset d = load_dataset(dir / "ds");
  d.annotations[0].size = {0, 0, 3};  // as read from an XML without <size>
  d.annotations[0].has_size = false;
  ConversionReport report;
  const json j = json::parse(format_labelstudio(d, report, dir.path()));
  EXPECT_FALSE(j[0]["data"].contains("vmrd_size"));
  EXPECT_EQ(j[0]["annotations"][0]["result"][0]["original_width"], 640);  // the JPEG's
  EXPECT_EQ(j[0]["annotations"][0]["result"][0]["original_height"], 480);
  Dataset back = through_labelstudio(d);
  back.root = d.root;
  EXPECT_EQ(back, d);
  // Without the picture there is no size to give the percents of.
  fs::remove(image_path(dir / "ds", "00001"));
  try {
    format_labelstudio(d, report);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              annotation_path(dir / "ds", "00001").string() +
                  ": no image size (<size> is missing or zero and there is no picture to read it "
                  "from), and Label Studio's boxes are percents of it");
  }
}

TEST(LabelStudio, RelationsPointFromTheChildToItsParent) {
  // The apple and the pen rest on the box; the pen also rests on the apple (two parents).
  const Dataset d = ls_image({object("box", 4, {10, 10, 300, 200}, {}, {7, 2}),
                              object("apple", 7, {50, 20, 120, 80}, {4}, {2}),
                              object("pen", 2, {60, 30, 100, 50}, {4, 7}, {})});
  ConversionReport report;
  json j = json::parse(format_labelstudio(d, report));
  json& result = j[0]["annotations"][0]["result"];
  ASSERT_EQ(result.size(), 6u);
  // from_id rests on to_id.
  EXPECT_EQ(result[3], json::parse(R"({"type": "relation", "from_id": "o2", "to_id": "o1",
                                       "direction": "right", "labels": ["rests on"]})"));
  EXPECT_EQ(result[4]["from_id"], "o3");
  EXPECT_EQ(result[4]["to_id"], "o1");
  EXPECT_EQ(result[5]["from_id"], "o3");
  EXPECT_EQ(result[5]["to_id"], "o2");
  EXPECT_EQ(j[0]["data"]["vmrd_objects"][1], json::parse(R"({"region": "o2", "index": 7,
    "difficult": 0, "truncated": 0, "pose": "Unspecified", "parents": [4], "children": [2]})"));
  EXPECT_EQ(through_labelstudio(d), d);

  // Drawn the other way round in Label Studio ("left": to_id rests on from_id), without a label:
  // the same relations.
  for (json& r : result) {
    if (r["type"] != "relation") continue;
    std::swap(r["from_id"], r["to_id"]);
    r["direction"] = "left";
    r.erase("labels");
  }
  ConversionReport left;
  EXPECT_EQ(parse_labelstudio(j.dump(), "tasks.json", left), d);
  EXPECT_TRUE(left.dropped.empty());
  // "bi" says no direction, another label another relation: dropped, and said. The lists of
  // vmrd_objects no longer agree with the relations: both sides are rebuilt from them.
  result[3]["direction"] = "bi";
  result[4]["labels"] = {"next to"};
  ConversionReport dropped;
  const Dataset back = parse_labelstudio(j.dump(), "tasks.json", dropped);
  EXPECT_EQ(back.annotations[0].objects[0].children, std::vector<int>{});
  EXPECT_EQ(back.annotations[0].objects[1].children, std::vector<int>{2});
  EXPECT_EQ(back.annotations[0].objects[2].parents, std::vector<int>{7});
  EXPECT_EQ(dropped.dropped,
            (std::vector<std::string>{"1 relation labelled other than \"rests on\" (VMRD holds "
                                      "only which object rests on which)",
                                      "1 relation with direction \"bi\" (a VMRD relation says "
                                      "which object rests on which)"}));
}

// An export of Label Studio itself ("JSON"): its own ids, timestamps, URLs, several annotations
// a task, predictions, a rotated box, a result of another type; none of our fields.
constexpr const char* kExport = R"([
  {"id": 41, "project": 3, "data": {"image": "/data/upload/3/1a2b3c4d-kitchen_01.jpg"},
   "annotations": [
     {"id": 7, "completed_by": 1, "was_cancelled": false, "ground_truth": false,
      "created_at": "2024-05-02T10:00:00.000000Z", "updated_at": "2024-05-02T10:05:00.000000Z",
      "result": [
        {"id": "Dx_aB91ISN", "type": "rectanglelabels", "from_name": "label", "to_name": "image",
         "original_width": 640, "original_height": 480, "image_rotation": 0, "origin": "manual",
         "value": {"x": 1.5625, "y": 4.166666666666667, "width": 15.625, "height": 10.416666666666666,
                   "rotation": 0, "rectanglelabels": ["cup"]}},
        {"id": "kq93Lw0pAz", "type": "rectanglelabels", "from_name": "label", "to_name": "image",
         "original_width": 640, "original_height": 480,
         "value": {"x": 0, "y": 0, "width": 100, "height": 100, "rotation": 0,
                   "rectanglelabels": ["Notebook"]}},
        {"id": "Zt0aB5r2Qe", "type": "rectanglelabels", "from_name": "label", "to_name": "image",
         "original_width": 640, "original_height": 480,
         "value": {"x": 50, "y": 50, "width": 10, "height": 5, "rotation": 90,
                   "rectanglelabels": ["spoon"]}},
        {"id": "Zt0aB5r2Qe", "type": "textarea", "from_name": "note", "to_name": "image",
         "value": {"text": ["bent"]}},
        {"type": "relation", "from_id": "Dx_aB91ISN", "to_id": "kq93Lw0pAz", "direction": "right",
         "labels": []}]},
     {"id": 8, "was_cancelled": true, "updated_at": "2024-05-03T09:00:00.000000Z", "result": []},
     {"id": 6, "was_cancelled": false, "updated_at": "2024-05-01T08:00:00.000000Z", "result": []}],
   "predictions": [{"model_version": "m1", "result": []}]},
  {"id": 42, "data": {"image": "/data/local-files/?d=pictures%2Fkitchen_02.jpg"},
   "completions": [{"result": [
     {"id": "a1", "type": "rectanglelabels", "original_width": 320, "original_height": 240,
      "value": {"x": 0, "y": 0, "width": 0.3125, "height": 0.4166666666666667,
                "rectanglelabels": ["cup"]}}]}]},
  {"id": 43, "data": {"image": "https://example.com/images/photo.jpg?X-Amz-Signature=abc"}}
])";

TEST(LabelStudio, ReadsWhatLabelStudioExports) {
  ConversionReport report;
  DatasetFiles files;
  const Dataset d = parse_labelstudio(kExport, "export.json", report, &files);
  EXPECT_EQ(d.ids, (std::vector<std::string>{"kitchen_01", "kitchen_02", "photo"}));
  EXPECT_EQ(d.splits.at("all"), d.ids);
  // VMRD's 31 classes and the labels met.
  ASSERT_EQ(d.classes.size(), 32u);
  EXPECT_EQ(d.classes.back(), "spoon");
  EXPECT_TRUE(d.has_class_file);
  const Annotation& a = d.annotations[0];
  EXPECT_EQ(a.filename, "kitchen_01.jpg");  // the upload's prefix is Label Studio's
  EXPECT_EQ(a.size, (ImageSize{640, 480, 3}));
  ASSERT_EQ(a.objects.size(), 3u);
  EXPECT_EQ(a.objects[0].name, "cup");
  EXPECT_EQ(a.objects[0].index, 1);
  EXPECT_EQ(a.objects[0].box, (Box{11, 21, 110, 70}));
  EXPECT_EQ(a.objects[1].name, "notebook");  // the class list's name
  EXPECT_EQ(a.objects[1].box, (Box{1, 1, 640, 480}));
  // Turned by 90 degrees clockwise about its top-left corner (320, 240): 64 px wide, 24 px high
  // becomes 24 wide to its left, 64 high.
  EXPECT_EQ(a.objects[2].box, (Box{297, 241, 320, 304}));
  EXPECT_EQ(a.objects[0].parents, std::vector<int>{2});  // the cup rests on the notebook
  EXPECT_EQ(a.objects[1].children, std::vector<int>{1});
  const Annotation& b = d.annotations[1];
  EXPECT_EQ(b.filename, "kitchen_02.jpg");
  EXPECT_EQ(b.objects.at(0).box, (Box{1, 1, 1, 1}));  // a 1-pixel box of 320x240
  EXPECT_TRUE(d.annotations[2].objects.empty());
  EXPECT_FALSE(d.annotations[2].has_size);  // no box says it
  EXPECT_EQ(files.images,
            (std::vector<fs::path>{"", "pictures/kitchen_02.jpg", ""}));  // local files only
  EXPECT_EQ(
      report.dropped,
      (std::vector<std::string>{
          "1 prediction (a model's predictions, not labels)",
          "2 annotations cancelled or older than another of their task (VMRD holds one an "
          "image: the latest that is not cancelled is read)",
          "1 result of other types (\"textarea\") (VMRD holds labelled boxes and their "
          "relations)",
          "1 box rotation (VMRD boxes are upright: each is the box around the rotated one)"}));
  EXPECT_EQ(report.notes, std::vector<std::string>{
                              "classes.txt: the 31 VMRD classes and 1 class found: \"spoon\""});
}

TEST(LabelStudio, RegionsAddedAndDeletedInLabelStudio) {
  Dataset d = ls_image({object("box", 4, {10, 10, 300, 200}, {}, {7}),
                        object("apple", 7, {50, 20, 120, 80}, {4}, {}),
                        object("pen", 9, {60, 30, 100, 50})});
  testing::TempDir dir;
  d.root = dir.path();
  testing::write_text(grasp_path(dir.path(), "00001"), "1 1 2 1 2 2 1 2 9\n3 3 4 3 4 4 3 4 4\n");
  ConversionReport report;
  json j = json::parse(format_labelstudio(d, report));
  json& result = j[0]["annotations"][0]["result"];
  // The pen deleted (with its grasp), a mouse drawn on the apple.
  result.erase(2);
  result.push_back(json::parse(R"({"id": "new1", "type": "rectanglelabels",
    "original_width": 640, "original_height": 480, "value": {"x": 10, "y": 10, "width": 5,
    "height": 5, "rectanglelabels": ["mouse"]}})"));
  result.push_back(json::parse(R"({"type": "relation", "from_id": "new1", "to_id": "o2",
    "direction": "right", "labels": ["rests on"]})"));
  ConversionReport back_report;
  DatasetFiles files;
  const Dataset back = parse_labelstudio(j.dump(), "tasks.json", back_report, &files);
  const Annotation& a = back.annotations[0];
  ASSERT_EQ(a.objects.size(), 3u);
  EXPECT_EQ(a.objects[0], d.annotations[0].objects[0]);
  EXPECT_EQ(a.objects[2].name, "mouse");
  EXPECT_EQ(a.objects[2].index, 8);  // after the largest index kept
  EXPECT_EQ(a.objects[2].box, (Box{65, 49, 96, 72}));
  EXPECT_EQ(a.objects[2].parents, std::vector<int>{7});
  EXPECT_EQ(a.objects[1].children, std::vector<int>{8});
  EXPECT_EQ(a.objects[1].parents, std::vector<int>{4});
  ASSERT_TRUE(files.grasps[0].has_value());
  EXPECT_EQ(format_grasps(*files.grasps[0]), "3 3 4 3 4 4 3 4 4\n");
  EXPECT_EQ(back_report.dropped,
            std::vector<std::string>{"1 grasp of boxes deleted in Label Studio"});
}

TEST(LabelStudio, ReportsWhatItDrops) {
  Dataset d = ls_image({object("pen", 1, {5, 5, 20, 20}, {}, {3}), object("cup", 2, {1, 1, 9, 9})});
  d.annotations[0].extra.push_back({"folder", -1, XmlElement{"source", {}, "VMRD", {}}});
  testing::TempDir dir;
  d.root = dir.path();
  testing::write_text(grasp_path(dir.path(), "00001"), "1 1 2 1 2 2 1 2 1\n3 3 4 3 4 4 3 4 5\n");
  ConversionReport report;
  format_labelstudio(d, report);
  EXPECT_EQ(report.dropped,
            (std::vector<std::string>{"1 grasp naming an <index> that no object of the image has",
                                      "1 unknown XML element (<source>)",
                                      "1 relation naming an <index> that no object of the image "
                                      "has"}));
}

TEST(LabelStudio, NamesThatAreNotUtf8BreakNothing) {
  Dataset d = ls_image({object("pen\xFF", 1, {5, 5, 20, 20}), object("cup", 2, {1, 1, 9, 9})});
  d.ids = {"im\xC3\x28"};
  d.splits["trainval"] = d.ids;
  ConversionReport report;
  const std::string text = format_labelstudio(d, report);
  const json j = json::parse(text);  // valid JSON, valid UTF-8
  EXPECT_EQ(j[0]["annotations"][0]["result"][0]["value"]["rectanglelabels"][0], "pen\xEF\xBF\xBD");
  EXPECT_EQ(j[0]["data"]["vmrd_id"], "im\xEF\xBF\xBD(");
  EXPECT_NE(format_labelstudio_config(d).find("<Label value=\"pen\xEF\xBF\xBD\"/>"),
            std::string::npos);
  EXPECT_EQ(report.dropped,
            std::vector<std::string>{"the bytes that are not UTF-8 of 2 names (JSON holds text "
                                     "only: each is written as U+FFFD)"});
  // It reads back, with U+FFFD in their place.
  ConversionReport back;
  const Dataset read = parse_labelstudio(text, "tasks.json", back);
  EXPECT_EQ(read.ids, std::vector<std::string>{"im\xEF\xBF\xBD("});
  EXPECT_EQ(read.annotations[0].objects[0].name, "pen\xEF\xBF\xBD");
  // Bytes that are not UTF-8 in the file are a syntax error with its place.
  EXPECT_EQ(labelstudio_error("[{\"data\": {\"image\": \"a\xFF.jpg\"}}]"),
            "tasks.json:1:23: not valid JSON: syntax error while parsing value - invalid string: "
            "ill-formed UTF-8 byte; last read: '\"a\xFF'");  // the program escapes it: \\xFF
}

TEST(LabelStudio, SyntaxErrorsHaveLineAndColumn) {
  EXPECT_EQ(labelstudio_error("[\n  {\"data\": ,}]"),
            "tasks.json:2:12: not valid JSON: syntax error while parsing value - unexpected ','; "
            "expected '[', '{', or a literal");
  EXPECT_EQ(labelstudio_error("[{\"id\": 1e400}]"),
            "tasks.json:1:9: not valid JSON: number overflow parsing '1e400'");
  EXPECT_EQ(labelstudio_error("{}"), "tasks.json: the top level must be an array of tasks");
}

TEST(LabelStudio, EntryErrorsNameTheEntry) {
  const std::string box = R"({"id": "r1", "type": "rectanglelabels", "original_width": 640,
    "original_height": 480, "value": {"x": 1, "y": 2, "width": 3, "height": 4,
    "rectanglelabels": ["cup"]}})";
  // A task whose annotation has the box and `extra` after it.
  const auto task = [&](const std::string& extra) {
    return R"([{"data": {"image": "a.jpg"}}, {"data": {"image": "b.jpg"}, "annotations": [
      {"result": [)" +
           box + extra + "]}]}]";
  };
  const std::string at = "tasks.json: tasks[1].annotations[0].result[1]: ";
  auto edited = [&](const char* key, const char* what) {
    json b = json::parse(box);
    b["value"].erase(key);
    if (what) b["value"][key] = json::parse(what);
    return labelstudio_error(task(", " + b.dump()));
  };
  EXPECT_EQ(edited("x", nullptr), at + "\"value\" has no \"x\"");
  EXPECT_EQ(edited("y", "\"2\""), at + "\"value.y\" must be a number");
  EXPECT_EQ(edited("width", "0"), at + "\"value.width\" and \"value.height\" must be positive");
  EXPECT_EQ(edited("rectanglelabels", "[\"cup\", \"pen\"]"),
            at + "\"value.rectanglelabels\" must be one label");
  EXPECT_EQ(edited("rectanglelabels", "[\" \"]"), at + "label \" \" is not a class name");
  json no_size = json::parse(box);
  no_size.erase("original_width");
  EXPECT_EQ(labelstudio_error(task(", " + no_size.dump())), at + "has no \"original_width\"");
  EXPECT_EQ(labelstudio_error(task(", " + box)), at + "region id \"r1\" is given twice");
  json rotated = json::parse(box);
  rotated["id"] = "r2";
  rotated["image_rotation"] = 90;
  EXPECT_EQ(labelstudio_error(task(", " + rotated.dump())),
            at + "\"image_rotation\" must be 0 (the boxes of a rotated image are not read)");
  EXPECT_EQ(labelstudio_error(task(R"(, {"type": "relation", "from_id": "r1", "to_id": "zz"})")),
            at + "\"to_id\" \"zz\" is not a region of the annotation");
  EXPECT_EQ(labelstudio_error(task(R"(, {"type": "relation", "from_id": "r1"})")),
            at + "has no \"to_id\"");
  EXPECT_EQ(labelstudio_error(
                task(R"(, {"type": "relation", "from_id": "r1", "to_id": "r1", "direction": 1})")),
            at + "\"direction\" must be a string");
  EXPECT_EQ(labelstudio_error(task(R"(, {"type": "relation", "from_id": "r1", "to_id": "r1",
                                        "direction": "up"})")),
            at + "\"direction\" must be \"right\", \"left\" or \"bi\"");
  EXPECT_EQ(labelstudio_error(task(R"(, {"value": {}})")), at + "has no \"type\"");
  EXPECT_EQ(labelstudio_error(task(", 7")), at + "must be an object");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "a.jpg"}, "annotations": [{"id": 1}]}])"),
            "tasks.json: tasks[0].annotations[0]: has no \"result\"");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "a.jpg"}, "annotations": [
                                  {"result": [], "was_cancelled": "no"}]}])"),
            "tasks.json: tasks[0].annotations[0]: \"was_cancelled\" must be true or false");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "a.jpg"}, "completions": {}}])"),
            "tasks.json: tasks[0]: \"completions\" must be an array");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"img": "a.jpg"}}])"),
            "tasks.json: tasks[0]: \"data\" has no \"image\"");
  EXPECT_EQ(labelstudio_error(R"([{"id": 3}])"), "tasks.json: tasks[0]: has no \"data\"");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "x/a.jpg"}}, {"data": {"image": "a.png"}}])"),
            "tasks.json: tasks[1]: image \"a\" is also tasks[0]");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "a.jpg", "vmrd_id": "../a"}}])"),
            "tasks.json: tasks[0]: \"data.vmrd_id\" \"../a\" cannot name a file");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "a.jpg", "vmrd_objects": [{"index": 1}]}}])"),
            "tasks.json: tasks[0].data.vmrd_objects[0]: has no \"region\"");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "a.jpg", "vmrd_objects": [
                                  {"region": "o1", "index": 1, "grasps": [[1, 2]]}]}}])"),
            "tasks.json: tasks[0].data.vmrd_objects[0]: \"grasps\" must be an array of grasps, "
            "each eight numbers x1, y1, ..., x4, y4");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "a.jpg", "vmrd_dataset": {
                                  "classes": ["cup", "Cup"], "class_file": true, "splits": {}}}}])"),
            "tasks.json: tasks[0].data.vmrd_dataset: class \"Cup\" is given twice");
  EXPECT_EQ(labelstudio_error(R"([{"data": {"image": "a.jpg", "vmrd_dataset": {
                                  "classes": [], "class_file": true, "splits": []}}}])"),
            "tasks.json: tasks[0].data.vmrd_dataset: \"splits\" must be an object");
}

}  // namespace
}  // namespace vmrd

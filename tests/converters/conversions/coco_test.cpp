// COCO both ways: exact box conversion at the edges, relations and their direction, round trips
// over random datasets with multi-parent relations, what is reported as dropped, error messages
// with file and entry, and a file written by other tools' conventions.
#include "vmrd/conversions/coco.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <random>

#include "support/objects.hpp"
#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/image_header.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/pictures/render.hpp"
#include "vmrd/scene/synth.hpp"
#include "vmrd/staged_folder.hpp"
#include "vmrd/validators/validate.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {
namespace {

using testing::folder_bytes;

namespace fs = std::filesystem;
using json = nlohmann::json;

using testing::object;

Dataset one_image(std::vector<Object> objects) {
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

Dataset random_dataset(std::uint64_t seed, int count, const testing::RandomOptions& options) {
  std::mt19937_64 rng(seed);
  Dataset d;
  d.classes = vmrd_classes();
  for (int k = 1; k <= count; ++k) {
    char id[16];
    std::snprintf(id, sizeof id, "%05d", k);
    Annotation a = testing::random_annotation(rng, options);
    if (k % 3 == 0) a.filename = std::string(id) + ".jpg";
    if (k % 7 == 0) a.has_folder = false, a.folder.clear();
    d.ids.emplace_back(id);
    d.annotations.push_back(std::move(a));
    d.splits[k % 10 == 0 ? "test" : "trainval"].emplace_back(id);
  }
  return d;
}

Dataset round_trip(const Dataset& d, ConversionReport* report = nullptr) {
  ConversionReport local;
  const std::string text = format_coco(d, report ? *report : local);
  ConversionReport back;
  return parse_coco(text, "coco.json", back);
}

std::string parse_error(const std::string& text) {
  ConversionReport report;
  try {
    parse_coco(text, "coco.json", report);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

// A small synthetic dataset with grasps and relations: 12 images (a test split of one).
const fs::path& synthetic_dataset() {
  static testing::TempDir dir;
  static const fs::path root = [] {
    SynthOptions options;
    options.images = 12;
    options.seed = 4;
    options.width = 320;
    options.height = 240;
    options.scene.max_objects = 6;
    synthesize_dataset(dir / "ds", options);
    return dir / "ds";
  }();
  return root;
}

TEST(Coco, BoxConversionAtTheEdges) {
  ConversionReport report;
  // A 1-pixel box, a box covering the whole image and a decimal box.
  const Dataset d = one_image({object("pen", 1, {5, 5, 5, 5}), object("paper", 2, {1, 1, 640, 480}),
                               object("cup", 3, {275.25, 10.5, 300.75, 20})});
  const json j = json::parse(format_coco(d, report));
  EXPECT_EQ(j["annotations"][0]["bbox"], json::parse("[4, 4, 1, 1]"));
  EXPECT_EQ(j["annotations"][0]["area"], 1);
  EXPECT_EQ(j["annotations"][1]["bbox"], json::parse("[0, 0, 640, 480]"));
  EXPECT_EQ(j["annotations"][1]["area"], 640 * 480);
  EXPECT_EQ(j["annotations"][2]["bbox"], json::parse("[274.25, 9.5, 26.5, 10.5]"));
  EXPECT_FALSE(j["annotations"][0].contains("vmrd_box"));  // exact without help
  EXPECT_FALSE(j["annotations"][2].contains("vmrd_box"));
  // Integers are written as integers, as COCO files have them.
  EXPECT_TRUE(j["annotations"][0]["bbox"][0].is_number_integer());
  const Dataset back = round_trip(d);
  EXPECT_EQ(back.annotations[0].objects[0].box, (Box{5, 5, 5, 5}));
  EXPECT_EQ(back.annotations[0].objects[1].box, (Box{1, 1, 640, 480}));
  EXPECT_EQ(back.annotations[0].objects[2].box, (Box{275.25, 10.5, 300.75, 20}));
}

TEST(Coco, DecimalsThatBinaryCannotHoldStayExact) {
  // 10.1 - 1 and back is not exact in doubles; the VMRD box rides along.
  const Dataset d = one_image({object("pen", 1, {10.1, 20.3, 30.7, 40.9})});
  ConversionReport report;
  const json j = json::parse(format_coco(d, report));
  EXPECT_TRUE(j["annotations"][0].contains("vmrd_box"));
  EXPECT_EQ(round_trip(d).annotations[0].objects[0].box, (Box{10.1, 20.3, 30.7, 40.9}));
}

TEST(Coco, RelationsPointFromParentToChild) {
  // The apple and the pen rest on the box; the pen also rests on the apple (two parents).
  const Dataset d = one_image({object("box", 4, {10, 10, 300, 200}, {}, {7, 2}),
                               object("apple", 7, {50, 20, 120, 80}, {4}, {2}),
                               object("pen", 2, {60, 30, 100, 50}, {4, 7}, {})});
  ConversionReport report;
  const json j = json::parse(format_coco(d, report));
  ASSERT_EQ(j["relationships"].size(), 3u);
  // subject: the parent (the support); object: the child, which rests on it.
  EXPECT_EQ(j["relationships"][0], json::parse(R"({"image_id": 1, "subject_id": 1,
                                                   "object_id": 2, "predicate": "parent"})"));
  EXPECT_EQ(j["relationships"][1]["subject_id"], 1);
  EXPECT_EQ(j["relationships"][1]["object_id"], 3);
  EXPECT_EQ(j["relationships"][2]["subject_id"], 2);
  EXPECT_EQ(j["relationships"][2]["object_id"], 3);
  EXPECT_EQ(j["annotations"][1]["vmrd_index"], 7);
  EXPECT_EQ(j["annotations"][0]["category_id"], class_position(vmrd_classes(), "box") + 1);
  EXPECT_EQ(j["categories"].size(), 31u);
  EXPECT_EQ(j["categories"][0], json::parse(R"({"id": 1, "name": "box", "supercategory":
                                                "object"})"));
  EXPECT_EQ(j["images"][0]["file_name"], "00001.jpg");
  EXPECT_EQ(j["images"][0]["vmrd_id"], "00001");
  EXPECT_TRUE(report.dropped.empty());
  EXPECT_EQ(round_trip(d), d);
}

TEST(Coco, RelationsFromRelationshipsAloneRebuildBothSides) {
  // Without the vmrd_parents/vmrd_children lists (another tool wrote the file), the
  // relationships make both sides.
  ConversionReport report;
  json j = json::parse(format_coco(one_image({object("box", 4, {10, 10, 300, 200}, {}, {7}),
                                              object("apple", 7, {50, 20, 120, 80}, {4}, {})}),
                                   report));
  for (json& a : j["annotations"]) a.erase("vmrd_parents"), a.erase("vmrd_children");
  const Dataset back = parse_coco(j.dump(), "coco.json", report);
  EXPECT_EQ(back.annotations[0].objects[0].children, std::vector<int>{7});
  EXPECT_EQ(back.annotations[0].objects[1].parents, std::vector<int>{4});
  // Lists that disagree with relationships lose: relationships are what other tools edit.
  j["annotations"][1]["vmrd_parents"] = json::array();
  j["annotations"][0]["vmrd_children"] = json::array();
  j["annotations"][1]["vmrd_children"] = json::array();
  j["annotations"][0]["vmrd_parents"] = json::array();
  EXPECT_EQ(parse_coco(j.dump(), "coco.json", report).annotations[0].objects[1].parents,
            std::vector<int>{4});
}

TEST(Coco, RoundTripsRandomDatasets) {
  testing::RandomOptions options;
  options.extras = false;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    options.one_sided = seed % 2 == 0;
    options.odd_names = seed % 3 != 0;
    options.max_objects = seed % 5 == 0 ? 25 : 10;
    const Dataset d = random_dataset(seed, 12, options);
    Dataset back = round_trip(d);
    // Classes an odd name has no place for are added after the class list.
    ASSERT_GE(back.classes.size(), d.classes.size());
    EXPECT_TRUE(std::equal(d.classes.begin(), d.classes.end(), back.classes.begin()));
    back.classes = d.classes;
    ASSERT_EQ(back, d) << "seed " << seed;
  }
}

TEST(Coco, RoundTripsThroughFiles) {
  testing::TempDir dir;
  testing::RandomOptions options;
  options.extras = false;
  testing::write_random_dataset(dir / "in", 30, 7, options);
  const Dataset original = load_dataset(dir / "in");
  ConversionReport report;
  write_coco(original, dir / "coco.json", report);
  Dataset imported = read_coco(dir / "coco.json", report);
  write_vmrd_dataset(imported, dir / "out", false, dir.path(), &report);
  Dataset back = load_dataset(dir / "out");
  back.root = original.root;
  EXPECT_EQ(back, original);
  // A split export keeps only that split's images and list.
  LoadOptions split;
  split.split = "test";
  const Dataset test = load_dataset(dir / "in", split);
  const Dataset test_back = round_trip(test);
  EXPECT_EQ(test_back.ids, test.ids);
  ASSERT_EQ(test_back.splits.size(), 1u);
  EXPECT_EQ(test_back.splits.at("test"), test.ids);
}

TEST(Coco, AnnotationAttributesRoundTrip) {
  // LabelImg's verified="yes" (the annotator writes it too) travels as vmrd_attributes.
  testing::TempDir dir;
  testing::RandomOptions options;
  options.extras = false;
  testing::write_random_dataset(dir / "in", 3, 5, options);
  Dataset d = load_dataset(dir / "in");
  d.annotations[0].attributes = {{"verified", "yes"}, {"note", "a \"b\""}};
  d.annotations[2].attributes = {{"verified", "no"}};
  const Dataset back = round_trip(d);
  ASSERT_EQ(back.annotations.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(back.annotations[k], d.annotations[k]) << k;
  const std::string image = R"({"categories": [], "annotations": [], "images": [{"id": 1,
    "width": 9, "height": 9, "vmrd_id": "a", "vmrd_attributes": )";
  EXPECT_EQ(parse_error(image + R"([["verified"]]}]})"),
            "coco.json: images[0]: \"vmrd_attributes\" must be an array of [name, value] strings");
  EXPECT_EQ(parse_error(image + R"({"verified": "yes"}}]})"),
            "coco.json: images[0]: \"vmrd_attributes\" must be an array of [name, value] strings");
}

TEST(Coco, ReportsWhatItDrops) {
  testing::TempDir dir;
  testing::RandomOptions options;
  options.extras = false;
  testing::write_random_dataset(dir / "in", 3, 3, options);
  // Unknown XML elements are dropped; two grasps of an object are not (they ride along).
  Annotation a = read_annotation(dir / "in" / "Annotations" / "00001.xml");
  XmlElement source{"source", {}, "", {XmlElement{"database", {}, "VMRD", {}}}};
  a.extra.push_back({"folder", -1, source});
  a.objects[0].extra.push_back({"name", -1, XmlElement{"occluded", {}, "0", {}}});
  write_annotation(dir / "in" / "Annotations" / "00001.xml", a);
  fs::create_directories(dir / "in" / "Grasps");
  const std::string index =
      std::to_string(read_annotation(dir / "in" / "Annotations" / "00002.xml").objects.at(0).index);
  write_file_atomic(dir / "in" / "Grasps" / "00002.txt",
                    "1 1 5 1 5 5 1 5 " + index + "\n2 2 6 2 6 6 2 6 " + index + "\n");
  const Dataset d = load_dataset(dir / "in");
  ConversionReport report;
  format_coco(d, report);
  EXPECT_EQ(report.dropped,
            (std::vector<std::string>{"2 unknown XML elements (<occluded>, <source>)"}));
}

TEST(Coco, ClassesNotInTheListBecomeCategories) {
  const Dataset d = one_image({object("spoon", 1, {5, 5, 20, 20}), object("Cup", 2, {1, 1, 9, 9})});
  ConversionReport report;
  const json j = json::parse(format_coco(d, report));
  EXPECT_EQ(j["categories"].size(), 32u);
  EXPECT_EQ(j["categories"][31]["name"], "spoon");
  EXPECT_EQ(j["annotations"][0]["category_id"], 32);
  EXPECT_EQ(j["annotations"][1]["vmrd_name"], "Cup");  // the name as written
  EXPECT_EQ(report.notes, std::vector<std::string>{
                              "added 1 category for classes not in the class list: \"spoon\""});
}

TEST(Coco, ReadsFilesOfOtherTools) {
  ConversionReport report;
  const fs::path file = testing::test_data_dir() / "convert" / "coco" / "instances.json";
  const Dataset d = read_coco(file, report);
  // Categories in id order make the class list.
  EXPECT_EQ(d.classes, (std::vector<std::string>{"notebook", "cup"}));
  EXPECT_TRUE(d.has_class_file);
  EXPECT_EQ(d.ids, (std::vector<std::string>{"kitchen_01", "kitchen_02"}));
  EXPECT_EQ(d.splits.at("all"), d.ids);
  const Annotation& a = d.annotations[0];
  EXPECT_EQ(a.filename, "kitchen_01.jpg");
  EXPECT_EQ(a.size, (ImageSize{640, 480, 3}));
  ASSERT_EQ(a.objects.size(), 3u);
  EXPECT_EQ(a.objects[0].name, "cup");
  EXPECT_EQ(a.objects[0].box, (Box{11, 21, 110, 70}));
  EXPECT_EQ(a.objects[0].index, 1);
  EXPECT_EQ(a.objects[1].box, (Box{1, 1, 640, 480}));  // the whole image
  EXPECT_EQ(a.objects[2].box, (Box{201.5, 31.25, 210.5, 30.25 + 10.05}));
  // The cup rests on the notebook; "next to" has no place in VMRD.
  EXPECT_EQ(a.objects[0].parents, std::vector<int>{2});
  EXPECT_EQ(a.objects[1].children, std::vector<int>{1});
  EXPECT_TRUE(a.objects[2].parents.empty());
  EXPECT_EQ(d.annotations[1].objects[0].box, (Box{1, 1, 1, 1}));  // a 1-pixel box
  // The one polygon is the box itself (as format_coco writes it): nothing is lost.
  EXPECT_EQ(report.dropped,
            (std::vector<std::string>{
                "1 relationship with a predicate other than \"parent\" (VMRD holds only which "
                "object rests on which)"}));
}

TEST(Coco, SegmentationIsTheBoxAsAPolygon) {
  // The box's four corners in COCO's pixel-edge coordinates, clockwise from the top-left:
  // [[x, y, x + w, y, x + w, y + h, x, y + h]] of the bbox written; area w * h, the polygon's.
  const Dataset d = one_image({object("pen", 1, {5, 5, 5, 5}), object("paper", 2, {1, 1, 640, 480}),
                               object("cup", 3, {275.25, 10.5, 300.75, 20})});
  ConversionReport report;
  const std::string text = format_coco(d, report);
  json j = json::parse(text);
  EXPECT_EQ(j["annotations"][0]["segmentation"], json::parse("[[4, 4, 5, 4, 5, 5, 4, 5]]"));
  EXPECT_TRUE(j["annotations"][0]["segmentation"][0][0].is_number_integer());
  EXPECT_EQ(j["annotations"][0]["area"], 1);
  EXPECT_EQ(j["annotations"][1]["segmentation"], json::parse("[[0, 0, 640, 0, 640, 480, 0, 480]]"));
  EXPECT_EQ(j["annotations"][1]["area"], 307200);
  EXPECT_EQ(j["annotations"][2]["segmentation"],
            json::parse("[[274.25, 9.5, 300.75, 9.5, 300.75, 20, 274.25, 20]]"));
  EXPECT_EQ(j["annotations"][2]["area"], 278.25);

  // Read back, the box's polygon holds nothing more than the box: nothing dropped.
  ConversionReport back;
  EXPECT_EQ(parse_coco(text, "coco.json", back), d);
  EXPECT_TRUE(back.dropped.empty());
  // The same rectangle from another tool (another first corner, the other way round), an empty
  // segmentation: nothing dropped either. A real polygon and an RLE mask are accepted, their
  // shape dropped and counted; the box is the bbox's.
  j["annotations"][0]["segmentation"] = json::parse("[[5, 5, 5, 4, 4, 4, 4, 5]]");
  j["annotations"][1]["segmentation"] = json::parse("[[0, 0, 100, 0, 50, 80]]");
  j["annotations"][2]["segmentation"] =
      json::parse(R"({"counts": [0, 5, 10], "size": [480, 640]})");
  ConversionReport other;
  Dataset read = parse_coco(j.dump(), "coco.json", other);
  EXPECT_EQ(read, d);
  EXPECT_EQ(other.dropped, std::vector<std::string>{"2 segmentations (VMRD has boxes only)"});
  j["annotations"][1]["segmentation"] = json::parse("[[]]");
  j["annotations"][2]["segmentation"] = json::parse(R"({"counts": "PPY01", "size": [480, 640]})");
  ConversionReport rle;
  EXPECT_EQ(parse_coco(j.dump(), "coco.json", rle), d);
  EXPECT_EQ(rle.dropped, std::vector<std::string>{"1 segmentation (VMRD has boxes only)"});
}

TEST(Coco, GraspsRideAlongAndComeBackToTheByte) {
  const fs::path& ds = synthetic_dataset();
  testing::TempDir dir;
  const Dataset d = load_dataset(ds);
  ConversionReport report;
  write_coco(d, dir / "coco.json", report);
  EXPECT_TRUE(report.dropped.empty()) << report.dropped.front();
  // Each annotation has its object's grasps, x1, y1, ..., x4, y4 in the grasp file's own
  // coordinates (plain image coordinates, not shifted like boxes).
  const json j = json::parse(read_file(dir / "coco.json"));
  std::size_t grasps = 0, next = 0;
  for (std::size_t k = 0; k < d.ids.size(); ++k) {
    const std::vector<Grasp> file = read_grasps(grasp_path(ds, d.ids[k]));
    std::vector<Grasp> carried;
    for (const Object& o : d.annotations[k].objects) {
      const json& a = j["annotations"][next++];
      ASSERT_EQ(a["vmrd_index"], o.index);
      for (const json& g : a["vmrd_grasps"]) {
        ASSERT_EQ(g.size(), 8u);
        Grasp grasp;
        grasp.object_index = o.index;
        for (int c = 0; c < 4; ++c) grasp.corners[c] = {g[2 * c].get<double>(), g[2 * c + 1]};
        carried.push_back(grasp);
      }
    }
    EXPECT_EQ(carried, file) << d.ids[k];
    grasps += file.size();
  }
  EXPECT_GT(grasps, 50u);
  // Listed object by object in the objects' order, as vmrd synth writes them: no line numbers.
  for (const json& a : j["annotations"]) EXPECT_FALSE(a.contains("vmrd_grasp_lines"));

  // coco -> vmrd: the folder comes back byte for byte (annotations, images, grasp files, split
  // lists, classes.txt).
  DatasetFiles files;
  ConversionReport back_report;
  const Dataset back = read_coco(dir / "coco.json", back_report, &files);
  EXPECT_TRUE(back_report.dropped.empty());
  ASSERT_EQ(files.grasps.size(), d.ids.size());
  VmrdWriteOptions options;
  options.images_from = dir.path();
  options.files = &files;
  const VmrdWriteResult written = write_vmrd_dataset(back, dir / "back", options, &back_report);
  EXPECT_EQ(written.images, 12u);
  EXPECT_EQ(written.grasp_files, 12u);
  EXPECT_EQ(back_report.notes, std::vector<std::string>{"copied 12 of 12 images"});
  EXPECT_TRUE(folder_bytes(dir / "back") == folder_bytes(ds));
  Dataset again = load_dataset(dir / "back");
  again.root = d.root;
  EXPECT_EQ(again, d);
}

TEST(Coco, GraspsWithoutTheirObjectAreSaidAndBadOnesRefused) {
  testing::TempDir dir;
  testing::RandomOptions options;
  options.extras = false;
  testing::write_random_dataset(dir / "in", 2, 5, options);
  Dataset d = load_dataset(dir / "in");
  const int index = d.annotations[0].objects[0].index;
  fs::create_directories(dir / "in" / "Grasps");
  write_file_atomic(grasp_path(dir / "in", d.ids[0]),
                    "1 2 3 4 5 6 7 8 " + std::to_string(index) + "\n-0.0 0.5 1 1 1 2 0 2 9999\n");
  ConversionReport report;
  const json j = json::parse(format_coco(d, report));
  EXPECT_EQ(report.dropped,
            std::vector<std::string>{"1 grasp naming an <index> that no object of the image has"});
  EXPECT_EQ(j["annotations"][0]["vmrd_grasps"], json::parse("[[1, 2, 3, 4, 5, 6, 7, 8]]"));
  // An image without a grasp file has no "vmrd_grasps"; one with a file has it on every
  // annotation (empty where an object has none).
  const std::size_t first_of_second = d.annotations[0].objects.size();
  EXPECT_FALSE(j["annotations"][first_of_second].contains("vmrd_grasps"));
  if (d.annotations[0].objects.size() > 1) {
    EXPECT_EQ(j["annotations"][1]["vmrd_grasps"], json::array());
  }
  // A bad grasp file is named with its line and column.
  write_file_atomic(grasp_path(dir / "in", d.ids[1]), "1 2 3\n");
  ConversionReport bad;
  try {
    format_coco(d, bad);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(grasp_path(dir / "in", d.ids[1]).string() + ":1:", 0), 0u)
        << e.what();
  }
  // A COCO file without the field reads as before: no grasps.
  DatasetFiles files;
  ConversionReport none;
  read_coco(testing::test_data_dir() / "convert" / "coco" / "instances.json", none, &files);
  EXPECT_EQ(files.grasps, (std::vector<std::optional<std::vector<Grasp>>>(2)));
  // A bad field is refused, naming the entry.
  const std::string head = R"({"categories": [{"id": 1, "name": "cup"}],
    "images": [{"id": 3, "width": 640, "height": 480}], "annotations": [
    {"id": 5, "image_id": 3, "category_id": 1, "bbox": [1, 2, 3, 4], "vmrd_grasps": )";
  const std::string what =
      "coco.json: annotations[0]: \"vmrd_grasps\" must be an array of grasps, each eight numbers "
      "x1, y1, ..., x4, y4";
  EXPECT_EQ(parse_error(head + "[[1, 2, 3]]}]}"), what);
  EXPECT_EQ(parse_error(head + "[1, 2, 3, 4, 5, 6, 7, 8]}]}"), what);
  EXPECT_EQ(parse_error(head + "{}}]}"), what);
}

TEST(Coco, GraspsComeBackInTheOrderOfTheirFile) {
  // Grasps not listed object by object: each keeps its line (vmrd_grasp_lines).
  Dataset d =
      one_image({object("box", 4, {10, 10, 300, 200}), object("pen", 2, {60, 30, 100, 50})});
  testing::TempDir dir;
  d.root = dir.path();
  const std::string file = "1 1 2 1 2 2 1 2 2\n3 3 4 3 4 4 3 4 4\n5 5 6 5 6 6 5 6 2\n";
  testing::write_text(grasp_path(dir.path(), "00001"), file);
  ConversionReport report;
  const std::string text = format_coco(d, report);
  const json j = json::parse(text);
  EXPECT_EQ(j["annotations"][0]["vmrd_grasps"], json::parse("[[3, 3, 4, 3, 4, 4, 3, 4]]"));
  EXPECT_EQ(j["annotations"][0]["vmrd_grasp_lines"], json::parse("[2]"));
  EXPECT_EQ(j["annotations"][1]["vmrd_grasp_lines"], json::parse("[1, 3]"));
  DatasetFiles files;
  parse_coco(text, "coco.json", report, &files);
  ASSERT_TRUE(files.grasps.at(0).has_value());
  EXPECT_EQ(format_grasps(*files.grasps[0]), file);
  // Without the lines (a tool dropped them), object by object.
  json edited = j;
  for (json& a : edited["annotations"]) a.erase("vmrd_grasp_lines");
  parse_coco(edited.dump(), "coco.json", report, &files);
  EXPECT_EQ(format_grasps(*files.grasps[0]),
            "3 3 4 3 4 4 3 4 4\n1 1 2 1 2 2 1 2 2\n5 5 6 5 6 6 5 6 2\n");
  edited["annotations"][1]["vmrd_grasp_lines"] = json::parse("[1]");
  EXPECT_EQ(parse_error(edited.dump()),
            "coco.json: annotations[1]: \"vmrd_grasp_lines\" must give the line of each of "
            "\"vmrd_grasps\"");
}

TEST(Coco, ImagesAreFoundWhereverTheJsonIsWritten) {
  const fs::path& ds = synthetic_dataset();
  testing::TempDir dir;
  const Dataset d = load_dataset(ds);
  // file_name is the image's path relative to the JSON file's folder.
  ConversionReport report;
  fs::create_directories(dir / "elsewhere" / "deeper");
  write_coco(d, dir / "elsewhere" / "deeper" / "instances.json", report);
  const json j = json::parse(read_file(dir / "elsewhere" / "deeper" / "instances.json"));
  const std::string up = fs::relative(ds, dir / "elsewhere" / "deeper").string();
  EXPECT_EQ(j["images"][0]["file_name"], up + "/JPEGImages/00001.jpg");
  EXPECT_EQ(j["images"][11]["file_name"], up + "/JPEGImages/00012.jpg");
  EXPECT_EQ(j["images"][0]["vmrd_filename"], "00001.jpg");  // the XML's own, unchanged
  EXPECT_EQ(json::parse(format_coco(d, report, ds))["images"][0]["file_name"],
            "JPEGImages/00001.jpg");
  // Read from there: every image is found and copied.
  DatasetFiles files;
  ConversionReport back;
  const Dataset imported = read_coco(dir / "elsewhere" / "deeper" / "instances.json", back, &files);
  EXPECT_EQ(files.images[0], dir / "elsewhere" / "deeper" / up / "JPEGImages" / "00001.jpg");
  VmrdWriteOptions options;
  options.images_from = dir / "elsewhere" / "deeper";
  options.files = &files;
  write_vmrd_dataset(imported, dir / "out", options, &back);
  EXPECT_EQ(back.notes, std::vector<std::string>{"copied 12 of 12 images"});
  for (const std::string& id : d.ids) {
    EXPECT_EQ(read_file(image_path(dir / "out", id)), read_file(image_path(ds, id))) << id;
  }
}

// JPEGImages/<id>.jpg is the one name the toolkit reads; a PNG is copied there with its bytes
// (the toolkit reads pictures by their content), not as JPEGImages/<id>.png, which no command
// would read.
TEST(Coco, AnImageOfAnotherTypeIsCopiedUnderTheOneNameTheToolkitReads) {
  testing::TempDir dir;
  const fs::path png = dir / "picture.png";
  write_png(png, cv::Mat(30, 40, CV_8UC3, cv::Scalar(40, 120, 200)));
  const ImageHeader header = read_image_header(png);
  ASSERT_EQ(header, (ImageHeader{"png", 40, 30, 3}));
  json coco = {
      {"images",
       {{{"id", 7},
         {"file_name", "picture.png"},
         {"width", header.width},
         {"height", header.height}}}},
      {"annotations", {{{"id", 1}, {"image_id", 7}, {"category_id", 1}, {"bbox", {2, 3, 10, 12}}}}},
      {"categories", {{{"id", 1}, {"name", "box"}}}}};
  write_file_atomic(dir / "instances.json", coco.dump());
  ConversionReport report;
  DatasetFiles files;
  const Dataset d = read_coco(dir / "instances.json", report, &files);
  ASSERT_EQ(d.ids.size(), 1u);
  VmrdWriteOptions options;
  options.images_from = dir.path();
  options.files = &files;
  write_vmrd_dataset(d, dir / "out", options, &report);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "out" / "JPEGImages"))
    names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{d.ids[0] + ".jpg"});
  EXPECT_EQ(read_file(image_path(dir / "out", d.ids[0])), read_file(png));
  for (const auto& f : validators::validate_dataset(dir / "out").findings) {
    EXPECT_NE(f.code.rfind("image-", 0), 0u) << validators::format_finding(f);
  }
}

TEST(Coco, AnImportThatFailsMidwayLeavesNothing) {
  const fs::path& ds = synthetic_dataset();
  testing::TempDir dir;
  const Dataset d = load_dataset(ds);
  VmrdWriteOptions options;
  options.images_from = ds;
  int calls = 0;
  options.cancelled = [&]() -> bool {
    if (++calls > 5) throw std::runtime_error("disk on fire");
    return false;
  };
  EXPECT_THROW(write_vmrd_dataset(d, dir / "out", options), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir.path()));
  calls = 0;
  options.cancelled = [&] { return ++calls > 5; };
  fs::create_directory(dir / "empty");
  EXPECT_THROW(write_vmrd_dataset(d, dir / "empty", options), Cancelled);
  EXPECT_TRUE(fs::is_empty(dir / "empty"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(Coco, SyntaxErrorsHaveLineAndColumn) {
  EXPECT_EQ(parse_error("{\"images\": [],\n \"annotations\": [,]}"),
            "coco.json:2:18: not valid JSON: syntax error while parsing value - unexpected ','; "
            "expected '[', '{', or a literal");
  EXPECT_EQ(parse_error("{\"images\": [{\"id\": 1e400}]}"),
            "coco.json:1:20: not valid JSON: number overflow parsing '1e400'");
  EXPECT_EQ(parse_error("[]"), "coco.json: the top level must be an object");
}

TEST(Coco, EntryErrorsNameTheEntry) {
  const std::string head = R"({"categories": [{"id": 1, "name": "cup"}],
    "images": [{"id": 3, "width": 640, "height": 480, "file_name": "a.jpg"}], "annotations": [
    {"id": 5, "image_id": 3, "category_id": 1, "bbox": [1, 2, 3, 4]})";
  EXPECT_EQ(
      parse_error(head + R"(, {"id": 6, "image_id": 3, "category_id": 1, "bbox": [1, 2, 3]}]})"),
      "coco.json: annotations[1]: \"bbox\" must be four numbers");
  EXPECT_EQ(parse_error(head +
                        R"(, {"id": 6, "image_id": 99, "category_id": 1, "bbox": [1, 2, 3, 4]}]})"),
            "coco.json: annotations[1]: image_id 99 is not an image");
  EXPECT_EQ(
      parse_error(head + R"(, {"id": 6, "image_id": 3, "category_id": 4, "bbox": [1, 2, 3, 4]}]})"),
      "coco.json: annotations[1]: category_id 4 is not a category");
  EXPECT_EQ(
      parse_error(head + R"(, {"id": 5, "image_id": 3, "category_id": 1, "bbox": [1, 2, 3, 4]}]})"),
      "coco.json: annotations[1]: annotation id 5 is given twice");
  EXPECT_EQ(
      parse_error(head + R"(, {"id": 6, "image_id": 3, "category_id": 1, "bbox": [1, 2, 0, 4]}]})"),
      "coco.json: annotations[1]: \"bbox\" width and height must be positive");
  EXPECT_EQ(
      parse_error(head + R"(], "relationships": [{"image_id": 3, "subject_id": 5, "object_id": 8,
            "predicate": "parent"}]})"),
      "coco.json: relationships[0]: object_id 8 is not an annotation of image 3");
  EXPECT_EQ(parse_error(head + R"(], "relationships": [{"image_id": 3, "subject_id": 5}]})"),
            "coco.json: relationships[0]: has no \"object_id\"");
  EXPECT_EQ(parse_error(R"({"categories": [], "annotations": [], "images": [{"id": 1}]})"),
            "coco.json: images[0]: has no \"width\"");
  EXPECT_EQ(parse_error(R"({"categories": [{"id": 1, "name": "cup"}, {"id": 2, "name": " Cup"}],
                            "annotations": [], "images": []})"),
            "coco.json: categories[1]: category \" Cup\" is the same class as categories[0]");
  EXPECT_EQ(parse_error(R"({"categories": [], "annotations": []})"),
            "coco.json: has no \"images\"");
}

}  // namespace
}  // namespace vmrd

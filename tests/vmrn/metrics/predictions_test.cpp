// The predictions file: what it reads, what it refuses (with the image and the entry), and
// read(write(p)) == p.
#include "vmrn/metrics/predictions.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <ostream>
#include <random>
#include <stdexcept>

#include "support/random_annotation.hpp"
#include "support/random_predictions.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"

namespace vmrn {
namespace {

using vmrd::Relation;

// The example of docs/evaluation.md (and of the shared metrics.md).
const char* const kExample = R"({
  "format": "vmrd-predictions",
  "version": 1,
  "relation_score_threshold": 0.5,
  "images": [
    {
      "id": "00042",
      "detections": [
        {"label": "cup", "score": 0.97, "box": [12.0, 30.5, 140.0, 200.0]}
      ],
      "relations": [
        {"subject": 0, "object": 2, "label": "parent"},
        {"subject": 1, "object": 0, "scores": [0.1, 0.7, 0.2]}
      ],
      "gt_relations": [
        {"subject": 3, "object": 1, "label": "none"}
      ]
    }
  ]
})";

// The message of the ParseError thrown for `text`, or "" when none is thrown.
std::string error_of(std::string_view text) {
  try {
    parse_predictions(text, "pred.json");
  } catch (const vmrd::ParseError& e) {
    return e.what();
  }
  return "";
}

// A file with one image whose body is `image` (the text inside its braces).
std::string one_image(const std::string& image) {
  return R"({"format": "vmrd-predictions", "version": 1, "images": [{)" + image + "}]}";
}

TEST(Predictions, ExampleWithOutOfRangeDetectionIsRefused) {
  // The documented example names detection 2 of an image with one detection: refused.
  EXPECT_EQ(error_of(kExample),
            "pred.json: image \"00042\" (images[0]), relations[0]: detection position 2 is out "
            "of range: the image has 1 detection (positions 0 to 0)");
}

TEST(Predictions, ReadsEveryField) {
  const Predictions p = parse_predictions(one_image(R"("id": "00042",
        "detections": [{"label": "cup", "score": 0.97, "box": [12.0, 30.5, 140.0, 200.0]},
                       {"label": "mobile phone", "score": 1, "box": [1, 2, 3, 4]},
                       {"label": " Knife", "score": -2.5e-1, "box": [5, 6, 5, 6]}],
        "relations": [{"subject": 0, "object": 2, "label": "parent"},
                      {"subject": 1, "object": 0, "scores": [0.1, 0.7, 0.2]},
                      {"object": 1, "subject": 2, "label": "none"}],
        "gt_relations": [{"subject": 3, "object": 1, "label": "child"}])"),
                                          "pred.json");
  ASSERT_EQ(p.images.size(), 1u);
  EXPECT_FALSE(p.relation_score_threshold.has_value());
  const ImagePredictions& im = p.images[0];
  EXPECT_EQ(im.id, "00042");
  ASSERT_EQ(im.detections.size(), 3u);
  EXPECT_EQ(im.detections[0], (Detection{"cup", 0.97, {12.0, 30.5, 140.0, 200.0}}));
  EXPECT_EQ(im.detections[1], (Detection{"mobile phone", 1.0, {1, 2, 3, 4}}));
  EXPECT_EQ(im.detections[2], (Detection{" Knife", -0.25, {5, 6, 5, 6}}));
  ASSERT_EQ(im.relations.size(), 3u);
  EXPECT_EQ(im.relations[0], (PairPrediction{0, 2, Relation::parent}));
  EXPECT_EQ(im.relations[1], (PairPrediction{1, 0, RelationScores{0.1, 0.7, 0.2}}));
  EXPECT_EQ(im.relations[2], (PairPrediction{2, 1, Relation::none}));
  ASSERT_TRUE(im.gt_relations.has_value());
  EXPECT_EQ(*im.gt_relations, (std::vector<PairPrediction>{{3, 1, Relation::child}}));
}

TEST(Predictions, OptionalKeys) {
  const Predictions p = parse_predictions(
      R"({"images": [{"id": "a"}, {"id": "b", "gt_relations": []}], "version": 1,
          "relation_score_threshold": 0.25, "format": "vmrd-predictions"})",
      "pred.json");
  ASSERT_EQ(p.images.size(), 2u);
  EXPECT_EQ(p.relation_score_threshold, 0.25);
  EXPECT_TRUE(p.images[0].detections.empty());
  EXPECT_TRUE(p.images[0].relations.empty());
  EXPECT_FALSE(p.images[0].gt_relations.has_value());  // absent: not given
  ASSERT_TRUE(p.images[1].gt_relations.has_value());   // given, and empty
  EXPECT_TRUE(p.images[1].gt_relations->empty());
  EXPECT_EQ(parse_predictions(R"({"format": "vmrd-predictions", "version": 1, "images": []})", "x")
                .images.size(),
            0u);
}

TEST(Predictions, FormatIsOneImagePerLine) {
  Predictions p;
  p.relation_score_threshold = 0.5;
  ImagePredictions a;
  a.id = "00001";
  a.detections = {{"cup", 0.97, {12, 30.5, 140, 200}}, {"knife", 0.1, {1, 1, 2, 2}}};
  a.relations = {{0, 1, Relation::parent}, {1, 0, RelationScores{0.1, 0.7, 0.2}}};
  a.gt_relations = std::vector<PairPrediction>{{3, 1, Relation::none}};
  ImagePredictions b;
  b.id = "say \"hi\"\t";
  p.images = {a, b};
  EXPECT_EQ(format_predictions(p),
            "{\n"
            "  \"format\": \"vmrd-predictions\",\n"
            "  \"version\": 1,\n"
            "  \"relation_score_threshold\": 0.5,\n"
            "  \"images\": [\n"
            "    {\"id\": \"00001\", \"detections\": [{\"label\": \"cup\", \"score\": 0.97, "
            "\"box\": [12, 30.5, 140, 200]}, {\"label\": \"knife\", \"score\": 0.1, \"box\": [1, "
            "1, 2, 2]}], \"relations\": [{\"subject\": 0, \"object\": 1, \"label\": \"parent\"}, "
            "{\"subject\": 1, \"object\": 0, \"scores\": [0.1, 0.7, 0.2]}], \"gt_relations\": "
            "[{\"subject\": 3, \"object\": 1, \"label\": \"none\"}]},\n"
            "    {\"id\": \"say \\\"hi\\\"\\t\", \"detections\": [], \"relations\": []}\n"
            "  ]\n"
            "}\n");
  EXPECT_EQ(parse_predictions(format_predictions(p), "x"), p);
  EXPECT_EQ(format_predictions(Predictions{}),
            "{\n  \"format\": \"vmrd-predictions\",\n  \"version\": 1,\n  \"images\": []\n}\n");
}

TEST(Predictions, RoundTripOfRandomPredictions) {
  std::mt19937_64 rng(7);
  const std::vector<std::string>& classes = vmrd::vmrd_classes();
  for (int round = 0; round < 40; ++round) {
    std::vector<std::string> ids;
    std::vector<vmrd::Annotation> annotations;
    vmrd::testing::RandomOptions ro;
    ro.min_objects = 0;
    ro.max_objects = 9;
    for (int k = 0; k < 25; ++k) {
      ids.push_back("img" + std::to_string(round) + "_" + std::to_string(k));
      annotations.push_back(vmrd::testing::random_annotation(rng, ro));
    }
    vmrd::testing::RandomPredictionOptions po;
    po.decimals = round % 2 == 0;
    po.gt_relations = round % 3 != 0;
    Predictions p = vmrd::testing::random_predictions(ids, annotations, classes, round, po);
    if (round % 4 == 0) p.relation_score_threshold.reset();
    const std::string text = format_predictions(p);
    const Predictions back = parse_predictions(text, "x");
    ASSERT_EQ(back, p) << text.substr(0, 2000);
    EXPECT_EQ(format_predictions(back), text);
  }
}

TEST(Predictions, WriteAndReadAFile) {
  vmrd::testing::TempDir dir;
  Predictions p;
  p.images.push_back({"00007", {{"apple", 0.5, {1.25, 2, 30, 40}}}, {}, std::nullopt});
  write_predictions(dir / "pred.json", p);
  EXPECT_EQ(read_predictions(dir / "pred.json"), p);
  EXPECT_THROW(
      {
        try {
          read_predictions(dir / "missing.json");
        } catch (const vmrd::ParseError& e) {
          EXPECT_EQ(e.path(), (dir / "missing.json").string());
          throw;
        }
      },
      vmrd::ParseError);
}

TEST(Predictions, NotJsonGivesLineAndColumn) {
  EXPECT_EQ(error_of("{\"format\": \"vmrd-predictions\",\n \"version\": 1,\n \"images\": [}"),
            "pred.json:3:13: not valid JSON: syntax error while parsing value - unexpected '}'; "
            "expected '[', '{', or a literal");
  EXPECT_EQ(error_of(""),
            "pred.json:1:1: not valid JSON: syntax error while parsing value - unexpected end "
            "of input; expected '[', '{', or a literal");
  EXPECT_EQ(error_of("{\"images\": [], \"format\": \"vmrd-predictions\", \"version\": 1} x"),
            "pred.json:1:60: not valid JSON: syntax error while parsing value - invalid "
            "literal; last read: '1} x'; expected end of input");
  EXPECT_EQ(error_of("{\n  \"format\": tru\n}"),
            "pred.json:2:16: not valid JSON: syntax error while parsing value - invalid "
            "literal; last read: '\"format\": tru<U+000A>'");
  // Numbers beyond a double are not JSON numbers here, and strings must be UTF-8.
  EXPECT_EQ(error_of("{\"format\": \"vmrd-predictions\", \"version\": 1, \"images\": [{\"id\": "
                     "\"a\", \"detections\": [{\"label\": \"cup\", \"score\": -1e400"),
            "pred.json:1:115: not valid JSON: number overflow parsing '-1e400'");
  EXPECT_EQ(error_of("{\"format\": \"vmrd-\xff\"}"),
            "pred.json:1:18: not valid JSON: syntax error while parsing value - invalid string: "
            "ill-formed UTF-8 byte; last read: '\"vmrd-\xff'");
}

struct BadCase {
  const char* what;
  std::string text;
  std::string message;
};

// Test logs name the case, not its bytes.
void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.what;
}

class BadPredictions : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadPredictions, AreRefusedNamingTheEntry) {
  EXPECT_EQ(error_of(GetParam().text), "pred.json: " + GetParam().message);
}

const std::string kDet = R"({"label": "cup", "score": 0.9, "box": [1, 2, 3, 4]})";
const std::string kTwoDets = R"("detections": [)" + kDet + ", " + kDet + "]";

INSTANTIATE_TEST_SUITE_P(
    Predictions, BadPredictions,
    ::testing::Values(
        BadCase{"not an object", "[]", "the file must hold a JSON object, not an array"},
        BadCase{"a number", "5", "the file must hold a JSON object, not a number (5)"},
        BadCase{"wrong format", R"({"format": "coco", "version": 1, "images": []})",
                "\"format\" is \"coco\": this is not a vmrd-predictions file (\"format\" must be "
                "\"vmrd-predictions\")"},
        BadCase{"format not a string", R"({"format": 1})",
                "\"format\" must be the string \"vmrd-predictions\", not a number (1)"},
        BadCase{"wrong version", R"({"format": "vmrd-predictions", "version": 2, "images": []})",
                "version 2 is not supported: this reader knows version 1"},
        BadCase{"version as text", R"({"format": "vmrd-predictions", "version": "1"})",
                "\"version\" must be the integer 1, not a string (\"1\")"},
        BadCase{"version as float", R"({"format": "vmrd-predictions", "version": 1.0})",
                "\"version\" must be the integer 1, not 1.0"},
        BadCase{"no format", R"({"version": 1, "images": []})", "has no \"format\""},
        BadCase{"no version", R"({"format": "vmrd-predictions", "images": []})",
                "has no \"version\""},
        BadCase{"no images", R"({"format": "vmrd-predictions", "version": 1})",
                "has no \"images\""},
        BadCase{"unknown key", R"({"format": "vmrd-predictions", "version": 1, "image": []})",
                "unknown key \"image\" (the keys here are \"format\", \"version\", "
                "\"relation_score_threshold\", \"images\")"},
        BadCase{"repeated key",
                R"({"format": "vmrd-predictions", "version": 1, "version": 1, "images": []})",
                "\"version\" is given twice"},
        BadCase{"images not an array",
                R"({"format": "vmrd-predictions", "version": 1, "images": {}})",
                "\"images\" must be an array, not an object"},
        BadCase{"image not an object",
                R"({"format": "vmrd-predictions", "version": 1, "images": [{"id": "a"}, 5]})",
                "images[1]: an entry of \"images\" must be an object, not a number (5)"},
        BadCase{"image without id", one_image(kTwoDets), "images[0]: has no \"id\""},
        BadCase{"id not a string", one_image(R"("id": 42)"),
                "images[0]: \"id\" must be a string, not a number (42)"},
        BadCase{"unknown image key", one_image(R"("id": "a", "detection": [])"),
                "image \"a\" (images[0]): unknown key \"detection\" (the keys here are \"id\", "
                "\"detections\", \"relations\", \"gt_relations\")"},
        BadCase{"error before the id is read",
                one_image(R"("detections": [{"label": 7}], "id": "late")"),
                "image \"late\" (images[0]), detections[0]: \"label\" must be a class name (a "
                "string), not a number (7)"},
        BadCase{"empty label",
                one_image(
                    R"("id": "a", "detections": [{"label": "", "score": 1, "box": [1, 1, 1, 1]}])"),
                "image \"a\" (images[0]), detections[0]: \"label\" is empty: it must be a class "
                "name"},
        BadCase{"score as text",
                one_image(R"("id": "a", "detections": [{"label": "cup", "score": "high"}])"),
                "image \"a\" (images[0]), detections[0]: \"score\" must be a number, not a "
                "string (\"high\")"},
        BadCase{"missing score",
                one_image(R"("id": "a", "detections": [{"label": "cup", "box": [1, 1, 1, 1]}])"),
                "image \"a\" (images[0]), detections[0]: has no \"score\""},
        BadCase{"box of three",
                one_image(
                    R"("id": "a", "detections": [{"label": "cup", "score": 1, "box": [1, 1, 1]}])"),
                "image \"a\" (images[0]), detections[0]: \"box\" must be four numbers [xmin, "
                "ymin, xmax, ymax], not 3"},
        BadCase{
            "box of five",
            one_image(
                R"("id": "a", "detections": [{"label": "cup", "score": 1, "box": [1, 1, 1, 1, 1]}])"),
            "image \"a\" (images[0]), detections[0]: \"box\" must be four numbers [xmin, "
            "ymin, xmax, ymax], not 5"},
        BadCase{
            "box with null",
            one_image(
                R"("id": "a", "detections": [{"label": "cup", "score": 1, "box": [1, null, 1, 1]}])"),
            "image \"a\" (images[0]), detections[0]: \"box\" must hold numbers, not null"},
        BadCase{"box xmin > xmax",
                one_image(R"("id": "a", "detections": [)" + kDet +
                          R"(, {"label": "cup", "score": 1, "box": [30.5, 1, 20, 1]}])"),
                "image \"a\" (images[0]), detections[1]: \"box\" has xmin 30.5 > xmax 20 (a box "
                "is [xmin, ymin, xmax, ymax])"},
        BadCase{
            "box ymin > ymax",
            one_image(
                R"("id": "a", "detections": [{"label": "cup", "score": 1, "box": [1, 9, 2, 8]}])"),
            "image \"a\" (images[0]), detections[0]: \"box\" has ymin 9 > ymax 8 (a box is "
            "[xmin, ymin, xmax, ymax])"},
        BadCase{"unknown relation label",
                one_image(R"("id": "a", )" + kTwoDets +
                          R"(, "relations": [{"subject": 0, "object": 1, "label": "on"}])"),
                "image \"a\" (images[0]), relations[0]: unknown relation label \"on\" (a label is "
                "\"parent\", \"child\" or \"none\")"},
        BadCase{
            "label and scores",
            one_image(
                R"("id": "a", )" + kTwoDets +
                R"(, "relations": [{"subject": 0, "object": 1, "label": "none", "scores": [1, 0, 0]}])"),
            "image \"a\" (images[0]), relations[0]: has both \"label\" and \"scores\": give "
            "one"},
        BadCase{"neither label nor scores",
                one_image(R"("id": "a", )" + kTwoDets +
                          R"(, "relations": [{"subject": 0, "object": 1}])"),
                "image \"a\" (images[0]), relations[0]: has neither \"label\" nor \"scores\""},
        BadCase{"two scores",
                one_image(R"("id": "a", )" + kTwoDets +
                          R"(, "relations": [{"subject": 0, "object": 1, "scores": [0.5, 0.5]}])"),
                "image \"a\" (images[0]), relations[0]: \"scores\" must be three numbers "
                "[p_parent, p_child, p_none], not 2"},
        BadCase{
            "scores with text",
            one_image(R"("id": "a", )" + kTwoDets +
                      R"(, "relations": [{"subject": 0, "object": 1, "scores": [0.5, "x", 0]}])"),
            "image \"a\" (images[0]), relations[0]: \"scores\" must hold numbers, not a "
            "string (\"x\")"},
        BadCase{
            "position out of range",
            one_image(
                R"("id": "a", )" + kTwoDets +
                R"(, "relations": [{"subject": 0, "object": 1, "label": "none"}, {"subject": 2, "object": 0, "label": "none"}])"),
            "image \"a\" (images[0]), relations[1]: detection position 2 is out of range: "
            "the image has 2 detections (positions 0 to 1)"},
        BadCase{"negative position",
                one_image(R"("id": "a", )" + kTwoDets +
                          R"(, "relations": [{"subject": -1, "object": 0, "label": "none"}])"),
                "image \"a\" (images[0]), relations[0]: detection position -1 is out of range: "
                "the image has 2 detections (positions 0 to 1)"},
        BadCase{
            "relations before detections are checked at the end of the image",
            one_image(R"("id": "a", "relations": [{"subject": 0, "object": 1, "label": "none"}])"),
            "image \"a\" (images[0]), relations[0]: detection position 0 is out of range: "
            "the image has 0 detections"},
        BadCase{"a detection with itself",
                one_image(R"("id": "a", )" + kTwoDets +
                          R"(, "relations": [{"subject": 1, "object": 1, "label": "none"}])"),
                "image \"a\" (images[0]), relations[0]: detection position 1 is both subject and "
                "object"},
        BadCase{"fractional position",
                one_image(R"("id": "a", )" + kTwoDets +
                          R"(, "relations": [{"subject": 0.5, "object": 1, "label": "none"}])"),
                "image \"a\" (images[0]), relations[0]: \"subject\" must be an integer, not 0.5"},
        BadCase{"ground truth with itself",
                one_image(
                    R"("id": "a", "gt_relations": [{"subject": 3, "object": 3, "label": "none"}])"),
                "image \"a\" (images[0]), gt_relations[0]: ground-truth index 3 is both subject "
                "and object"},
        BadCase{"gt_relations not an array", one_image(R"("id": "a", "gt_relations": 1)"),
                "image \"a\" (images[0]): \"gt_relations\" must be an array, not a number (1)"},
        BadCase{"unknown relation key",
                one_image(R"("id": "a", "gt_relations": [{"subject": 3, "objet": 1}])"),
                "image \"a\" (images[0]), gt_relations[0]: unknown key \"objet\" (the keys here "
                "are \"subject\", \"object\", \"label\", \"scores\")"},
        BadCase{"an id twice",
                R"({"format": "vmrd-predictions", "version": 1,
                    "images": [{"id": "a"}, {"id": "b"}, {"id": "a"}]})",
                "image \"a\" (images[2]): the id was already given by images[0]"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name;
      for (char c : std::string(info.param.what)) {
        name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      }
      return name;
    });

TEST(Predictions, WriterRefusesWhatTheReaderWould) {
  auto message = [](const Predictions& p) {
    try {
      format_predictions(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Predictions p;
  p.images.push_back({"a", {{"cup", std::nan(""), {1, 1, 2, 2}}}, {}, std::nullopt});
  EXPECT_EQ(message(p),
            "image \"a\" (images[0]), detections[0]: \"score\" must be a finite number, not nan");
  p.images[0].detections[0].score = 1;
  p.images[0].relations = {{0, 1, Relation::none}};
  EXPECT_EQ(message(p),
            "image \"a\" (images[0]), relations[0]: detection position 1 is out of range: the "
            "image has 1 detection (positions 0 to 0)");
  p.images[0].relations.clear();
  p.images.push_back(p.images[0]);
  EXPECT_EQ(message(p), "image \"a\" (images[1]): the id was already given by images[0]");
  p.images.pop_back();
  p.images[0].detections[0].label = "caf\xc3";
  EXPECT_EQ(message(p), "class name \"caf\xc3\" is not valid UTF-8: JSON cannot hold it");
  p.images[0].detections[0].label = "caf\xc3\xa9";
  EXPECT_EQ(parse_predictions(format_predictions(p), "x"), p);
}

}  // namespace
}  // namespace vmrn

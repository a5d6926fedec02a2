// One minimal dataset per check: the code, severity, file and line of each finding.
#include "vmrd/validators/validate.hpp"
#include "vmrd/geometry.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>

#include "support/jpeg_stub.hpp"
#include "support/temp_dir.hpp"
#include "validators/annotation_text.hpp"
#include "vmrd/error.hpp"

namespace vmrd::validators {
namespace {

namespace fs = std::filesystem;

using testing::annotation;
using testing::box;
using testing::object;

using testing::kBox;
using testing::kPen;

class Validate : public ::testing::Test {
 protected:
  // A valid one-image dataset; tests then break one thing.
  void SetUp() override {
    write("Annotations/00001.xml", annotation(kPen + kBox));
    write("JPEGImages/00001.jpg", testing::jpeg_header_stub(640, 480));
    write("ImageSets/Main/trainval.txt", "00001\n");
  }
  void write(const std::string& rel, const std::string& text) {
    testing::write_text(dir_ / rel, text);
  }
  std::vector<Finding> run(ValidateOptions options = {}) {
    return validate_dataset(dir_.path(), options).findings;
  }
  // The only finding, which must have this code.
  Finding only(const std::string& code, ValidateOptions options = {}) {
    const auto f = run(options);
    EXPECT_EQ(f.size(), 1u) << describe(f);
    if (f.empty()) return {};
    EXPECT_EQ(f[0].code, code) << describe(f);
    return f[0];
  }
  static std::string describe(const std::vector<Finding>& f) {
    std::string s;
    for (const auto& x : f) s += format_finding(x) + "\n";
    return s;
  }
  testing::TempDir dir_;
};

TEST_F(Validate, CleanDatasetHasNoFindings) {
  EXPECT_TRUE(run().empty()) << describe(run());
}

TEST_F(Validate, SharedFixtureIsClean) {
  const auto r = validate_dataset(testing::fixtures_dir() / "vmrd-small");
  EXPECT_EQ(r.annotations, 60u);
  EXPECT_TRUE(r.findings.empty()) << describe(r.findings);
}

TEST_F(Validate, BundledSampleIsClean) {
  const auto r = validate_dataset(testing::test_data_dir() / "sample");
  EXPECT_TRUE(r.findings.empty()) << describe(r.findings);
}

TEST_F(Validate, XmlMalformed) {
  write("Annotations/00001.xml", "<annotation>\n  <object>\n</annotation>\n");
  const Finding f = only("xml-malformed");
  EXPECT_EQ(f.severity, Severity::error);
  EXPECT_EQ(f.file, "Annotations/00001.xml");
  EXPECT_EQ(f.line, 3);
  EXPECT_EQ(f.column, 3);
  EXPECT_EQ(format_finding(f),
            "Annotations/00001.xml:3:3: error: [xml-malformed] XML is not well formed: Start-end "
            "tags mismatch");
}

TEST_F(Validate, EveryStructuralProblemOfAFileIsReported) {
  write("Annotations/00001.xml",
        annotation("  <object>\n    <name>pen</name>\n    <bndbox><xmin>a</xmin><ymin>1</ymin>"
                   "<xmax>2</xmax></bndbox>\n    <index>1</index>\n  </object>\n" +
                   kBox));
  const auto f = run();
  // In file order. The box lists 1 as its child, and object 1 has no <father> to say whether it
  // agrees: no relation-one-sided about what cannot be read.
  ASSERT_EQ(f.size(), 4u) << describe(f);
  EXPECT_EQ(f[0].message, "<object> has no <father>");
  EXPECT_EQ(f[0].line, 5);
  EXPECT_EQ(f[1].message, "<object> has no <children>");
  EXPECT_EQ(f[2].code, "missing-element");
  EXPECT_EQ(f[2].message, "<bndbox> has no <ymax>");
  EXPECT_EQ(f[3].code, "bad-number");
  EXPECT_EQ(f[3].line, 7);
  EXPECT_EQ(f[3].column, 13);
  EXPECT_EQ(f[3].object, 1);
}

TEST_F(Validate, BadNumberAndDuplicateElementAndUnexpectedElement) {
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 50, 50), "<num>2</num>", "<n>3</n>") +
                   object(2, "box", box(5, 5, 200, 200), "", "<num>1</num>")
                       .replace(0, 11, "  <object>\n    <index>2</index>\n")));
  const auto f = run();
  ASSERT_EQ(f.size(), 2u) << describe(f);
  EXPECT_EQ(f[0].code, "unexpected-element");
  EXPECT_EQ(f[0].line, 10);
  EXPECT_EQ(f[1].code, "duplicate-element");
  EXPECT_EQ(f[1].line, 16);
}

TEST_F(Validate, BoxInverted) {
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(50, 10, 10, 50), "<num>2</num>", "") + kBox));
  const Finding f = only("box-inverted");
  EXPECT_EQ(f.line, 7);
  EXPECT_EQ(f.object, 1);
  EXPECT_EQ(f.message, "box (50, 10, 10, 50) has xmin > xmax");
}

TEST_F(Validate, BoxOutsideTheRealImage) {
  // 640 wide: xmax 640 is the last pixel column; 641 is beyond it.
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 640, 480), "<num>2</num>", "") +
                   object(2, "box", box(1, 1, 641, 200), "", "<num>1</num>")));
  const Finding f = only("box-outside-image");
  EXPECT_EQ(f.line, 14);
  EXPECT_EQ(f.object, 2);
  EXPECT_EQ(f.message,
            "box (1, 1, 641, 200) reaches beyond the 640x480 image (1-based: 1..640, 1..480)");
  // A box at 0 is outside too (boxes are 1-based).
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(0, 10, 50, 50), "<num>2</num>", "") + kBox));
  EXPECT_EQ(only("box-outside-image").object, 1);
}

TEST_F(Validate, DuplicateIndex) {
  write("Annotations/00001.xml", annotation(object(1, "pen", box(10, 10, 50, 50), "", "") +
                                            object(1, "box", box(5, 5, 200, 200), "", "")));
  const Finding f = only("duplicate-index");
  EXPECT_EQ(f.line, 15);
  EXPECT_EQ(f.message, "index 1 is also the index of the object at line 5");
}

TEST_F(Validate, MissingRelationTarget) {
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 50, 50), "<num>2</num><num>7</num>", "") + kBox));
  const Finding f = only("missing-relation-target");
  EXPECT_EQ(f.line, 9);
  EXPECT_EQ(f.object, 1);
  EXPECT_EQ(f.message, "<father> of object 1 (pen) names index 7, which no object has");
}

TEST_F(Validate, SelfRelation) {
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 50, 50), "<num>2</num>", "<num>1</num>") + kBox));
  const Finding f = only("self-relation");
  EXPECT_EQ(f.line, 10);
  EXPECT_EQ(f.message, "object 1 (pen) names itself in <children>");
}

TEST_F(Validate, RelationCycleNamesTheCycle) {
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 50, 50), "<num>2</num>", "<num>3</num>") +
                   object(2, "box", box(5, 5, 200, 200), "<num>3</num>", "<num>1</num>") +
                   object(3, "cup", box(300, 300, 400, 400), "<num>1</num>", "<num>2</num>")));
  const Finding f = only("relation-cycle");
  EXPECT_EQ(f.severity, Severity::error);
  EXPECT_EQ(f.line, 5);
  EXPECT_EQ(f.message,
            "the relations form a cycle, each resting on the next: 1 (pen) -> 2 (box) -> 3 (cup) "
            "-> 1 (pen)");
}

TEST_F(Validate, RelationOneSidedBothWays) {
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 50, 50), "<num>2</num>", "") +
                   object(2, "box", box(5, 5, 200, 200), "", "")));
  Finding f = only("relation-one-sided");
  EXPECT_EQ(f.severity, Severity::warning);
  EXPECT_EQ(f.line, 9);
  EXPECT_EQ(f.message, "object 1 (pen) rests on 2 (box), but 2 does not list 1 in <children>");
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 50, 50), "", "") +
                   object(2, "box", box(5, 5, 200, 200), "", "<num>1</num>")));
  f = only("relation-one-sided");
  EXPECT_EQ(f.line, 17);
  EXPECT_EQ(f.object, 2);
  EXPECT_EQ(f.message,
            "object 1 (pen) rests on 2 (box) (its <children>), but 1 does not list 2 in <father>");
}

TEST_F(Validate, UnknownClassAndClassOptions) {
  write("Annotations/00001.xml",
        annotation(object(1, " Spoon", box(10, 10, 50, 50), "<num>2</num>", "") + kBox));
  Finding f = only("unknown-class");
  EXPECT_EQ(f.line, 6);
  EXPECT_EQ(f.message, "class ' Spoon' is not in the class list");
  ValidateOptions options;
  options.classes = {"spoon", "box"};
  EXPECT_TRUE(run(options).empty());
  write("classes.txt", "spoon\nbox\n");
  EXPECT_TRUE(run().empty());
}

TEST_F(Validate, ClassNamesAreTrimmedAndLowerCased) {
  write("Annotations/00001.xml",
        annotation(object(1, "  PEN ", box(10, 10, 50, 50), "<num>2</num>", "") + kBox));
  EXPECT_TRUE(run().empty()) << describe(run());
}

TEST_F(Validate, ClassListMalformed) {
  write("classes.txt", "pen\n\nbox\n");
  const Finding f = only("class-list-malformed");
  EXPECT_EQ(f.file, "classes.txt");
  EXPECT_EQ(f.line, 2);
}

TEST_F(Validate, ImageMissingUnreadableAndSize) {
  fs::remove(dir_ / "JPEGImages/00001.jpg");
  Finding f = only("image-missing");
  EXPECT_EQ(f.file, "JPEGImages/00001.jpg");
  EXPECT_EQ(f.line, std::nullopt);
  write("JPEGImages/00001.jpg", "not an image");
  f = only("image-unreadable");
  EXPECT_EQ(f.message, "not a JPEG or PNG image");
  write("JPEGImages/00001.jpg", testing::jpeg_header_stub(800, 600));
  f = only("image-size-mismatch");
  EXPECT_EQ(f.file, "Annotations/00001.xml");
  EXPECT_EQ(f.line, 3);
  EXPECT_EQ(f.message, "<size> says 640x480, but the image is 800x600");
  ValidateOptions no_images;
  no_images.check_images = false;
  EXPECT_TRUE(run(no_images).empty());
}

TEST_F(Validate, BoxCheckedAgainstTheRealImageSize) {
  write("JPEGImages/00001.jpg", testing::jpeg_header_stub(100, 100));
  const auto f = run();
  ASSERT_EQ(f.size(), 2u) << describe(f);
  EXPECT_EQ(f[0].code, "image-size-mismatch");  // <size>, line 3
  EXPECT_EQ(f[1].code, "box-outside-image");    // the box (5, 5, 200, 200)
  EXPECT_EQ(f[1].object, 2);
}

TEST_F(Validate, SplitChecks) {
  write("ImageSets/Main/trainval.txt", "00001\n00002\n00001\n");
  write("ImageSets/Main/test.txt", "\n00001\n");
  const auto f = run();
  ASSERT_EQ(f.size(), 3u) << describe(f);
  // Split files in name order: test.txt, then trainval.txt.
  EXPECT_EQ(f[0].code, "split-overlap");
  EXPECT_EQ(f[0].file, "ImageSets/Main/trainval.txt");
  EXPECT_EQ(f[0].line, 1);
  EXPECT_EQ(f[0].message, "id '00001' is also in ImageSets/Main/test.txt:2");
  EXPECT_EQ(f[1].code, "split-unknown-id");
  EXPECT_EQ(f[1].line, 2);
  EXPECT_EQ(f[1].severity, Severity::error);
  EXPECT_EQ(f[2].code, "split-duplicate-id");
  EXPECT_EQ(f[2].line, 3);
  EXPECT_EQ(f[2].severity, Severity::error);  // as for every command that reads the list
  EXPECT_EQ(f[2].message, "id '00001' is already at line 1");
}

TEST_F(Validate, SplitMalformedNotInSplitAndNoSplits) {
  write("ImageSets/Main/test.txt", "000 01\n");
  write("ImageSets/Main/trainval.txt", "\n");
  auto f = run();
  ASSERT_EQ(f.size(), 2u) << describe(f);
  EXPECT_EQ(f[0].code, "split-malformed");
  EXPECT_EQ(f[0].line, 1);
  EXPECT_EQ(f[0].column, 4);
  EXPECT_EQ(f[1].code, "not-in-split");
  EXPECT_EQ(f[1].file, "Annotations/00001.xml");
  fs::remove_all(dir_ / "ImageSets");
  EXPECT_EQ(only("no-splits").severity, Severity::warning);
}

TEST_F(Validate, OneSplitOnly) {
  write("Annotations/00002.xml", "<annotation>");
  write("JPEGImages/00002.jpg", testing::jpeg_header_stub(640, 480));
  write("ImageSets/Main/test.txt", "00002\n");
  ValidateOptions options;
  options.split = "trainval";
  EXPECT_TRUE(run(options).empty());
  options.split = "test";
  EXPECT_EQ(only("xml-malformed", options).file, "Annotations/00002.xml");
  options.split = "val";
  EXPECT_THROW(run(options), ParseError);
  write("ImageSets/Main/val.txt", "000 02\n");
  try {
    run(options);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ImageSets/Main/val.txt:1:4: image id '000 02' contains white space");
  }
}

TEST_F(Validate, Filenames) {
  write("Annotations/00001.xml", annotation(kPen + kBox, "1.jpg"));
  Finding f = only("filename-mismatch");
  EXPECT_EQ(f.line, 2);
  EXPECT_EQ(f.severity, Severity::warning);
  write("Annotations/00001.xml", annotation(kPen + kBox, "../../etc/passwd"));
  f = only("filename-outside-dataset");
  EXPECT_EQ(f.severity, Severity::error);
  write("Annotations/00001.xml", annotation(kPen + kBox, "/etc/passwd"));
  EXPECT_EQ(only("filename-outside-dataset").line, 2);
}

TEST_F(Validate, DuplicateObject) {
  write("Annotations/00001.xml",
        annotation(kPen + kBox + object(3, "pen", box(10, 10, 50, 51), "", "")));
  const Finding f = only("duplicate-object");
  EXPECT_EQ(f.line, 19);
  EXPECT_EQ(f.object, 3);
  EXPECT_EQ(f.message, "object 3 (pen) has nearly the same box as object 1 (pen) (IoU 0.976)");
  // Another class with the same box is not a duplicate.
  write("Annotations/00001.xml",
        annotation(kPen + kBox + object(3, "cup", box(10, 10, 50, 51), "", "")));
  EXPECT_TRUE(run().empty());
}

TEST_F(Validate, NoObjects) {
  write("Annotations/00001.xml", annotation(""));
  const Finding f = only("no-objects");
  EXPECT_EQ(f.severity, Severity::warning);
}

TEST_F(Validate, Grasps) {
  write("Grasps/00001.txt", "1 2 3 4 5 6 7 8 1\n1 2 3 4 5 6 7 8 9\n");
  auto f = run();
  ASSERT_EQ(f.size(), 2u) << describe(f);
  EXPECT_EQ(f[0].code, "object-without-grasp");  // the annotation's findings first
  EXPECT_EQ(f[0].object, 2);
  EXPECT_EQ(f[0].line, 12);
  EXPECT_EQ(f[1].code, "grasp-unknown-object");
  EXPECT_EQ(f[1].file, "Grasps/00001.txt");
  EXPECT_EQ(f[1].line, 2);
  write("Grasps/00001.txt", "1 2 3 4 5 6 7 8 1\n1 2 3 4 5 6 7 2\n");
  Finding g = only("grasp-malformed");
  EXPECT_EQ(g.line, 2);
  EXPECT_EQ(g.message, "grasp line has 8 fields, expected 9 (x1 y1 x2 y2 x3 y3 x4 y4 index)");
  write("Annotations/00002.xml", annotation(kPen + kBox, "00002.jpg"));
  write("JPEGImages/00002.jpg", testing::jpeg_header_stub(640, 480));
  write("ImageSets/Main/trainval.txt", "00001\n00002\n");
  write("Grasps/00001.txt", "1 2 3 4 5 6 7 8 1\n1 2 3 4 5 6 7 8 2\n");
  g = only("grasp-file-missing");
  EXPECT_EQ(g.file, "Grasps/00002.txt");
}

TEST_F(Validate, AnnotationUnreadable) {
  fs::remove(dir_ / "Annotations/00001.xml");
  fs::create_directories(dir_ / "Annotations/00001.xml");
  const auto f = run();
  ASSERT_FALSE(f.empty());
  EXPECT_EQ(f[0].code, "annotation-unreadable");
}

TEST_F(Validate, NotADataset) {
  EXPECT_THROW(validate_dataset(dir_ / "nothing"), ParseError);
}

TEST_F(Validate, ThreadsGiveTheSameFindingsInTheSameOrder) {
  for (int k = 2; k <= 300; ++k) {
    char id[8];
    std::snprintf(id, sizeof id, "%05d", k);
    write(std::string("Annotations/") + id + ".xml",
          annotation(
              object(1, "pen", box(k % 7 == 0 ? 60 : 10, 10, 50, 50), "<num>2</num>", "") + kBox,
              std::string(id) + ".jpg"));
  }
  ValidateOptions one, many;
  one.threads = 1;
  many.threads = 4;
  const auto a = run(one);
  EXPECT_EQ(a, run(many));
  EXPECT_EQ(a.size(), 2u * 299u + 42u);  // not-in-split and image-missing each, box-inverted 42x
}

TEST(Checks, RegistryCodesAreUniqueAndDocumented) {
  std::set<std::string_view> codes;
  const std::string doc = [] {
    std::ifstream in(testing::test_data_dir() / "../../docs/validation.md");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  ASSERT_FALSE(doc.empty());
  for (const CheckInfo& c : all_checks()) {
    EXPECT_TRUE(codes.insert(c.code).second) << c.code;
    EXPECT_NE(doc.find("#### `" + std::string(c.code) + "`"), std::string::npos)
        << c.code << " has no entry in docs/validation.md";
  }
  EXPECT_THROW(check_info("no-such-check"), std::out_of_range);
}

TEST(Checks, Iou) {
  EXPECT_DOUBLE_EQ(box_iou(Box{1, 1, 10, 10}, Box{1, 1, 10, 10}), 1.0);
  EXPECT_DOUBLE_EQ(box_iou(Box{1, 1, 10, 10}, Box{11, 1, 20, 10}), 0.0);
  // 1-based inclusive: (1..10) and (10..19) share the column 10.
  EXPECT_DOUBLE_EQ(box_iou(Box{1, 1, 10, 10}, Box{10, 1, 19, 10}), 10.0 / 190.0);
}

}  // namespace
}  // namespace vmrd::validators

// Findings that are true: one structural typo gives its own findings and nothing about what it
// broke; findings in file order; every bad grasp line; bytes that are not UTF-8; directories
// where files should be; a duplicate id in a split list.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "support/jpeg_stub.hpp"
#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "validators/annotation_text.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/utf8.hpp"
#include "vmrd/validators/validate.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::validators {
namespace {

namespace fs = std::filesystem;

using testing::annotation;
using testing::box;
using testing::object;

// Pen 1 rests on box 2, each with a grasp: a clean image.
using testing::kBox;
using testing::kPen;
const std::string kCleanXml = annotation(kPen + kBox);
const std::string kGrasps = "1 2 3 4 5 6 7 8 1\n1 2 3 4 5 6 7 8 2\n";

class Findings : public ::testing::Test {
 protected:
  void SetUp() override {
    write("Annotations/00001.xml", kCleanXml);
    write("JPEGImages/00001.jpg", testing::jpeg_header_stub(640, 480));
    write("Grasps/00001.txt", kGrasps);
    write("ImageSets/Main/trainval.txt", "00001\n");
  }
  void write(const std::string& rel, const std::string& text) {
    testing::write_text(dir_ / rel, text);
  }
  std::vector<Finding> run(ValidateOptions options = {}) {
    return validate_dataset(dir_.path(), options).findings;
  }
  // The findings as text, one a line, with the object each names (or "-").
  std::string text(ValidateOptions options = {}) {
    std::string s;
    for (const Finding& f : run(options)) {
      s += format_finding(f) + " {" + (f.object ? std::to_string(*f.object) : "-") + "}\n";
    }
    return s;
  }
  testing::TempDir dir_;
};

TEST_F(Findings, CleanDatasetIsClean) {
  EXPECT_EQ(text(), "");
}

// One structural typo in an otherwise clean file: exactly its own findings. An object whose
// <index> cannot be read gets no relation, grasp or duplicate-index finding, none names it
// "object 0", and references to the index it may have are not "missing"; a <size> that cannot
// be read is not compared with the image.
struct Typo {
  const char* what;
  std::string from, to;  // replaced once in the clean file
  std::string expected;  // every finding, as text()
  bool check_images = true;
};

TEST_F(Findings, EachStructuralTypoGivesExactlyItsOwnFindings) {
  const std::string a = "Annotations/00001.xml:";
  const std::vector<Typo> typos = {
      {"bad <index> (the pen's)", "<index>1</index>", "<index>x</index>",
       a + "8:5: error: [bad-number] <index> is not an integer: 'x' {-}\n"},
      {"bad <index> (the box's)", "<index>2</index>", "<index>2a</index>",
       a + "15:5: error: [bad-number] <index> is not an integer: '2a' {-}\n"},
      {"missing <index>", "    <index>1</index>\n", "",
       a + "5:3: error: [missing-element] <object> has no <index> {-}\n"},
      {"<index> beyond 32 bits", "<index>1</index>", "<index>4294967297</index>",
       a + "8:5: error: [bad-number] <index> is out of range: '4294967297' (32-bit integers: "
           "-2147483648 to 2147483647) {-}\n"},
      {"negative <index> beyond 32 bits", "<index>1</index>", "<index>-2147483649</index>",
       a + "8:5: error: [bad-number] <index> is out of range: '-2147483649' (32-bit integers: "
           "-2147483648 to 2147483647) {-}\n"},
      {"twice the same <index> element", "<index>1</index>", "<index>1</index><index>1</index>",
       a + "8:21: error: [duplicate-element] <index> given twice in <object> {1}\n"},
      {"bad <width>", "<width>640</width>", "<width>64O</width>",
       a + "3:9: error: [bad-number] <width> is not an integer: '64O' {-}\n"},
      {"bad <height>", "<height>480</height>", "<height>4.8e2</height>",
       a + "3:27: error: [bad-number] <height> is not an integer: '4.8e2' {-}\n"},
      {"<width> beyond 32 bits", "<width>640</width>", "<width>4294967936</width>",
       a + "3:9: error: [bad-number] <width> is out of range: '4294967936' (32-bit integers: "
           "-2147483648 to 2147483647) {-}\n"},
      {"missing <width>", "<width>640</width>", "",
       a + "3:3: error: [missing-element] <size> has no <width> {-}\n"},
      {"bad <width>, no image: boxes are not checked against a 0 width", "<width>640</width>",
       "<width>64O</width>", a + "3:9: error: [bad-number] <width> is not an integer: '64O' {-}\n",
       false},
      {"missing <father> (the pen's, which the box lists as a child)",
       "    <father><num>2</num></father>\n", "",
       a + "5:3: error: [missing-element] <object> has no <father> {1}\n"},
      {"bad <num> in <father>", "<father><num>2</num></father>", "<father><num>two</num></father>",
       a + "9:13: error: [bad-number] <num> is not an integer: 'two' {1}\n"},
      {"text in <father>", "<father><num>2</num></father>", "<father>2</father>",
       a + "9:5: error: [unexpected-element] <father> holds text; expected <num> elements {1}\n"},
      {"missing <children> (the box's, which the pen rests on)",
       "    <children><num>1</num></children>\n", "",
       a + "12:3: error: [missing-element] <object> has no <children> {2}\n"},
      {"unexpected element in <children>", "<children><num>1</num></children>",
       "<children><n>1</n></children>",
       a + "17:15: error: [unexpected-element] unexpected <n> in <children>; expected <num> {2}\n"},
      {"bad coordinate", "<xmin>10</xmin>", "<xmin>1O</xmin>",
       a + "7:13: error: [bad-number] <xmin> is not a finite number: '1O' {1}\n"},
      {"missing <name>", "    <name>pen</name>\n", "",
       a + "5:3: error: [missing-element] <object> has no <name> {1}\n"},
      {"missing <bndbox>",
       "    <bndbox><xmin>10</xmin><ymin>10</ymin><xmax>50</xmax><ymax>50</ymax>"
       "</bndbox>\n",
       "", a + "5:3: error: [missing-element] <object> has no <bndbox> {1}\n"},
  };
  for (const Typo& t : typos) {
    SCOPED_TRACE(t.what);
    std::string xml = kCleanXml;
    const std::size_t at = xml.find(t.from);
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(xml.find(t.from, at + 1), std::string::npos) << "not unique";
    xml.replace(at, t.from.size(), t.to);
    write("Annotations/00001.xml", xml);
    ValidateOptions options;
    options.check_images = t.check_images;
    EXPECT_EQ(text(options), t.expected);
  }
}

TEST_F(Findings, AnObjectWithoutAReadableIndexIsNotADuplicateOfAnother) {
  // Two objects whose <index> cannot be read both read as 0: no duplicate-index, and their boxes
  // (nearly the same, same class) name no "object 0".
  std::string xml = annotation(kPen + kBox + object(3, "cup", box(300, 300, 400, 400), "", "") +
                               object(4, "cup", box(300, 300, 400, 401), "", ""));
  xml.replace(xml.find("<index>3</index>"), 16, "<index>x</index>");
  xml.replace(xml.find("<index>4</index>"), 16, "<index>y</index>");
  write("Annotations/00001.xml", xml);
  EXPECT_EQ(text(),
            "Annotations/00001.xml:22:5: error: [bad-number] <index> is not an integer: 'x' {-}\n"
            "Annotations/00001.xml:29:5: error: [bad-number] <index> is not an integer: 'y' {-}\n");
}

// Findings in file order: by line, then column, within each file; a file's findings without a
// line after those with one, in check order; the files of an image in the report's order
// (annotation, image, grasps).
TEST_F(Findings, ComeInFileOrder) {
  // Pen 1 and box 2 rest on each other (a cycle at the pen, line 5); cup 3 names index 7 (line
  // 23) and has no grasp (its <object>, line 19); the image is 800x600 (<size>, line 3).
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 50, 50), "<num>2</num>", "<num>2</num>") +
                   object(2, "box", box(5, 5, 200, 200), "<num>1</num>", "<num>1</num>") +
                   object(3, "cup", box(300, 300, 400, 400), "<num>7</num>", "")));
  write("JPEGImages/00001.jpg", testing::jpeg_header_stub(800, 600));
  write("Grasps/00001.txt", "1 2 3 4 5 6 7 8 1\n1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 2\n");
  write("ImageSets/Main/trainval.txt", "00009\n");
  const std::string a = "Annotations/00001.xml";
  EXPECT_EQ(text(),
            "ImageSets/Main/trainval.txt:1:1: error: [split-unknown-id] id '00009' has no "
            "annotation (Annotations/00009.xml) {-}\n" +
                a +
                ":3:3: error: [image-size-mismatch] <size> says 640x480, but the image is "
                "800x600 {-}\n" +
                a +
                ":5:3: error: [relation-cycle] the relations form a cycle, each resting on "
                "the next: 1 (pen) -> 2 (box) -> 1 (pen) {1}\n" +
                a +
                ":19:3: warning: [object-without-grasp] object 3 (cup) has no grasp in "
                "Grasps/00001.txt {3}\n" +
                a +
                ":23:5: error: [missing-relation-target] <father> of object 3 (cup) names "
                "index 7, which no object has {3}\n" +
                a + ": warning: [not-in-split] annotation '00001' is in no split {-}\n" +
                "Grasps/00001.txt:2:1: error: [grasp-unknown-object] grasp names object index 9, "
                "which no object has {-}\n");
}

TEST_F(Findings, DuplicateIndexAfterAnEarlierLinesRelation) {
  write("Annotations/00001.xml",
        annotation(object(1, "pen", box(10, 10, 50, 50), "<num>7</num>", "") +
                   object(1, "box", box(5, 5, 200, 200), "", "")));
  write("Grasps/00001.txt", "1 2 3 4 5 6 7 8 1\n");
  EXPECT_EQ(text(),
            "Annotations/00001.xml:9:5: error: [missing-relation-target] <father> of object 1 "
            "(pen) names index 7, which no object has {1}\n"
            "Annotations/00001.xml:15:5: error: [duplicate-index] index 1 is also the index of "
            "the object at line 5 {1}\n");
}

TEST_F(Findings, SortFindingsInFileOrder) {
  auto f = [](std::string file, std::optional<int> line, std::optional<int> column,
              std::string message) {
    return make_finding("no-objects", std::move(file), line, column, std::nullopt,
                        std::move(message));
  };
  std::vector<Finding> v = {f("b", 7, 1, "1"), f("a", std::nullopt, std::nullopt, "2"),
                            f("a", 3, 9, "3"), f("b", 2, 5, "4"),
                            f("a", 3, 2, "5"), f("a", 3, std::nullopt, "6"),
                            f("c", 1, 1, "7"), f("a", std::nullopt, std::nullopt, "8")};
  sort_in_file_order(v, {"c"});
  std::string order;
  for (const Finding& x : v) order += x.message;
  // c first (named), then b and a as they first came; a's lineless ones last, as they came.
  EXPECT_EQ(order, "74165328");
}

// Every bad line of a grasp file, each with its line and column; the good lines still count.
TEST_F(Findings, GraspFileReportsEveryBadLine) {
  write("Grasps/00001.txt",
        "1 2 3 4 5 6 7 8 1\n"    // good
        "1 2 3 4 5 6 7 8\n"      // 8 fields
        "1 2 3 x 5 6 7 8 2\n"    // a coordinate
        "\n"                     // a blank line before the end
        "1 2 3 4 5 6 7 8 1.5\n"  // the index
        "1 2 3 4 5 6 7 8 9\n"    // good, but no object 9
        "\n");                   // a blank line at the end is fine
  // Lines 2 and 5 name no object that can be read, so no object is said to lack a grasp.
  EXPECT_EQ(text(),
            "Grasps/00001.txt:2:1: error: [grasp-malformed] grasp line has 8 fields, expected 9 "
            "(x1 y1 x2 y2 x3 y3 x4 y4 index) {-}\n"
            "Grasps/00001.txt:3:7: error: [grasp-malformed] grasp coordinate is not a finite "
            "number: 'x' {-}\n"
            "Grasps/00001.txt:4:1: error: [grasp-malformed] blank line in grasp file {-}\n"
            "Grasps/00001.txt:5:17: error: [grasp-malformed] grasp object index is not an "
            "integer: '1.5' {-}\n"
            "Grasps/00001.txt:6:1: error: [grasp-unknown-object] grasp names object index 9, "
            "which no object has {-}\n");
}

TEST_F(Findings, GoodGraspLinesStillFindObjectsWithoutAGrasp) {
  write("Annotations/00001.xml",
        annotation(kPen + kBox + object(3, "cup", box(300, 300, 400, 400), "", "")));
  // Line 2's coordinate is bad but its index (2) reads: the box has a grasp, the cup has none.
  write("Grasps/00001.txt", "1 2 3 4 5 6 7 8 1\n1 2 3 4 5 6 7 nan 2\n1 2 3 4 5 6 7 8 9\n");
  EXPECT_EQ(text(),
            "Annotations/00001.xml:19:3: warning: [object-without-grasp] object 3 (cup) has no "
            "grasp in Grasps/00001.txt {3}\n"
            "Grasps/00001.txt:2:15: error: [grasp-malformed] grasp coordinate is not a finite "
            "number: 'nan' {-}\n"
            "Grasps/00001.txt:3:1: error: [grasp-unknown-object] grasp names object index 9, "
            "which no object has {-}\n");
}

// Bytes that are not UTF-8: a finding at the byte, and every string written with \xFF escapes.
TEST_F(Findings, InvalidUtf8InAName) {
  write("Annotations/00001.xml",
        annotation(object(1, "p\xFFn", box(10, 10, 50, 50), "<num>2</num>", "") + kBox));
  const auto f = run();
  EXPECT_EQ(text(),
            "Annotations/00001.xml:6:5: error: [unknown-class] class 'p\\xFFn' is not in the "
            "class list {1}\n"
            "Annotations/00001.xml:6:12: error: [invalid-utf8] byte \\xFF is not UTF-8 (the "
            "file must be UTF-8) {-}\n");
  for (const Finding& x : f) EXPECT_TRUE(is_valid_utf8(x.message));
}

TEST_F(Findings, InvalidUtf8InOtherTextAndTags) {
  std::string xml = kCleanXml;
  xml.replace(xml.find("VMRD"), 4, "VM\xC3(D\xFE\xFF");  // a cut sequence, then two bad bytes
  xml.replace(xml.find("</annotation>"), 0, "  <source\xE9>x</source\xE9>\n");
  write("Annotations/00001.xml", xml);
  EXPECT_EQ(text(),
            "Annotations/00001.xml:4:13: error: [invalid-utf8] byte \\xC3 is not UTF-8 (the "
            "file must be UTF-8) {-}\n"
            "Annotations/00001.xml:19:10: error: [invalid-utf8] byte \\xE9 is not UTF-8 (the "
            "file must be UTF-8) {-}\n");
}

TEST_F(Findings, InvalidUtf8InAnIdAClassListAndASplitList) {
  const std::string id =
      "0\xFF"
      "1";
  write("Annotations/" + id + ".xml", annotation(kPen + kBox,
                                                 "0\xFF"
                                                 "1.jpg"));
  write("JPEGImages/" + id + ".jpg", testing::jpeg_header_stub(640, 480));
  write("Grasps/" + id + ".txt", kGrasps);
  write("ImageSets/Main/trainval.txt", "00001\n" + id + "\n");
  write("ImageSets/Main/te\xFFst.txt", "\n");
  write("classes.txt", "pen\nbox\nc\xFE\n");
  EXPECT_EQ(text(),
            "classes.txt:3:2: error: [invalid-utf8] byte \\xFE is not UTF-8 (the file must be "
            "UTF-8) {-}\n"
            "ImageSets/Main/te\\xFFst.txt: error: [invalid-utf8] the file name is not UTF-8 {-}\n"
            "ImageSets/Main/trainval.txt:2:2: error: [invalid-utf8] byte \\xFF is not UTF-8 (the "
            "file must be UTF-8) {-}\n"
            "Annotations/0\\xFF1.xml:2:14: error: [invalid-utf8] byte \\xFF is not UTF-8 (the "
            "file must be UTF-8) {-}\n"
            "Annotations/0\\xFF1.xml: error: [invalid-utf8] the file name is not UTF-8 {-}\n");
}

TEST_F(Findings, InvalidUtf8InAGraspFileAndADeclaredEncodingRefused) {
  write("Grasps/00001.txt", "1 2 3 4 5 6 7 8 1\n1 2 3 4 5 6 7 8\xFF 2\n");
  EXPECT_EQ(text(),
            "Grasps/00001.txt:2:15: error: [grasp-malformed] grasp coordinate is not a finite "
            "number: '8\\xFF' {-}\n"
            "Grasps/00001.txt:2:16: error: [invalid-utf8] byte \\xFF is not UTF-8 (the file must "
            "be UTF-8) {-}\n");
  // A file that says it is ISO-8859-1 is refused as a whole (vmrd reads UTF-8 only): one
  // finding that says how to convert it, not one per byte that is not UTF-8.
  write("Grasps/00001.txt", kGrasps);
  std::string xml = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + kCleanXml;
  xml.replace(xml.find("VMRD"), 4, "VMRD\xE9");
  write("Annotations/00001.xml", xml);
  EXPECT_EQ(text(),
            "Annotations/00001.xml:1:1: error: [xml-malformed] the XML declaration says "
            "encoding=\"ISO-8859-1\": vmrd reads UTF-8; convert the file, e.g. iconv -f "
            "ISO-8859-1 -t UTF-8, and write encoding=\"UTF-8\" in its declaration {-}\n");
}

// What a directory where a file should be is.
TEST_F(Findings, DirectoriesWhereFilesShouldBe) {
  fs::remove(dir_ / "JPEGImages/00001.jpg");
  fs::create_directories(dir_ / "JPEGImages/00001.jpg");
  fs::remove(dir_ / "Grasps/00001.txt");
  fs::create_directories(dir_ / "Grasps/00001.txt");
  EXPECT_EQ(text(),
            "JPEGImages/00001.jpg: error: [image-unreadable] is a directory, not an image file "
            "{-}\n"
            "Grasps/00001.txt: error: [grasp-unreadable] is a directory, not a grasp file {-}\n");
  fs::remove_all(dir_ / "Annotations/00001.xml");
  fs::create_directories(dir_ / "Annotations/00001.xml");
  EXPECT_EQ(text(),
            "Annotations/00001.xml: error: [annotation-unreadable] is a directory, not an "
            "annotation file {-}\n");
}

// A duplicate id in a split list is an error, for validate as for every command that reads the
// list (load_dataset: eval, stats --split, copy --split, convert --split).
TEST_F(Findings, DuplicateIdInASplitListIsAnError) {
  write("ImageSets/Main/test.txt", "00001\n\n00001\n");
  write("ImageSets/Main/trainval.txt", "");
  EXPECT_EQ(text(),
            "ImageSets/Main/test.txt:3:1: error: [split-duplicate-id] id '00001' is already at "
            "line 1 {-}\n");
  LoadOptions options;
  options.split = "test";
  try {
    load_dataset(dir_.path(), options);
    FAIL() << "a duplicate id was accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "ImageSets/Main/test.txt").string() +
                                         ":3:1: id '00001' is already at line 1");
  }
  // The lists a command does not read are the validator's business only.
  options.split = "trainval";
  EXPECT_NO_THROW(load_dataset(dir_.path(), options));
}

// Properties over random annotations (random relation trees, indices, extras, a grasp for every
// object): one structural typo gives exactly one finding; random bytes anywhere give findings
// that are valid UTF-8, in file order, and name only objects whose <index> was read.
struct RandomImage {
  std::string xml, grasps;
  AnnotationContext ctx;
};

RandomImage random_image(std::mt19937_64& rng) {
  testing::RandomOptions options;
  options.odd_names = false;  // names that are not classes are findings of their own
  const Annotation a = testing::random_annotation(rng, options);
  std::vector<Grasp> grasps = testing::random_grasps(rng, a);
  for (const Object& o : a.objects) {
    Grasp g;
    g.corners = {Point{1, 1}, Point{2, 1}, Point{2, 2}, Point{1, 2}};
    g.object_index = o.index;
    grasps.push_back(g);
  }
  RandomImage r;
  r.xml = format_annotation(a);
  r.grasps = format_grasps(grasps);
  r.ctx.id = a.filename.substr(0, a.filename.size() - 4);  // <filename> is <id>.jpg
  r.ctx.file = "Annotations/" + r.ctx.id + ".xml";
  r.ctx.classes = &vmrd_classes();
  r.ctx.image = ImageHeader{"jpeg", 640, 480, 3};
  r.ctx.dataset_has_grasps = true;
  r.ctx.grasp_file = "Grasps/" + r.ctx.id + ".txt";
  return r;
}

// The start of the k-th occurrence of `what`, or npos.
std::size_t nth(const std::string& s, const std::string& what, int k) {
  std::size_t at = s.find(what);
  while (at != std::string::npos && k-- > 0) at = s.find(what, at + 1);
  return at;
}

TEST(FindingsProperty, OneStructuralTypoInARandomAnnotationIsOneFinding) {
  std::mt19937_64 rng(37);
  int checked = 0;
  for (int n = 0; n < 400; ++n) {
    RandomImage r = random_image(rng);
    r.ctx.grasp_text = r.grasps;
    const std::vector<Finding> clean = validate_annotation_text(r.xml, r.ctx);
    if (!clean.empty()) continue;  // start clean (rarely not: two boxes nearly the same)
    const int count = [&] {
      int c = 0;
      for (std::size_t at = r.xml.find("<index>"); at != std::string::npos;
           at = r.xml.find("<index>", at + 1)) {
        ++c;
      }
      return c;
    }();
    if (count == 0) continue;
    const int k = std::uniform_int_distribution<int>(0, count - 1)(rng);
    const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
    std::string xml = r.xml;
    std::string expected_code = "bad-number";
    if (kind == 0 || kind == 1) {  // an <index> that cannot be read: a typo, or beyond 32 bits
      const std::size_t at = nth(xml, "<index>", k) + 7;
      xml.insert(at, kind == 0 ? "x" : "4294967296");
    } else if (kind == 2) {  // a <width> or <height> that is not an integer
      const std::size_t at = xml.find(k % 2 ? "</width>" : "</height>");
      xml.insert(at, ".5");
    } else {  // a <father> or <children> gone
      const std::string tag = kind == 3 ? "\t\t<father>" : "\t\t<children>";
      const std::size_t at = nth(xml, tag, k);
      xml.erase(at, xml.find('\n', at) + 1 - at);
      expected_code = "missing-element";
    }
    const std::vector<Finding> f = validate_annotation_text(xml, r.ctx);
    std::string all;
    for (const Finding& x : f) all += format_finding(x) + "\n";
    ASSERT_EQ(f.size(), 1u) << "kind " << kind << "\n" << all << xml;
    EXPECT_EQ(f[0].code, expected_code) << all;
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

TEST(FindingsProperty, RandomBytesAnywhereGiveTrueFindingsInFileOrder) {
  std::mt19937_64 rng(3737);
  for (int n = 0; n < 400; ++n) {
    RandomImage r = random_image(rng);
    auto corrupt = [&](std::string& text) {
      const int bytes = std::uniform_int_distribution<int>(1, 4)(rng);
      for (int b = 0; b < bytes && !text.empty(); ++b) {
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
        text.insert(at, 1, static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng)));
      }
    };
    corrupt(r.xml);
    if (n % 2) corrupt(r.grasps);
    r.ctx.grasp_text = r.grasps;
    const std::vector<Finding> f = validate_annotation_text(r.xml, r.ctx);
    AnnotationDetails details;
    const Annotation a = parse_annotation_detailed(r.xml, r.ctx.file, details);
    std::set<int> indexed;
    for (std::size_t k = 0; k < a.objects.size(); ++k) {
      if (details.objects[k].index_read) indexed.insert(a.objects[k].index);
    }
    for (std::size_t k = 0; k < f.size(); ++k) {
      SCOPED_TRACE(format_finding(f[k]));
      EXPECT_TRUE(is_valid_utf8(f[k].message) && is_valid_utf8(f[k].file));
      if (f[k].object) {
        EXPECT_TRUE(indexed.count(*f[k].object));
      }
      if (k > 0) {
        auto key = [&](const Finding& x) {
          return std::tuple{x.file != r.ctx.file, !x.line.has_value(), x.line.value_or(0),
                            x.column.value_or(0)};
        };
        EXPECT_FALSE(key(f[k]) < key(f[k - 1])) << format_finding(f[k - 1]);
      }
    }
  }
}

}  // namespace
}  // namespace vmrd::validators

// LabelImg VOC XML both ways: files as LabelImg writes them, indices 1..n and no relations on
// import, no relation fields on export and the count of what was not carried.
#include "vmrd/conversions/labelimg.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;

const fs::path kLabelImg = testing::test_data_dir() / "convert" / "labelimg";

TEST(LabelImg, ReadsFilesAsLabelImgWritesThem) {
  ConversionReport report;
  const Dataset d = read_labelimg_folder(kLabelImg, report);
  EXPECT_EQ(d.ids, (std::vector<std::string>{"cup_on_book", "pen"}));
  EXPECT_EQ(d.splits.at("all"), d.ids);
  const Annotation& a = d.annotations[0];
  EXPECT_EQ(a.filename, "cup_on_book.jpg");
  EXPECT_EQ(a.size, (ImageSize{640, 480, 3}));
  ASSERT_EQ(a.objects.size(), 2u);
  EXPECT_EQ(a.objects[0].index, 1);
  EXPECT_EQ(a.objects[1].index, 2);
  EXPECT_EQ(a.objects[1].name, "book");
  EXPECT_TRUE(a.objects[1].difficult);
  EXPECT_EQ(a.objects[1].truncated, 1);
  EXPECT_EQ(a.objects[1].box, (Box{1, 150, 640, 480}));
  for (const Object& o : a.objects) {
    EXPECT_TRUE(o.parents.empty());
    EXPECT_TRUE(o.children.empty());
  }
  EXPECT_EQ(d.annotations[1].objects[0].box, (Box{5, 5, 5, 5}));
  // "book" is not a VMRD class: the list grows and is written as classes.txt.
  EXPECT_TRUE(d.has_class_file);
  EXPECT_EQ(d.classes.size(), 32u);
  EXPECT_EQ(d.classes.back(), "book");
  EXPECT_TRUE(report.dropped.empty());
}

TEST(LabelImg, WritesBackTheSameBytes) {
  // LabelImg's own elements (<path>, <source>, <segmented>) are kept in place, and its
  // verified="yes" on <annotation> (pen.xml).
  for (const char* name : {"cup_on_book.xml", "pen.xml"}) {
    const std::string text = read_file(kLabelImg / name);
    ConversionReport report;
    EXPECT_EQ(format_labelimg(parse_labelimg(text, name, report)), text) << name;
  }
}

TEST(LabelImg, ExportWritesNoRelationFieldsAndCountsThem) {
  testing::TempDir dir;
  testing::RandomOptions options;
  options.min_objects = 3;
  options.extras = false;  // an element placed after <children> would come back after <bndbox>
  testing::write_random_dataset(dir / "in", 10, 5, options);
  const Dataset d = load_dataset(dir / "in");
  std::size_t relations = 0;
  for (const Annotation& a : d.annotations) relations += relation_pairs(a).size();
  ASSERT_GT(relations, 0u);
  ConversionReport report;
  write_labelimg_folder(d, dir / "out", false, report);
  ASSERT_FALSE(report.dropped.empty());
  EXPECT_EQ(report.dropped[0],
            std::to_string(relations) + " relations (LabelImg VOC has no <father>/<children>)");
  const std::string xml = read_file(dir / "out" / "00001.xml");
  EXPECT_EQ(xml.find("<index>"), std::string::npos);
  EXPECT_EQ(xml.find("<father>"), std::string::npos);
  EXPECT_EQ(xml.find("<children>"), std::string::npos);
  // Back: everything but the indices and the relations.
  ConversionReport back_report;
  const Dataset back = read_labelimg_folder(dir / "out", back_report);
  ASSERT_EQ(back.ids, d.ids);
  for (std::size_t k = 0; k < d.annotations.size(); ++k) {
    Annotation expected = d.annotations[k];
    int index = 1;
    for (Object& o : expected.objects) {
      o.index = index++;
      o.parents.clear();
      o.children.clear();
    }
    EXPECT_EQ(back.annotations[k], expected) << d.ids[k];
  }
  // A non-empty output needs force.
  EXPECT_THROW(write_labelimg_folder(d, dir / "out", false, report), std::runtime_error);
}

TEST(LabelImg, BadInputHasFileAndPosition) {
  ConversionReport report;
  try {
    parse_labelimg("<annotation>\n\t<object>\n\t\t<name>cup</name>\n\t</object>\n</annotation>\n",
                   "a.xml", report);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "a.xml:2:2: <object> has no <bndbox>");
  }
  EXPECT_THROW(parse_labelimg("<annotation><object>", "b.xml", report), ParseError);
}

TEST(LabelImg, RelationsInTheInputAreIgnoredAndCounted) {
  ConversionReport report;
  const Annotation a = parse_labelimg(
      "<annotation><object><name>cup</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>4</xmax>"
      "<ymax>4</ymax></bndbox><index>9</index><father><num>3</num></father></object>"
      "</annotation>",
      "c.xml", report);
  EXPECT_EQ(a.objects[0].index, 1);
  EXPECT_TRUE(a.objects[0].parents.empty());
  ASSERT_EQ(report.dropped.size(), 1u);
  EXPECT_EQ(report.dropped[0].rfind("c.xml: 1 relation entry in <father>/<children>", 0), 0u);
}

}  // namespace
}  // namespace vmrd

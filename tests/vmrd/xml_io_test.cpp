// Annotation XML: reading every field, the quirks of real files, exact error positions, and
// writing (integers stay integers, unknown elements come back in place, atomic writes).
#include "vmrd/xml_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {
namespace {

std::string xml_error_of(const std::string& xml) {
  try {
    parse_annotation(xml, "a.xml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

// A well-formed VMRD object; `replace` swaps a line for another to make a broken one.
std::string object_xml(const std::string& body) {
  return "<annotation>\n<object>\n" + body + "</object>\n</annotation>\n";
}

const char* kFullObject =
    "<name>pen</name>\n"
    "<bndbox><xmin>1</xmin><ymin>2</ymin><xmax>3</xmax><ymax>4</ymax></bndbox>\n"
    "<index>1</index>\n"
    "<father/>\n"
    "<children/>\n";

TEST(XmlIo, ReadsEveryField) {
  const Annotation a = parse_annotation(R"(<annotation>
	<folder>VMRD</folder>
	<filename>00001.jpg</filename>
	<size><width>640</width><height>480</height><depth>3</depth></size>
	<object>
		<name>remote controller</name>
		<pose>Frontal</pose>
		<truncated>1</truncated>
		<difficult>1</difficult>
		<bndbox><xmin>38</xmin><ymin>275.5</ymin><xmax>279</xmax><ymax>326</ymax></bndbox>
		<index>2</index>
		<father><num>1</num></father>
		<children><num>3</num><num>4</num></children>
	</object>
</annotation>)",
                                        "a.xml");
  EXPECT_EQ(a.folder, "VMRD");
  EXPECT_EQ(a.filename, "00001.jpg");
  EXPECT_EQ(a.size, (ImageSize{640, 480, 3}));
  ASSERT_EQ(a.objects.size(), 1u);
  const Object& o = a.objects[0];
  EXPECT_EQ(o.name, "remote controller");
  EXPECT_EQ(o.pose, "Frontal");
  EXPECT_EQ(o.truncated, 1);
  EXPECT_TRUE(o.difficult);
  EXPECT_EQ(o.box, (Box{38, 275.5, 279, 326}));
  EXPECT_EQ(o.box.width(), 242);  // 1-based inclusive
  EXPECT_EQ(o.index, 2);
  EXPECT_EQ(o.parents, std::vector<int>{1});
  EXPECT_EQ(o.children, (std::vector<int>{3, 4}));
  EXPECT_TRUE(a.extra.empty());
  EXPECT_TRUE(o.extra.empty());
}

TEST(XmlIo, QuirksOfRealFiles) {
  // No <difficult>, <pose> or <truncated>; empty relation lists both ways; a class name with
  // stray spaces (kept as written); numbers with white space around them.
  const Annotation a = parse_annotation(
      "<annotation><object><name>  Box </name>"
      "<bndbox><xmin> 1 </xmin><ymin>2</ymin><xmax>3</xmax><ymax>4</ymax></bndbox>"
      "<index>7</index><father></father><children/></object></annotation>",
      "a.xml");
  const Object& o = a.objects.at(0);
  EXPECT_EQ(o.name, "  Box ");
  EXPECT_FALSE(o.difficult);
  EXPECT_EQ(o.pose, "Unspecified");
  EXPECT_EQ(o.truncated, 0);
  EXPECT_EQ(o.box.xmin, 1);
  EXPECT_TRUE(o.parents.empty());
  EXPECT_TRUE(o.children.empty());
  EXPECT_FALSE(a.has_filename);
  EXPECT_FALSE(a.has_size);
}

TEST(XmlIo, NotWellFormedGivesLineAndColumn) {
  EXPECT_EQ(xml_error_of("<annotation>\n  <object>\n  </objet>\n</annotation>"),
            "a.xml:3:5: XML is not well formed: Start-end tags mismatch");
  EXPECT_EQ(xml_error_of(""), "a.xml:1:1: XML is not well formed: No document element found");
  EXPECT_EQ(xml_error_of("<annotation>\n<size unit=px/></annotation>"),
            "a.xml:2:12: XML is not well formed: Error parsing element attribute");
}

TEST(XmlIo, WhatPugixmlAcceptsButXmlDoesNotIsRefused) {
  // Found by the fuzzer: a second root element was silently dropped (and the writer, which keeps
  // what follows the root, has no place for it).
  EXPECT_EQ(xml_error_of("<annotation/>\n<annotation><object/></annotation>"),
            "a.xml:2:1: XML is not well formed: a second root element <annotation> after "
            "<annotation>");
  EXPECT_EQ(xml_error_of("<annotation/>\n  <!DOCTYPE annotation>"),
            "a.xml:2:3: XML is not well formed: a DOCTYPE after the root element");
  EXPECT_EQ(xml_error_of("<annotation/><?xml version=\"1.0\"?>"),
            "a.xml:1:14: XML is not well formed: an XML declaration after the root element");
  // Text and CDATA outside the root: pugixml dropped the text without a word, and kept the CDATA.
  EXPECT_EQ(xml_error_of("Annotation of 00001:\n<annotation/>"),
            "a.xml:1:1: XML is not well formed: text outside the root element");
  EXPECT_EQ(xml_error_of("<annotation/>\n\n  trailing words\n"),
            "a.xml:3:3: XML is not well formed: text outside the root element");
  EXPECT_EQ(xml_error_of("<!-- c --> <![CDATA[x]]><annotation/>"),
            "a.xml:1:12: XML is not well formed: a CDATA section outside the root element");
  EXPECT_NO_THROW(parse_annotation("  \n<annotation/>\n\n", "a.xml"));
}

TEST(XmlIo, WrongRootElement) {
  EXPECT_EQ(xml_error_of("\n\n  <annotations/>"),
            "a.xml:3:3: root element is <annotations>, expected <annotation>");
}

TEST(XmlIo, MissingRequiredElements) {
  // The position is the '<' of the element that lacks the child.
  EXPECT_EQ(
      xml_error_of(object_xml("<bndbox><xmin>1</xmin><ymin>2</ymin><xmax>3</xmax><ymax>4</ymax>"
                              "</bndbox>\n<index>1</index><father/><children/>\n")),
      "a.xml:2:1: <object> has no <name>");
  EXPECT_EQ(xml_error_of(object_xml("<name>pen</name><index>1</index><father/><children/>\n")),
            "a.xml:2:1: <object> has no <bndbox>");
  EXPECT_EQ(
      xml_error_of(object_xml("<name>pen</name>\n  <bndbox><xmin>1</xmin><ymin>2</ymin>"
                              "<ymax>4</ymax></bndbox>\n<index>1</index><father/><children/>\n")),
      "a.xml:4:3: <bndbox> has no <xmax>");
  EXPECT_EQ(
      xml_error_of(object_xml("<name>pen</name><bndbox><xmin>1</xmin><ymin>2</ymin><xmax>3</xmax>"
                              "<ymax>4</ymax></bndbox><father/><children/>\n")),
      "a.xml:2:1: <object> has no <index>");
  EXPECT_EQ(
      xml_error_of(object_xml("<name>pen</name><bndbox><xmin>1</xmin><ymin>2</ymin><xmax>3</xmax>"
                              "<ymax>4</ymax></bndbox><index>1</index><children/>\n")),
      "a.xml:2:1: <object> has no <father>");
  EXPECT_EQ(
      xml_error_of(object_xml("<name>pen</name><bndbox><xmin>1</xmin><ymin>2</ymin><xmax>3</xmax>"
                              "<ymax>4</ymax></bndbox><index>1</index><father/>\n")),
      "a.xml:2:1: <object> has no <children>");
  EXPECT_EQ(xml_error_of("<annotation>\n <size><height>4</height></size></annotation>"),
            "a.xml:2:2: <size> has no <width>");
}

TEST(XmlIo, BadNumbers) {
  std::string body = kFullObject;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string b = body;
    b.replace(b.find(from), from.size(), to);
    return xml_error_of(object_xml(b));
  };
  EXPECT_EQ(with("<xmin>1</xmin>", "<xmin>abc</xmin>"),
            "a.xml:4:9: <xmin> is not a finite number: 'abc'");
  EXPECT_EQ(with("<ymin>2</ymin>", "<ymin>nan</ymin>"),
            "a.xml:4:23: <ymin> is not a finite number: 'nan'");
  EXPECT_EQ(with("<xmax>3</xmax>", "<xmax>inf</xmax>"),
            "a.xml:4:37: <xmax> is not a finite number: 'inf'");
  EXPECT_EQ(with("<ymax>4</ymax>", "<ymax>1e999</ymax>"),
            "a.xml:4:51: <ymax> is not a finite number: '1e999'");
  EXPECT_EQ(with("<xmin>1</xmin>", "<xmin></xmin>"),
            "a.xml:4:9: <xmin> is not a finite number: ''");
  EXPECT_EQ(with("<xmin>1</xmin>", "<xmin>1 2</xmin>"),
            "a.xml:4:9: <xmin> is not a finite number: '1 2'");
  EXPECT_EQ(with("<index>1</index>", "<index>1.5</index>"),
            "a.xml:5:1: <index> is not an integer: '1.5'");
  EXPECT_EQ(with("<father/>", "<father><num>2</num> <num>x</num></father>"),
            "a.xml:6:22: <num> is not an integer: 'x'");
  EXPECT_EQ(with("<children/>", "<children><num>2.0</num></children>"),
            "a.xml:7:11: <num> is not an integer: '2.0'");
  EXPECT_EQ(with("<father/>", "<father>3</father>"),
            "a.xml:6:1: <father> holds text; expected <num> elements");
  EXPECT_EQ(with("<father/>", "<father><n>3</n></father>"),
            "a.xml:6:9: unexpected <n> in <father>; expected <num>");
  EXPECT_EQ(with("<name>pen</name>", "<name>pen</name><difficult>yes</difficult>"),
            "a.xml:3:17: <difficult> is not an integer: 'yes'");
}

TEST(XmlIo, AcceptsSignsAndExponents) {
  std::string b = kFullObject;
  b.replace(b.find("<xmin>1</xmin>"), 14, "<xmin>+1.5e1</xmin>");
  EXPECT_EQ(parse_annotation(object_xml(b), "a.xml").objects[0].box.xmin, 15);
  b = kFullObject;
  b.replace(b.find("<xmin>1</xmin>"), 14, "<xmin>+-1</xmin>");
  EXPECT_EQ(xml_error_of(object_xml(b)), "a.xml:4:9: <xmin> is not a finite number: '+-1'");
}

TEST(XmlIo, KnownElementTwiceIsAnError) {
  EXPECT_EQ(xml_error_of(object_xml(std::string(kFullObject) + "<index>2</index>\n")),
            "a.xml:8:1: <index> given twice in <object>");
  EXPECT_EQ(xml_error_of("<annotation><filename>a</filename>\n<filename>b</filename></annotation>"),
            "a.xml:2:1: <filename> given twice in <annotation>");
}

TEST(XmlIo, ErrorCarriesPathLineAndColumn) {
  try {
    parse_annotation("<annotation>\n<object/></annotation>", "Annotations/00042.xml");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.path(), "Annotations/00042.xml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 1);
    EXPECT_EQ(e.reason(), "<object> has no <name>");
  }
}

TEST(XmlIo, WritesIntegersAsIntegersAndDecimalsExactly) {
  Annotation a;
  a.filename = "1.jpg";
  a.size = {640, 480, 3};
  Object o;
  o.name = "pen";
  o.box = {38, 275.25, 279.0, 0.1};
  o.index = 2;
  o.parents = {1};
  o.children = {3, 4};
  a.objects.push_back(o);
  const std::string xml = format_annotation(a);
  EXPECT_EQ(xml,
            "<annotation>\n"
            "\t<folder>VMRD</folder>\n"
            "\t<filename>1.jpg</filename>\n"
            "\t<size>\n\t\t<width>640</width>\n\t\t<height>480</height>\n\t\t<depth>3</depth>\n"
            "\t</size>\n"
            "\t<object>\n"
            "\t\t<name>pen</name>\n"
            "\t\t<pose>Unspecified</pose>\n"
            "\t\t<truncated>0</truncated>\n"
            "\t\t<difficult>0</difficult>\n"
            "\t\t<bndbox>\n"
            "\t\t\t<xmin>38</xmin>\n\t\t\t<ymin>275.25</ymin>\n\t\t\t<xmax>279</xmax>\n"
            "\t\t\t<ymax>0.1</ymax>\n"
            "\t\t</bndbox>\n"
            "\t\t<index>2</index>\n"
            "\t\t<father><num>1</num></father>\n"
            "\t\t<children><num>3</num><num>4</num></children>\n"
            "\t</object>\n"
            "</annotation>\n");
  EXPECT_EQ(parse_annotation(xml, "a.xml"), a);
}

TEST(XmlIo, EscapesText) {
  Annotation a;
  a.filename = "a&b<c>.jpg";
  Object o;
  o.name = "  cup & \"saucer\" ";
  a.objects.push_back(o);
  const std::string xml = format_annotation(a);
  EXPECT_NE(xml.find("<filename>a&amp;b&lt;c&gt;.jpg</filename>"), std::string::npos);
  EXPECT_EQ(parse_annotation(xml, "a.xml"), a);
}

TEST(XmlIo, UnknownElementsSurviveARewriteInPlace) {
  const std::string original = R"(<annotation>
	<folder>VMRD</folder>
	<filename>00001.jpg</filename>
	<source><database>VMRD</database><annotation note="a &amp; b">x</annotation></source>
	<size><width>640</width><height>480</height><depth>3</depth><unit>px</unit></size>
	<segmented>0</segmented>
	<object>
		<name>pen</name>
		<occluded>1</occluded>
		<bndbox><xmin>1</xmin><ymin>2</ymin><angle>30</angle><xmax>3</xmax><ymax>4</ymax></bndbox>
		<index>1</index>
		<father/>
		<children/>
		<grasp_count>2</grasp_count>
	</object>
	<checked>yes</checked>
	<object>
		<name>box</name>
		<bndbox><xmin>1</xmin><ymin>2</ymin><xmax>3</xmax><ymax>4</ymax></bndbox>
		<index>2</index>
		<father/>
		<children/>
	</object>
</annotation>
)";
  const Annotation a = parse_annotation(original, "a.xml");
  ASSERT_EQ(a.extra.size(), 4u);
  EXPECT_EQ(a.extra[0].after, "filename");
  EXPECT_EQ(a.extra[0].element.name, "source");
  EXPECT_EQ(a.extra[0].element.children[1].attributes[0],
            (std::pair<std::string, std::string>{"note", "a & b"}));
  EXPECT_EQ(a.extra[1].after, "size/depth");
  EXPECT_EQ(a.extra[2].after, "size");
  EXPECT_EQ(a.extra[2].element.text, "0");
  EXPECT_EQ(a.extra[3].after, "object");
  EXPECT_EQ(a.extra[3].object_position, 0);
  ASSERT_EQ(a.objects[0].extra.size(), 3u);  // in the order the writer writes them
  EXPECT_EQ(a.objects[0].extra[0].after, "name");
  EXPECT_EQ(a.objects[0].extra[1].after, "bndbox/ymin");
  EXPECT_EQ(a.objects[0].extra[2].after, "children");

  const std::string rewritten = format_annotation(a);
  EXPECT_EQ(parse_annotation(rewritten, "b.xml"), a);
  // In place: each unknown element follows the same known element as before.
  auto at = [&](const std::string& s) { return rewritten.find(s); };
  EXPECT_LT(at("<filename>"), at("<source>"));
  EXPECT_LT(at("<source>"), at("<size>"));
  EXPECT_LT(at("<depth>"), at("<unit>px</unit>"));
  EXPECT_LT(at("<unit>px</unit>"), at("</size>"));
  EXPECT_LT(at("</size>"), at("<segmented>"));
  EXPECT_LT(at("<segmented>"), at("<object>"));
  EXPECT_LT(at("<name>pen</name>"), at("<occluded>"));
  EXPECT_LT(at("<occluded>"), at("<pose>"));
  EXPECT_LT(at("<ymin>2</ymin>"), at("<angle>"));
  EXPECT_LT(at("<angle>"), at("<xmax>3</xmax>"));
  EXPECT_LT(at("<children>"), at("<grasp_count>"));
  EXPECT_LT(at("<grasp_count>"), at("<checked>"));
  EXPECT_LT(at("<checked>"), at("<name>box</name>"));
  EXPECT_NE(at("<annotation note=\"a &amp; b\">x</annotation>"), std::string::npos);
}

TEST(XmlIo, MixedContentKeepsItsTextExactly) {
  // Found by the fuzzer: text beside child elements must not gain the writer's indentation. And
  // it stays where it was among them (issue 37: `check  later<b>me</b>` before).
  const Annotation a = parse_annotation(
      "<annotation><source><database>VMRD</database> by hand <tool v=\"2\">x</tool>"
      "</source><note>check <b>me</b> <i>now</i> later</note></annotation>",
      "a.xml");
  ASSERT_EQ(a.extra.size(), 2u);
  const XmlElement& source = a.extra[0].element;
  EXPECT_EQ(source.text, "");
  ASSERT_EQ(source.children.size(), 3u);
  EXPECT_EQ(source.children[1], (XmlElement{"", {}, " by hand ", {}, XmlKind::text}));
  const XmlElement& note = a.extra[1].element;
  EXPECT_EQ(note.text, "check ");
  ASSERT_EQ(note.children.size(), 4u);
  EXPECT_EQ(note.children[1].text, " ");  // white space between two elements is content here
  EXPECT_EQ(note.children[3].text, " later");
  const std::string xml = format_annotation(a);
  EXPECT_EQ(xml,
            "<annotation>\n"
            "\t<source><database>VMRD</database> by hand <tool v=\"2\">x</tool></source>\n"
            "\t<note>check <b>me</b> <i>now</i> later</note>\n"
            "</annotation>\n");
  EXPECT_EQ(parse_annotation(xml, "b.xml"), a);
}

TEST(XmlIo, AttributesOfTheRootAreKept) {
  // LabelImg marks a verified image with verified="yes" on <annotation>.
  const Annotation a = parse_annotation(
      "<annotation verified=\"yes\" note=\"a &amp; b\"><folder>VMRD</folder></annotation>",
      "a.xml");
  ASSERT_EQ(a.attributes.size(), 2u);
  EXPECT_EQ(a.attributes[0], (std::pair<std::string, std::string>{"verified", "yes"}));
  EXPECT_EQ(a.attributes[1], (std::pair<std::string, std::string>{"note", "a & b"}));
  const std::string xml = format_annotation(a);
  EXPECT_EQ(xml.substr(0, xml.find('\n')), "<annotation verified=\"yes\" note=\"a &amp; b\">");
  EXPECT_EQ(parse_annotation(xml, "b.xml"), a);
  EXPECT_EQ(format_annotation(Annotation{}).substr(0, 13), "<annotation>\n");
}

TEST(XmlIo, WhiteSpaceAndControlCharactersRoundTrip) {
  // Found by fuzzing: each of these read back differently before the writer escaped them.
  for (const std::string xml : {
           "<annotation><ox>\v<e/></ox></annotation>",
           "<annotation><x><![CDATA[ ]]></x></annotation>",
           "<annotation><x><![CDATA[ ]]><y/></x></annotation>",
           "<annotation><filename>a&#13;b.jpg</filename></annotation>",
           "<annotation><x k=\"a&#9;b&#10;c\"/></annotation>",
           "<annotation><object><name><![CDATA[  ]]></name><bndbox><xmin>1</xmin><ymin>1</ymin>"
           "<xmax>2</xmax><ymax>2</ymax></bndbox><index>1</index><father/><children/></object>"
           "</annotation>",
       }) {
    const Annotation a = parse_annotation(xml, "a.xml");
    const std::string once = format_annotation(a);
    EXPECT_EQ(parse_annotation(once, "b.xml"), a) << xml << "\n" << once;
  }
  EXPECT_EQ(parse_annotation("<annotation><filename>a&#13;b.jpg</filename></annotation>", "a.xml")
                .filename,
            "a\rb.jpg");
}

TEST(XmlIo, DeeplyNestedUnknownElementsAreRefusedNotAStackOverflow) {
  std::string xml = "<annotation>\n";
  for (int k = 0; k < 30000; ++k) xml += "<x>";
  for (int k = 0; k < 30000; ++k) xml += "</x>";
  xml += "</annotation>";
  EXPECT_EQ(xml_error_of(xml), "a.xml:2:301: elements nested more than 100 deep");
  std::string ok = "<annotation>";
  for (int k = 0; k < 99; ++k) ok += "<x>";
  for (int k = 0; k < 99; ++k) ok += "</x>";
  ok += "</annotation>";
  const Annotation a = parse_annotation(ok, "a.xml");
  EXPECT_EQ(parse_annotation(format_annotation(a), "b.xml"), a);
}

TEST(XmlIo, ExtrasOfARemovedObjectAreNotLost) {
  Annotation a = parse_annotation(
      "<annotation><object><name>a</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>2</xmax>"
      "<ymax>2</ymax></bndbox><index>1</index><father/><children/></object><note>n</note>"
      "</annotation>",
      "a.xml");
  a.objects.clear();
  const Annotation b = parse_annotation(format_annotation(a), "a.xml");
  ASSERT_EQ(b.extra.size(), 1u);
  EXPECT_EQ(b.extra[0].element.name, "note");
}

TEST(XmlIo, WriteIsAtomicAndReadsBack) {
  testing::TempDir dir;
  const auto path = dir / "00001.xml";
  Annotation a;
  a.filename = "00001.jpg";
  a.size = {10, 10, 3};
  write_annotation(path, a);
  EXPECT_EQ(read_annotation(path), a);
  a.filename = "other.jpg";
  write_annotation(path, a);
  EXPECT_EQ(read_annotation(path), a);
  // Nothing but the target is left in the folder: the temporary was renamed over it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(XmlIo, DetailedParsingCollectsEveryProblemAndPosition) {
  const std::string xml =
      "<annotation>\n"
      "  <filename>1.jpg</filename>\n"
      "  <object>\n"
      "    <name>pen</name>\n"
      "    <bndbox><xmin>x</xmin><ymin>2</ymin><ymax>4</ymax></bndbox>\n"
      "    <index>1</index>\n"
      "    <father><num>a</num><num>2</num></father>\n"
      "  </object>\n"
      "  <object>\n"
      "    <name>box</name>\n"
      "    <bndbox><xmin>1</xmin><ymin>2</ymin><xmax>3</xmax><ymax>4</ymax></bndbox>\n"
      "    <index>2</index><father/><children><num>1</num></children>\n"
      "  </object>\n"
      "</annotation>\n";
  AnnotationDetails details;
  const Annotation a = parse_annotation_detailed(xml, "a.xml", details);
  ASSERT_EQ(details.problems.size(), 4u);
  EXPECT_EQ(details.problems[0], (ParseProblem{ProblemKind::bad_number, 5, 13, 0,
                                               "<xmin> is not a finite number: 'x'"}));
  EXPECT_EQ(details.problems[1],
            (ParseProblem{ProblemKind::missing_element, 5, 5, 0, "<bndbox> has no <xmax>"}));
  EXPECT_EQ(details.problems[2],
            (ParseProblem{ProblemKind::bad_number, 7, 13, 0, "<num> is not an integer: 'a'"}));
  EXPECT_EQ(details.problems[3],
            (ParseProblem{ProblemKind::missing_element, 3, 3, 0, "<object> has no <children>"}));
  ASSERT_EQ(a.objects.size(), 2u);
  EXPECT_TRUE(std::isnan(a.objects[0].box.xmin));
  EXPECT_TRUE(std::isnan(a.objects[0].box.xmax));
  EXPECT_EQ(a.objects[0].box.ymax, 4);
  EXPECT_EQ(a.objects[0].parents, std::vector<int>{2});
  ASSERT_EQ(details.objects.size(), 2u);
  EXPECT_FALSE(details.objects[0].complete);
  EXPECT_TRUE(details.objects[1].complete);
  EXPECT_EQ(details.objects[1].object, (ElementPosition{9, 3}));
  EXPECT_EQ(details.objects[1].index, (ElementPosition{12, 5}));
  EXPECT_EQ(details.objects[1].children, (ElementPosition{12, 30}));
  EXPECT_EQ(details.filename, (ElementPosition{2, 3}));
  // The strict reader stops at the first of them.
  EXPECT_EQ(xml_error_of(xml), "a.xml:5:13: <xmin> is not a finite number: 'x'");
}

TEST(XmlIo, DetailedParsingSaysWhichFieldsWereReadWell) {
  const std::string xml =
      "<annotation>\n"
      "  <size><width>64O</width><height>480</height></size>\n"
      "  <object><name>a</name><index>4294967297</index><father><num>x</num></father>"
      "<children/></object>\n"
      "  <object><name>b</name><index>2</index><father/><children>3</children></object>\n"
      "  <object><name>c</name><index>3</index><father/><children/></object>\n"
      "</annotation>\n";
  AnnotationDetails details;
  parse_annotation_detailed(xml, "a.xml", details);
  EXPECT_FALSE(details.size_read);
  ASSERT_EQ(details.objects.size(), 3u);
  const ObjectPositions& a = details.objects[0];
  EXPECT_FALSE(a.index_read);
  EXPECT_FALSE(a.father_read);
  EXPECT_TRUE(a.children_read);
  const ObjectPositions& b = details.objects[1];
  EXPECT_TRUE(b.index_read);
  EXPECT_TRUE(b.father_read);
  EXPECT_FALSE(b.children_read);  // text, not <num>
  const ObjectPositions& c = details.objects[2];
  EXPECT_TRUE(c.index_read && c.father_read && c.children_read);
  ASSERT_GE(details.problems.size(), 2u);
  EXPECT_EQ(details.problems[0].message, "<width> is not an integer: '64O'");
  EXPECT_EQ(details.problems[1].message,
            "<index> is out of range: '4294967297' (32-bit integers: -2147483648 to 2147483647)");
  // Missing elements are not read either; a <size> without a <height> is not.
  parse_annotation_detailed(
      "<annotation><size><width>1</width></size><object><name>a</name>"
      "</object></annotation>",
      "a.xml", details);
  EXPECT_FALSE(details.size_read);
  EXPECT_FALSE(details.objects[0].index_read || details.objects[0].father_read ||
               details.objects[0].children_read);
  parse_annotation_detailed(
      "<annotation><size><width>1</width><height>2</height></size>"
      "</annotation>",
      "a.xml", details);
  EXPECT_TRUE(details.size_read);
}

TEST(XmlIo, DetailedParsingOfMalformedXml) {
  AnnotationDetails details;
  const Annotation a =
      parse_annotation_detailed("<annotation>\n<object>\n</annotation>", "a.xml", details);
  ASSERT_EQ(details.problems.size(), 1u);
  EXPECT_EQ(details.problems[0].kind, ProblemKind::malformed);
  EXPECT_EQ(details.problems[0].line, 3);
  EXPECT_TRUE(a.objects.empty());
}

TEST(XmlIo, ReadMissingFile) {
  try {
    read_annotation("/nonexistent/x.xml");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.xml: cannot read: No such file or directory");
  }
}

// ---- Lossless: comments, processing instructions, the declaration, CDATA, mixed content ----

// A file in canonical form with every kind of node the model keeps, at every level: before and
// after the root, among the annotation's children, inside <object>, <size>, <bndbox>, inside
// unknown elements, inside known value elements and in <father>/<children>.
const char* kEveryNode = R"(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE annotation SYSTEM "vmrd.dtd">
<!-- relabelled 2024-05-01 -- by hand -->
<?xml-stylesheet type="text/xsl" href="view.xsl"?>
<annotation verified="yes">
	<!-- first -->
	<folder>VMRD<!-- was: voc --></folder>
	<filename>00001.jpg</filename>
	<source>
		<database>VMRD</database>
		<!-- inside an unknown element -->
		<note>check <b>me</b> <i>now</i> later<![CDATA[ <raw> ]]></note>
	</source>
	<size>
		<!-- size first -->
		<width>640<!-- from the camera --></width>
		<height>480</height>
		<?check height?>
		<depth>3</depth>
	</size>
	<![CDATA[raw <text> & more]]>
	stray text in &lt;annotation&gt;
	<object>
		<name>remote controller<!-- or: tv remote --></name>
		<!-- after name -->
		<pose>Unspecified</pose>
		<truncated>0</truncated>
		<difficult>0</difficult>
		<bndbox>
			<!-- box first -->
			<xmin>38<?unit px?></xmin>
			<ymin>275</ymin>
			<![CDATA[inside bndbox]]>
			<xmax>279</xmax>
			<ymax>326</ymax>
		</bndbox>
		<index>2<!-- the remote --></index>
		<father><!-- the table --><num>1<!-- box --></num><!-- after 1 --></father>
		<children><num>3</num><num>4</num><!-- both --></children>
		<grasp_count>2</grasp_count>
		note in object
	</object>
	<!-- between objects -->
	<object>
		<name>box</name>
		<pose>Unspecified</pose>
		<truncated>0</truncated>
		<difficult>0</difficult>
		<bndbox>
			<xmin>1</xmin>
			<ymin>2</ymin>
			<xmax>3</xmax>
			<ymax>4</ymax>
		</bndbox>
		<index>1</index>
		<father></father>
		<children><num>2</num></children>
	</object>
</annotation>
<!-- end of file -->
<?end x?>
)";

TEST(XmlIoLossless, CanonicalFileWithEveryKindOfNodeComesBackByteForByte) {
  const Annotation a = parse_annotation(kEveryNode, "a.xml");
  EXPECT_EQ(format_annotation(a), kEveryNode);
  EXPECT_EQ(parse_annotation(format_annotation(a), "b.xml"), a);
  AnnotationDetails details;
  EXPECT_EQ(parse_annotation_detailed(kEveryNode, "a.xml", details), a);
  EXPECT_TRUE(details.problems.empty());

  // Where each node is kept.
  ASSERT_EQ(a.prolog.size(), 4u);
  EXPECT_EQ(
      a.prolog[0],
      (XmlElement{"", {{"version", "1.0"}, {"encoding", "UTF-8"}}, "", {}, XmlKind::declaration}));
  EXPECT_EQ(a.prolog[1],
            (XmlElement{"", {}, "annotation SYSTEM \"vmrd.dtd\"", {}, XmlKind::doctype}));
  EXPECT_EQ(a.prolog[2],
            (XmlElement{"", {}, " relabelled 2024-05-01 -- by hand ", {}, XmlKind::comment}));
  EXPECT_EQ(
      a.prolog[3],
      (XmlElement{"xml-stylesheet", {}, "type=\"text/xsl\" href=\"view.xsl\"", {}, XmlKind::pi}));
  ASSERT_EQ(a.epilog.size(), 2u);
  EXPECT_EQ(a.epilog[1], (XmlElement{"end", {}, "x", {}, XmlKind::pi}));
  auto anchors = [](const std::vector<ExtraElement>& extra) {
    std::vector<std::string> out;
    for (const ExtraElement& x : extra) {
      out.push_back(x.after + (x.object_position >= 0 ? "@" + std::to_string(x.object_position)
                                                      : std::string()));
    }
    return out;
  };
  EXPECT_EQ(anchors(a.extra),
            (std::vector<std::string>{"", "folder/", "filename", "size/", "size/width/",
                                      "size/height", "size", "size", "object@0"}));
  EXPECT_EQ(a.extra[7].element,
            (XmlElement{"", {}, "stray text in <annotation>", {}, XmlKind::text}));
  EXPECT_EQ(a.objects[0].name, "remote controller");  // the comment is not part of the value
  EXPECT_EQ(a.objects[0].box.xmin, 38);
  EXPECT_EQ(a.objects[0].index, 2);
  EXPECT_EQ(a.objects[0].parents, std::vector<int>{1});
  EXPECT_EQ(anchors(a.objects[0].extra),
            (std::vector<std::string>{"name/", "name", "bndbox/", "bndbox/xmin/", "bndbox/ymin",
                                      "index/", "father/0", "father/1/", "father/1", "children/2",
                                      "children", "children"}));
  EXPECT_EQ(a.objects[0].extra[11].element,
            (XmlElement{"", {}, "note in object", {}, XmlKind::text}));
}

TEST(XmlIoLossless, KnownElementsInAnotherOrderReadTheSameAfterARewrite) {
  // Found by the fuzzer: with <filename> after an object (or <name> after <index>), the nodes
  // kept after each came back in another order once rewritten in canonical order.
  const std::string xml =
      "<annotation><object><index>1</index><!--i--><name>a</name><!--n--><bndbox><ymax>2</ymax>"
      "<x/><xmin>1</xmin><ymin>1</ymin><xmax>2</xmax></bndbox><father/><children/></object>"
      "<!--after the object--><filename>f</filename><!--after filename--></annotation>";
  const Annotation a = parse_annotation(xml, "a.xml");
  const std::string out = format_annotation(a);
  EXPECT_EQ(parse_annotation(out, "b.xml"), a);
  EXPECT_EQ(format_annotation(parse_annotation(out, "b.xml")), out);
  ASSERT_EQ(a.extra.size(), 2u);
  EXPECT_EQ(a.extra[0].element.text, "after filename");
  ASSERT_EQ(a.objects[0].extra.size(), 3u);
  EXPECT_EQ(a.objects[0].extra[0].element.text, "n");
  EXPECT_EQ(a.objects[0].extra[1].after, "bndbox/ymax");
  EXPECT_EQ(a.objects[0].extra[2].element.text, "i");
  // sort_kept_nodes puts nodes built in code in that order.
  Annotation b = a;
  std::reverse(b.objects[0].extra.begin(), b.objects[0].extra.end());
  std::reverse(b.extra.begin(), b.extra.end());
  EXPECT_NE(b, a);
  sort_kept_nodes(b);
  EXPECT_EQ(b, a);
}

TEST(XmlIoLossless, BothWaysOfWritingAnObjectGiveTheSameText) {
  // The writer has a quick path for an object with no other node in it; an object with one (here
  // a comment at an anchor written at the end of the object) goes the general way. Without that
  // line, the two texts are the same.
  std::mt19937_64 rng(11);
  testing::RandomOptions options;
  options.extras = false;
  options.max_objects = 20;
  for (int k = 0; k < 200; ++k) {
    const Annotation plain = testing::random_annotation(rng, options);
    Annotation marked = plain;
    for (Object& o : marked.objects) {
      o.extra.push_back({"no such anchor", -1, XmlElement{"", {}, "m", {}, XmlKind::comment}});
    }
    std::string general = format_annotation(marked);
    for (std::size_t at; (at = general.find("\t\t<!--m-->\n")) != std::string::npos;) {
      general.erase(at, 11);
    }
    ASSERT_EQ(general, format_annotation(plain)) << k;
  }
}

TEST(XmlIoLossless, AnUnknownElementIsKeptAsWritten) {
  // White space is content inside an unknown element: its layout comes back as it was, and so
  // does a space between two elements of mixed content.
  const std::string xml =
      "<annotation>\n"
      "  <source>\n"
      "      <database>VMRD</database>\n"
      "    <!-- odd layout -->  <x/>\n"
      "  </source>\n"
      "\t<note>a <b>b</b> <i>c</i><![CDATA[ & ]]> <?pi d?>e</note>\n"
      "\t<empty>  </empty>\n"
      "</annotation>\n";
  const Annotation a = parse_annotation(xml, "a.xml");
  const std::string out = format_annotation(a);
  EXPECT_NE(out.find("\t<source>\n"
                     "      <database>VMRD</database>\n"
                     "    <!-- odd layout -->  <x/>\n"
                     "  </source>\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("\t<note>a <b>b</b> <i>c</i><![CDATA[ & ]]> <?pi d?>e</note>\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("\t<empty>  </empty>\n"), std::string::npos) << out;
  EXPECT_EQ(parse_annotation(out, "b.xml"), a);
  EXPECT_EQ(format_annotation(parse_annotation(out, "b.xml")), out);
}

TEST(XmlIoLossless, WhereNodesInsideKnownElementsGo) {
  // Inside a known element that holds a value, the value is all its text, and the comment (or
  // any other node) is written inside it after the value. In <father>/<children> a comment stays
  // after the <num> it followed. Text directly in <object> loses the layout around it.
  const std::string xml =
      "<annotation> lead <folder>VM<!--a-->RD</folder><object>\n"
      "  first words\n"
      "  <name> pe<!--b-->n </name>\n"
      "  <bndbox> b <xmin><!--c-->1</xmin><ymin>2<x/></ymin><xmax>3</xmax><ymax>4</ymax></bndbox>\n"
      "  <index>1<!--d-->2</index>\n"
      "  <father>\n    <num>7</num> <!--e-->\n    <num><!--f-->8</num>\n  </father>\n"
      "  <children/>\n"
      "     loose   text \n"
      "</object></annotation>";
  const Annotation a = parse_annotation(xml, "a.xml");
  EXPECT_EQ(a.folder, "VMRD");
  EXPECT_EQ(a.objects[0].name, " pen ");
  EXPECT_EQ(a.objects[0].index, 12);
  EXPECT_EQ(a.objects[0].parents, (std::vector<int>{7, 8}));
  const std::string out = format_annotation(a);
  EXPECT_NE(out.find("<annotation>\n\tlead\n\t<folder>VMRD<!--a--></folder>\n"), std::string::npos)
      << out;
  EXPECT_NE(out.find("\t<object>\n\t\tfirst words\n\t\t<name> pen <!--b--></name>\n"),
            std::string::npos)
      << out;
  EXPECT_NE(
      out.find("\t\t<bndbox>\n\t\t\tb\n\t\t\t<xmin>1<!--c--></xmin>\n\t\t\t<ymin>2<x/></ymin>\n"),
      std::string::npos)
      << out;
  EXPECT_NE(out.find("\t\t<index>12<!--d--></index>\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\t\t<father><num>7</num><!--e--><num>8<!--f--></num></father>\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("\t\t<children></children>\n\t\tloose   text\n\t</object>\n"),
            std::string::npos)
      << out;
  EXPECT_EQ(parse_annotation(out, "b.xml"), a);
  EXPECT_EQ(format_annotation(parse_annotation(out, "b.xml")), out);

  // A <num> removed (by vmrd fix, say): the comments of the nums now gone go at the end of the
  // list, not lost.
  Annotation b = a;
  b.objects[0].parents = {7};
  EXPECT_NE(format_annotation(b).find("<father><num>7</num><!--e--><!--f--></father>"),
            std::string::npos);
}

TEST(XmlIoLossless, NodesOfARemovedObjectOrSizeAreNotLost) {
  Annotation a = parse_annotation(
      "<annotation><size><width>4<!--w--></width><height>3</height></size><object><name>a</name>"
      "<bndbox><xmin>1</xmin><ymin>1</ymin><xmax>2</xmax><ymax>2</ymax></bndbox><index>1</index>"
      "<father/><children/></object><!--after the object--></annotation>",
      "a.xml");
  a.objects.clear();
  a.has_size = false;
  const std::string out = format_annotation(a);
  EXPECT_EQ(out, "<annotation>\n\t<!--w-->\n\t<!--after the object-->\n</annotation>\n");
}

TEST(XmlIoLossless, ValuesMadeInCodeReadBackEqualOrAreRefused) {
  auto node = [](XmlKind kind, std::string text, std::string name = "") {
    return XmlElement{std::move(name), {}, std::move(text), {}, kind};
  };
  auto with = [](XmlElement e) {
    Annotation a;
    a.extra.push_back({"filename", -1, std::move(e)});
    return a;
  };
  // XML 1.0 does not allow "--" in a comment or a "-" at its end, but pugixml reads both back
  // exactly, and a file that holds them keeps them byte for byte.
  for (const char* text : {"a -- b", "ends in -", "-", "", "->", "<tag> & \"q\""}) {
    const Annotation a = with(node(XmlKind::comment, text));
    const std::string xml = format_annotation(a);
    EXPECT_NE(xml.find(std::string("\t<!--") + text + "-->\n"), std::string::npos) << xml;
    EXPECT_EQ(parse_annotation(xml, "a.xml"), a) << text;
  }
  for (const XmlElement& e : {node(XmlKind::pi, "", "t"), node(XmlKind::pi, "x ? > y? >", "a-b"),
                              node(XmlKind::cdata, ""), node(XmlKind::cdata, "]] > <&>")}) {
    const Annotation a = with(e);
    EXPECT_EQ(parse_annotation(format_annotation(a), "a.xml"), a) << format_annotation(a);
  }
  // What no XML text can hold is refused, with what it is.
  auto refusal = [](const Annotation& a) {
    try {
      format_annotation(a);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string cannot = "cannot write the annotation as XML: ";
  EXPECT_EQ(refusal(with(node(XmlKind::comment, "a-->b"))),
            cannot + "a comment cannot hold \"-->\"");
  EXPECT_EQ(refusal(with(node(XmlKind::comment, "a\rb"))),
            cannot + "a comment cannot hold a carriage return (it reads back as a line feed)");
  EXPECT_EQ(refusal(with(node(XmlKind::cdata, "a]]>b"))),
            cannot + "a CDATA section cannot hold \"]]>\"");
  EXPECT_EQ(refusal(with(node(XmlKind::pi, "a?>b", "t"))),
            cannot + "a processing instruction cannot hold \"?>\"");
  EXPECT_EQ(refusal(with(node(XmlKind::pi, " a", "t"))),
            cannot +
                "a processing instruction cannot start with white space (it is read as a "
                "separator)");
  EXPECT_EQ(refusal(with(node(XmlKind::pi, "a", "XmL"))),
            cannot + "a processing instruction cannot be named 'XmL' (that is the declaration)");
  EXPECT_EQ(refusal(with(node(XmlKind::pi, "a", "1x"))),
            cannot + "a processing instruction needs a target that is an XML name, not '1x'");
  EXPECT_EQ(refusal(with(node(XmlKind::text, " padded"))),
            cannot +
                "text among known elements cannot be empty or have white space at either end "
                "(that is layout): ' padded'");
  Annotation twice = with(node(XmlKind::text, "a"));
  twice.extra.push_back({"filename", -1, node(XmlKind::text, "b")});
  EXPECT_EQ(refusal(twice), cannot + "text among known elements cannot follow other text: 'b'");
  twice.extra.insert(twice.extra.begin() + 1, {"filename", -1, node(XmlKind::comment, "c")});
  EXPECT_EQ(parse_annotation(format_annotation(twice), "a.xml"), twice);
  Annotation inside;
  inside.extra.push_back({"filename/", -1, node(XmlKind::text, "x")});
  EXPECT_EQ(refusal(inside),
            cannot + "a text node inside a known element would be read as part of its value");
  XmlElement mixed{"m", {}, "a", {node(XmlKind::text, "b")}};
  EXPECT_EQ(refusal(with(mixed)),
            cannot +
                "<m>: a text node cannot follow text (the two read back as one; the text before "
                "the first child node is the element's `text`)");
  mixed.children.insert(mixed.children.begin(), XmlElement{"e", {}, "", {}});
  EXPECT_EQ(parse_annotation(format_annotation(with(mixed)), "a.xml"), with(mixed));
  EXPECT_EQ(refusal(with(node(XmlKind::declaration, ""))),
            cannot + "an XML declaration can only come before <annotation>");
  Annotation prolog;
  prolog.prolog.push_back(node(XmlKind::doctype, "a > b"));
  EXPECT_EQ(refusal(prolog),
            cannot + "this DOCTYPE would not read back as it is: <!DOCTYPE a > b>");
  prolog.prolog = {XmlElement{"x", {}, "", {}}};
  EXPECT_EQ(refusal(prolog), cannot +
                                 "only a declaration, a DOCTYPE, comments and processing "
                                 "instructions can come before <annotation>");
  prolog.prolog = {node(XmlKind::doctype, "a [ <!ELEMENT a ANY> ]")};
  EXPECT_EQ(parse_annotation(format_annotation(prolog), "a.xml"), prolog);
  prolog.epilog = {node(XmlKind::doctype, "a")};
  EXPECT_EQ(refusal(prolog),
            cannot + "only comments and processing instructions can come after </annotation>");
}

// ---- Encodings: UTF-8 only, and exact positions ----

std::string utf16(std::string_view ascii, bool big_endian) {
  std::string out;
  for (char c : ascii) {
    out += big_endian ? '\0' : c;
    out += big_endian ? c : '\0';
  }
  return out;
}

std::string utf32(std::string_view ascii, bool big_endian) {
  std::string out;
  for (char c : ascii) {
    out += big_endian ? std::string(3, '\0') + c : c + std::string(3, '\0');
  }
  return out;
}

TEST(XmlIoEncoding, Utf16AndUtf32AreRefusedAt1_1WithWhatTheyAre) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<annotation>\n<object></object>\n</annotation>\n";
  const std::string le = "UTF-16 little-endian", be = "UTF-16 big-endian";
  const std::string then = ": vmrd reads UTF-8; convert it, e.g. iconv -f ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"\xFF\xFE" + utf16(xml, false), le + " (byte-order mark FF FE)" + then + "UTF-16 -t UTF-8"},
      {"\xFE\xFF" + utf16(xml, true), be + " (byte-order mark FE FF)" + then + "UTF-16 -t UTF-8"},
      {utf16(xml, false), le + " (no byte-order mark)" + then + "UTF-16LE -t UTF-8"},
      {utf16(xml, true), be + " (no byte-order mark)" + then + "UTF-16BE -t UTF-8"},
      {utf16("<annotation/>", false), le + " (no byte-order mark)" + then + "UTF-16LE -t UTF-8"},
      {std::string("\xFF\xFE\0\0", 4) + utf32(xml, false),
       "UTF-32 little-endian (byte-order mark FF FE 00 00)" + then + "UTF-32 -t UTF-8"},
      {std::string("\0\0\xFE\xFF", 4) + utf32(xml, true),
       "UTF-32 big-endian (byte-order mark 00 00 FE FF)" + then + "UTF-32 -t UTF-8"},
      {utf32(xml, false), "UTF-32 little-endian (no byte-order mark)" + then + "UTF-32LE -t UTF-8"},
      {utf32(xml, true), "UTF-32 big-endian (no byte-order mark)" + then + "UTF-32BE -t UTF-8"},
  };
  for (const auto& [bytes, what] : cases) {
    EXPECT_EQ(xml_error_of(bytes), "a.xml:1:1: the file is " + what);
    AnnotationDetails details;
    parse_annotation_detailed(bytes, "a.xml", details);
    ASSERT_EQ(details.problems.size(), 1u);
    EXPECT_EQ(details.problems[0],
              (ParseProblem{ProblemKind::malformed, 1, 1, -1, "the file is " + what}));
  }
  // Through a file too (read_annotation parses in place).
  testing::TempDir dir;
  testing::write_text(dir / "a.xml", cases[0].first);
  EXPECT_THROW(read_annotation(dir / "a.xml"), ParseError);
}

TEST(XmlIoEncoding, ADeclarationOfAnotherEncodingIsRefused) {
  const std::string then =
      ": vmrd reads UTF-8; convert the file, e.g. iconv -f ISO-8859-1 -t UTF-8, and write "
      "encoding=\"UTF-8\" in its declaration";
  EXPECT_EQ(xml_error_of("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<annotation/>"),
            "a.xml:1:1: the XML declaration says encoding=\"ISO-8859-1\"" + then);
  EXPECT_EQ(xml_error_of("<!-- c -->\n  <?xml version='1.0' encoding='ISO-8859-1'?><annotation/>"),
            "a.xml:2:3: the XML declaration says encoding=\"ISO-8859-1\"" + then);
  // pugixml would have converted the Latin-1 byte E9 (e acute); it is kept as it is.
  const std::string latin = "<?xml version=\"1.0\" encoding=\"latin1\"?><annotation/>";
  EXPECT_NE(xml_error_of(latin).find("encoding=\"latin1\""), std::string::npos);
  for (const char* ok : {"UTF-8", "utf-8", "US-ASCII", "ascii"}) {
    const std::string xml = std::string("<?xml version=\"1.0\" encoding=\"") + ok +
                            "\"?>\n<annotation><filename>caf\xC3\xA9</filename></annotation>\n";
    const Annotation a = parse_annotation(xml, "a.xml");
    EXPECT_EQ(a.filename, "caf\xC3\xA9");
    const std::string out = format_annotation(a);
    EXPECT_EQ(out.substr(0, out.find('\n')), xml.substr(0, xml.find('\n')));
  }
}

TEST(XmlIoEncoding, AUtf8ByteOrderMarkKeepsPositionsExactAndIsKeptOnARewrite) {
  const std::string bom = "\xEF\xBB\xBF";
  const std::string bad = "<annotation><objet></object></annotation>";
  EXPECT_EQ(xml_error_of(bad), "a.xml:1:22: XML is not well formed: Start-end tags mismatch");
  EXPECT_EQ(xml_error_of(bom + bad), xml_error_of(bad));
  EXPECT_EQ(xml_error_of(bom + "  <annotation><object/></annotation>"),
            "a.xml:1:15: <object> has no <name>");
  AnnotationDetails details;
  parse_annotation_detailed(bom + "<annotation><filename>a</filename></annotation>", "a.xml",
                            details);
  EXPECT_EQ(details.filename, (ElementPosition{1, 13}));
  testing::TempDir dir;
  testing::write_text(dir / "b.xml", bom + "  <annotation><object/></annotation>");
  try {
    read_annotation(dir / "b.xml");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.column(), 15);
  }

  const std::string canonical = bom + "<annotation>\n\t<filename>a</filename>\n</annotation>\n";
  const Annotation a = parse_annotation(canonical, "a.xml");
  EXPECT_TRUE(a.byte_order_mark);
  EXPECT_EQ(a.filename, "a");
  EXPECT_EQ(format_annotation(a), canonical);
  EXPECT_FALSE(parse_annotation(canonical.substr(3), "a.xml").byte_order_mark);
}

}  // namespace
}  // namespace vmrd

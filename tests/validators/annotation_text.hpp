// Small annotations for the validator tests, written one element per line so that every finding
// has a known line: lines 1-4 are the header (<filename> at 2, <size> at 3), the first object
// starts at line 5, the second at 12, the third at 19 (7 lines each: <object>, <name>, <bndbox>,
// <index>, <father>, <children>, </object>).
#pragma once

#include <string>

namespace vmrd::testing {

inline std::string object(int index, const std::string& name, const std::string& box,
                          const std::string& father, const std::string& children) {
  return "  <object>\n"
         "    <name>" +
         name +
         "</name>\n"
         "    <bndbox>" +
         box +
         "</bndbox>\n"
         "    <index>" +
         std::to_string(index) +
         "</index>\n"
         "    <father>" +
         father +
         "</father>\n"
         "    <children>" +
         children +
         "</children>\n"
         "  </object>\n";
}

inline std::string box(int x1, int y1, int x2, int y2) {
  return "<xmin>" + std::to_string(x1) + "</xmin><ymin>" + std::to_string(y1) + "</ymin><xmax>" +
         std::to_string(x2) + "</xmax><ymax>" + std::to_string(y2) + "</ymax>";
}

// <size> is 640x480: "  <size><width>640</width><height>480</height><depth>3</depth></size>",
// <width> at column 9, <height> at 27.
inline std::string annotation(const std::string& objects,
                              const std::string& filename = "00001.jpg") {
  return "<annotation>\n"
         "  <filename>" +
         filename +
         "</filename>\n"
         "  <size><width>640</width><height>480</height><depth>3</depth></size>\n"
         "  <folder>VMRD</folder>\n" +
         objects + "</annotation>\n";
}

// Pen 1 resting on box 2: the objects of a clean image.
inline const std::string kPen = object(1, "pen", box(10, 10, 50, 50), "<num>2</num>", "");
inline const std::string kBox = object(2, "box", box(5, 5, 200, 200), "", "<num>1</num>");

}  // namespace vmrd::testing

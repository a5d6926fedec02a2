// Reading and writing annotation XML (Annotations/<id>.xml), as docs/format.md describes.
//
// Reading keeps what the model does not know, with its place, so that writing puts it back where
// it was: unknown elements (<source>, <segmented>, custom object fields, unknown elements inside
// <size> and <bndbox>) exactly as written, white space and mixed content included; comments,
// processing instructions and CDATA sections wherever they are; the XML declaration, a DOCTYPE
// and what comes before and after <annotation>; a UTF-8 byte-order mark (see types.hpp for where
// each is kept). read -> write -> read gives an equal Annotation, and a file in the canonical form
// the writer writes comes back byte for byte. The known elements are written in VMRD's layout,
// so the white space between them is not kept.
//
// Files are read as UTF-8. A file in UTF-16 or UTF-32 (with or without a byte-order mark), or
// whose XML declaration names another encoding, is refused at 1:1 (at the declaration) with what
// it is and how to convert it: a converting parser's positions would not be the file's.
//
// Bad input throws vmrd::ParseError with `path:line:col: what is wrong`; the position is that of
// the '<' of the element at fault (for a missing child, its parent), or pugixml's for XML that is
// not well formed. Columns count bytes, from after a byte-order mark.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vmrd/types.hpp"

namespace vmrd {

// Parses annotation XML held in memory; `path` is only used in error messages.
Annotation parse_annotation(std::string_view xml, const std::string& path);

// What kind of problem a file has (the validator maps each to a finding code).
enum class ProblemKind {
  malformed,           // not well-formed XML, or a root other than <annotation>
  missing_element,     // a required element is missing
  bad_number,          // a number that is not finite, or not an integer where one is needed
  duplicate_element,   // a known element given twice in one parent
  unexpected_element,  // something other than <num> in <father>/<children>
};

struct ParseProblem {
  ProblemKind kind;
  int line = 0, column = 0;
  int object_position = -1;  // the object (position in the file) it is in, or -1
  std::string message;
  bool operator==(const ParseProblem&) const = default;
};

// 1-based line and column of an element's '<' (0 when the element is not there).
struct ElementPosition {
  int line = 0, column = 0;
  bool operator==(const ElementPosition&) const = default;
};

struct ObjectPositions {
  ElementPosition object, name, bndbox, index, father, children;
  bool complete = true;  // false when a problem was found inside this object
  // Which fields were read well, for the checks that depend on them: <index> present and an
  // integer; <father>/<children> present with nothing in them but <num> integers. (A <name> was
  // read when `name` has a position; a box when its four coordinates are finite.)
  bool index_read = false, father_read = false, children_read = false;
};

// Where things are in a file, and every problem found in it.
struct AnnotationDetails {
  ElementPosition filename, size;
  bool size_read = false;                // <size> has a <width> and a <height>, both integers
  std::vector<ObjectPositions> objects;  // parallel to Annotation::objects
  std::vector<ParseProblem> problems;
};

// Parses as much as it can, recording every problem in `details` instead of throwing: for the
// validator, which reports all of them. What could not be read keeps its default, except
// coordinates that are missing or not finite, which are NaN. For XML that is not well formed
// there is one problem and an empty annotation.
Annotation parse_annotation_detailed(std::string_view xml, const std::string& path,
                                     AnnotationDetails& details);

// Reads and parses one annotation file.
Annotation read_annotation(const std::filesystem::path& path);

// The XML text of an annotation: tab-indented like VMRD's own files, integral coordinates
// written as integers, other numbers in the shortest form that reads back exactly; the nodes the
// model keeps besides known elements in their places (see types.hpp). Throws
// std::invalid_argument for a node no XML text can hold so that it reads back equal (a comment
// holding "-->", a processing instruction holding "?>": XmlElement lists them); what the reader
// returns is always written.
std::string format_annotation(const Annotation& annotation);

// Puts the nodes kept in Annotation::extra and each Object::extra in the order the writer writes
// them, which is the order reading gives (stable: the nodes of one anchor keep their order). For
// an annotation built in code that is to compare equal to what reading its text gives.
void sort_kept_nodes(Annotation& annotation);

// Writes an annotation atomically (see write_file_atomic).
void write_annotation(const std::filesystem::path& path, const Annotation& annotation,
                      bool durable = true);

}  // namespace vmrd

// Reading and writing annotation XML (Annotations/<id>.xml), as docs/format.md describes.
//
// Reading keeps what the model does not know (elements such as <source> or <segmented>, custom
// object fields, unknown elements inside <size> and <bndbox>) with their place, so that writing
// puts them back where they were: read -> write -> read gives an equal Annotation. Comments, the
// XML declaration and processing instructions are not kept.
//
// Bad input throws vmrd::ParseError with `path:line:col: what is wrong`; the position is that of
// the '<' of the element at fault (for a missing child, its parent), or pugixml's for XML that is
// not well formed.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "vmrd/types.hpp"

namespace vmrd {

// Parses annotation XML held in memory; `path` is only used in error messages.
Annotation parse_annotation(std::string_view xml, const std::string& path);

// Reads and parses one annotation file.
Annotation read_annotation(const std::filesystem::path& path);

// The XML text of an annotation: tab-indented like VMRD's own files, integral coordinates
// written as integers, other numbers in the shortest form that reads back exactly.
std::string format_annotation(const Annotation& annotation);

// Writes an annotation atomically (see write_file_atomic).
void write_annotation(const std::filesystem::path& path, const Annotation& annotation,
                      bool durable = true);

}  // namespace vmrd

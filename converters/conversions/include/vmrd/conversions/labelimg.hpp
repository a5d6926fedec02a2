// LabelImg's PASCAL VOC XML, both ways (docs/conversions.md).
//
// LabelImg writes one file per image: <annotation> with <folder>, <filename>, <path>,
// <source><database>, <size>, <segmented> and <object>s of <name>, <pose>, <truncated>,
// <difficult>, <bndbox> (1-based inclusive pixels, like VMRD). It has no <index>, <father> or
// <children>.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "vmrd/conversions/conversion.hpp"
#include "vmrd/types.hpp"

namespace vmrd {

// One LabelImg file: the objects get indices 1..n in file order and no relations (any
// <index>/<father>/<children> the file has are ignored, and counted in report.dropped). Elements
// VMRD does not know (<path>, <source>, <segmented>) are kept as Annotation::extra. Bad input
// throws vmrd::ParseError with path:line:col.
Annotation parse_labelimg(std::string_view xml, const std::string& path, ConversionReport& report);

// Every *.xml file of `folder` (sorted by name; the id is the file's stem), as a Dataset with one
// split "all". Dataset::root is empty.
Dataset read_labelimg_folder(const std::filesystem::path& folder, ConversionReport& report);

// The VOC XML of one annotation without the relation fields (no <index>, <father>,
// <children>); everything else as vmrd::format_annotation writes it, unknown elements included.
std::string format_labelimg(const Annotation& annotation);

// Writes OUT/<id>.xml for every annotation (atomically) and copies the images found in
// ROOT/JPEGImages to OUT/<filename> (LabelImg keeps them side by side). Refuses a non-empty `out`
// without `force`. Reports the relations, non-1..n indices and grasps not carried.
void write_labelimg_folder(const Dataset& dataset, const std::filesystem::path& out, bool force,
                           ConversionReport& report);

}  // namespace vmrd

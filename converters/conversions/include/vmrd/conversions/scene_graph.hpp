// Scene graphs in Visual Genome's style, export only (docs/conversions.md).
//
// One JSON array, one entry per image:
//   {"image_id", "vmrd_id", "file_name", "width", "height",
//    "objects": [{"object_id", "names": [class], "x", "y", "w", "h", "vmrd_index"}],
//    "relationships": [{"relationship_id", "predicate": "on", "subject_id", "object_id"}]}
// Boxes as COCO's (x, y: the 0-based top-left corner; w, h in pixels: x = xmin - 1,
// w = xmax - xmin + 1). Each relation reads "subject on object": the subject is the child (the
// object on top) and the object its parent (the support), the opposite of COCO's "parent"
// predicate. Object and relationship ids are unique over the file, from 1.
#pragma once

#include <filesystem>
#include <string>

#include "vmrd/conversions/conversion.hpp"
#include "vmrd/types.hpp"

namespace vmrd {

// The scene graphs of a dataset's annotations (its ids in order). Reports what is not carried:
// grasps, unknown XML elements, the pose/truncated/difficult flags, relations naming an index no
// object has.
std::string format_scene_graphs(const Dataset& dataset, ConversionReport& report);
void write_scene_graphs(const Dataset& dataset, const std::filesystem::path& path,
                        ConversionReport& report);  // atomic

}  // namespace vmrd

// What the JSON converters (COCO, Label Studio) carry of VMRD beyond their formats: an image's
// grasps (per object, its rectangles as [x1, y1, ..., x4, y4] in the grasp file's coordinates
// and order), the annotation's vmrd_folder / vmrd_filename / vmrd_attributes fields, and the
// report of what neither can hold.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_reader.hpp"
#include "vmrd/conversions/conversion.hpp"
#include "vmrd/types.hpp"

namespace vmrd {

// The grasps of one image, object by object, and each grasp's line in the grasp file.
struct ImageGrasps {
  std::optional<std::vector<nlohmann::json>> grasps;  // none: the image has no grasp file
  std::vector<nlohmann::json> lines;
  bool in_order = true;
};

// The grasps of each object of `ann` (the first object with the grasp's index, as for
// relations) from ROOT/Grasps/<id> of `ds`; none when the dataset has no root or the image no
// grasp file. Where the file does not list the grasps object by object in the objects' order,
// `lines` keeps each grasp's place in the file (1-based), so that the file comes back in its
// order. Grasps naming an index no object has are counted in `dangling_grasps`. A bad grasp file
// is a ParseError with its line and column.
ImageGrasps image_grasps(const Dataset& ds, const std::string& id, const Annotation& ann,
                         std::size_t& dangling_grasps);

// The annotation's optional fields as the writers put them on `obj` (`prefix` names obj in the
// errors: "" or "data."): vmrd_folder and vmrd_filename (present: has_folder, has_filename) and
// vmrd_attributes, [[name, value], ...] strings. Refuses other shapes naming `at`.
void read_kept_fields(const nlohmann::json& obj, const std::string& prefix, const std::string& at,
                      const JsonReader& r, Annotation& ann);

// Into report.dropped: grasps and relations naming an <index> no object has, and the unknown XML
// elements of `ds`, which no JSON converter holds.
void report_kept_losses(const Dataset& ds, std::size_t dangling, std::size_t dangling_grasps,
                        ConversionReport& report);

}  // namespace vmrd

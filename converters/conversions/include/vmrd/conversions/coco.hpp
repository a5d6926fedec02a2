// COCO detection JSON, both ways, with VMRD's manipulation relations kept (docs/conversions.md).
//
// Boxes: VMRD's are 1-based inclusive pixels (xmin..xmax); COCO's `bbox` is [x, y, width,
// height] with (x, y) the top-left corner of the top-left pixel in 0-based continuous
// coordinates. So x = xmin - 1, y = ymin - 1, width = xmax - xmin + 1, height = ymax - ymin + 1,
// and back xmin = x + 1, xmax = x + width: a 1-pixel box [5,5,5,5] is [4,4,1,1], a box covering a
// 640x480 image [1,1,640,480] is [0,0,640,480]. Exact for integers and for the decimals whose
// arithmetic is exact in binary (halves, quarters...); where it is not, the VMRD box rides along
// on the annotation as `vmrd_box` so that a round trip gives the same bits.
//
// Relations: a top-level `relationships` array, one entry per (parent, child) pair,
// {"image_id", "subject_id", "object_id", "predicate": "parent"}: the subject is the parent of
// the object, i.e. the object (an annotation id) rests on the subject. Each annotation keeps its
// VMRD node index (`vmrd_index`) and its own <father>/<children> lists (`vmrd_parents`,
// `vmrd_children`, which fix their order when they agree with `relationships`).
//
// Segmentation: the box as a polygon, [[x, y, x + w, y, x + w, y + h, x, y + h]] of the bbox
// (pycocotools' annToMask makes the box's pixels of it); `area` is w * h, the polygon's area.
//
// Grasps: each annotation of an image that has a grasp file carries its object's grasps as
// `vmrd_grasps`, [[x1, y1, x2, y2, x3, y3, x4, y4], ...] in the grasp file's own (plain image)
// coordinates and order; the reader gives them back with the object's index (DatasetFiles).
//
// Images: `file_name` is the image's path relative to the JSON file's folder (write_coco), so
// the file can be written anywhere and read back with its images.
//
// vmrd -> coco -> vmrd gives an equal Dataset (Dataset::root aside) and the same grasp files,
// except for what COCO cannot hold, which format_coco reports: unknown XML elements, relations
// and grasps naming indices no object has.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "vmrd/conversions/conversion.hpp"
#include "vmrd/types.hpp"

namespace vmrd {

// The COCO JSON of a dataset (its ids in order), with the grasps of ROOT/Grasps (a bad grasp
// file is a ParseError with its line and column). `json_folder`: the folder the JSON goes to;
// with it and a Dataset::root, `file_name` is ROOT/JPEGImages/<id>.jpg relative to that folder
// ("../ds/JPEGImages/00001.jpg"), else the annotation's <filename> (else <id>.jpg). Reports what
// COCO cannot hold (unknown XML elements, relations and grasps naming indices no object has) in
// report.dropped, and categories added for classes not in the class list in report.notes.
std::string format_coco(const Dataset& dataset, ConversionReport& report,
                        const std::filesystem::path& json_folder = {});
// Atomic; `file_name` relative to path's folder.
void write_coco(const Dataset& dataset, const std::filesystem::path& path,
                ConversionReport& report);

// Reads COCO JSON as written by format_coco or by other tools (pycocotools, labelme2coco, CVAT):
// images become annotations (id: `vmrd_id`, else the stem of `file_name`, else the image id),
// categories the class list in id order, annotations the objects of their image in file order
// (index `vmrd_index`, else 1..n), relationships with predicate "parent" the relations. Splits
// come from `vmrd_splits`, else one split "all" of every image. Throws vmrd::ParseError naming
// `source` with line:column for JSON syntax errors and the entry for the others
// (`annotations[17]: "bbox" must be four numbers`). A segmentation (polygons or RLE) is accepted
// and ignored: the box is the bbox. One that adds nothing to the box (none, or the bbox's
// rectangle) is passed over in silence; others, and relationships with other predicates, are
// reported in report.dropped. Dataset::root is empty. With `files`: each image's `file_name` as
// written (files->images) and the grasps of its annotations' `vmrd_grasps` (files->grasps, set
// for an image where any annotation has the field), parallel to the ids.
Dataset parse_coco(std::string_view text, const std::string& source, ConversionReport& report,
                   DatasetFiles* files = nullptr);
// The same from a file; a relative `file_name` is taken relative to the file's folder.
Dataset read_coco(const std::filesystem::path& path, ConversionReport& report,
                  DatasetFiles* files = nullptr);

}  // namespace vmrd

// Label Studio JSON tasks, both ways, with VMRD's manipulation relations kept
// (docs/conversions.md, "Label Studio").
//
// One JSON array, a task per image: {"id": N, "data": {"image": PATH, "vmrd_id", ...},
// "annotations": [{"result": [...]}]}. Each object is a `rectanglelabels` result (a region) whose
// `value` is the box in percent of the image size; each relation is a `relation` result
// {"from_id": CHILD, "to_id": PARENT, "direction": "right", "labels": ["rests on"]}: the region
// `from_id` rests on the region `to_id`, so a robot picks it first.
//
// Boxes: VMRD's are 1-based inclusive pixels (docs/conversions.md, "Box coordinates"); Label
// Studio's x, y are the top-left corner of the top-left pixel and width, height count pixels, all
// in percent of the image's width W and height H:
//   x = 100 (xmin - 1) / W      width  = 100 (xmax - xmin + 1) / W
//   xmin = x W / 100 + 1        xmax   = (x + width) W / 100
// (y, height likewise with H), a pixel edge within 1e-6 of a whole number being that number. So
// the 1-pixel box [5, 5, 5, 5] of a 640x480 image is x 0.625, y 0.8333333333333334, width
// 0.15625, height 0.20833333333333334. Where that does not give the box back bit for bit, its
// exact copy rides along in the task's data (`vmrd_objects[k].box`); the reader takes each edge
// of the copy only where it converts to the result's percents (to 1e-6 relative), so that a box
// moved or resized in Label Studio wins over its stale copy.
//
// Label Studio keeps a task's `data` as imported and rewrites the results of an annotation that
// is saved, keeping the region ids: what VMRD holds beyond boxes and relations rides in `data`,
// by region id. `data.vmrd_objects`: per object {"region", "index", "difficult", "truncated",
// "pose", "parents", "children"} and, where needed, "name" (as written, when it is not the
// label), "box" (the exact box), "grasps" and "grasp_lines" (as COCO's vmrd_grasps). Also
// `vmrd_size` [width, height, depth], `vmrd_folder`, `vmrd_filename`, `vmrd_attributes`, and on
// the first task `vmrd_dataset` {"classes", "class_file", "splits"}.
//
// The labeling config that goes with the tasks (format_labelstudio_config): an Image "image", a
// RectangleLabels "label" with one Label per class, and one Relation "rests on".
//
// vmrd -> labelstudio -> vmrd gives an equal Dataset (Dataset::root aside) and the same grasp
// files, except for what Label Studio cannot hold, which format_labelstudio reports: unknown XML
// elements, relations and grasps naming indices no object has, bytes that are not UTF-8.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "vmrd/conversions/conversion.hpp"
#include "vmrd/types.hpp"

namespace vmrd {

// The tasks JSON of a dataset (its ids in order), with the grasps of ROOT/Grasps (a bad grasp
// file is a ParseError with its line and column). `json_folder`: the folder the JSON goes to;
// with it and a Dataset::root, `data.image` is ROOT/JPEGImages/<id>.jpg relative to that folder
// ("../ds/JPEGImages/00001.jpg"), else the annotation's <filename> (else <id>.jpg). The size the
// percents are of is the annotation's <size>, else (none, or zero) the picture's. Reports what
// Label Studio cannot hold (unknown XML elements, relations and grasps naming indices no object
// has, names with bytes that are not UTF-8, written as U+FFFD) in report.dropped, and labels
// added for classes not in the class list in report.notes. Throws std::runtime_error for an
// image with objects whose size is known neither from its <size> nor from its picture.
std::string format_labelstudio(const Dataset& dataset, ConversionReport& report,
                               const std::filesystem::path& json_folder = {});

// The labeling config for the tasks of format_labelstudio (the same labels):
//   <View>
//     <Image name="image" value="$image"/>
//     <RectangleLabels name="label" toName="image">
//       <Label value="box"/>
//       ...
//     </RectangleLabels>
//     <Relations>
//       <Relation value="rests on"/>
//     </Relations>
//   </View>
std::string format_labelstudio_config(const Dataset& dataset);

// Where write_labelstudio puts the labeling config of `tasks_path`: beside it, its stem and
// ".labeling.xml" (tasks.json -> tasks.labeling.xml).
std::filesystem::path labelstudio_config_path(const std::filesystem::path& tasks_path);

// Writes the tasks to `path` and the labeling config to labelstudio_config_path(path), each
// atomically; `data.image` relative to path's folder.
void write_labelstudio(const Dataset& dataset, const std::filesystem::path& path,
                       ConversionReport& report);

// Reads Label Studio JSON tasks as format_labelstudio writes them or as Label Studio exports them
// ("JSON" export). Per task, the annotation read is the latest (`updated_at`, else `created_at`,
// else the last listed) that is not cancelled (`was_cancelled`), of "annotations" (else the
// "completions" of old exports); "predictions" are not labels. `rectanglelabels` results are the
// objects (image size: their `original_width` and `original_height`; rotated boxes become the box
// around them), `relation` results the relations: `from_id` rests on `to_id` ("direction"
// "right"; "left" the other way round; "bi" dropped), those without labels or labelled "rests
// on" (others dropped). The image id is `data.vmrd_id`, else the stem of the image's file name
// (of a URL: /data/local-files/?d=dir/00001.jpg, or /data/upload/3/1a2b3c4d-00001.jpg less the
// prefix Label Studio adds to uploads), else the task's id. What `data` carries (vmrd_objects,
// by region id) gives the rest back; objects come in its order, then new regions in result order
// (new indices after the largest). Without `vmrd_dataset`: the class list is VMRD's 31 classes
// and the labels met, one split "all" of every image. Throws vmrd::ParseError naming `source`
// with line:column for JSON syntax errors and the entry for the others
// (`tasks[3].annotations[0].result[2]: "value" has no "x"`). What VMRD cannot hold is reported
// in report.dropped. Dataset::root is empty. With `files`: each image's path (files->images: a
// plain path as written, a local-files URL's path; others empty) and the grasps of vmrd_objects
// (files->grasps), parallel to the ids.
Dataset parse_labelstudio(std::string_view text, const std::string& source,
                          ConversionReport& report, DatasetFiles* files = nullptr);
// The same from a file; a relative image path is taken relative to the file's folder.
Dataset read_labelstudio(const std::filesystem::path& path, ConversionReport& report,
                         DatasetFiles* files = nullptr);

}  // namespace vmrd

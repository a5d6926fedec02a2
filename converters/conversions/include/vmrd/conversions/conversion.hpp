// What the converters share: the report of a conversion (what was written, and what the target
// format could not hold), the relation pairs of an annotation as the exporters write them, and
// the writer of a VMRD dataset folder that every import ends with.
//
// docs/conversions.md describes each format's mapping and what it drops.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vmrd/types.hpp"

namespace vmrd {

// Lines to print after a conversion. `dropped`: what the target cannot hold, with counts
// ("120 grasps (COCO has no grasp rectangles)"); the command prints each as "dropped: LINE".
// `notes`: anything else worth saying (what was added, renumbered or copied).
struct ConversionReport {
  std::vector<std::string> dropped;
  std::vector<std::string> notes;
};

// The manipulation relations of an annotation as (parent, child) pairs of positions in
// `objects`: the child rests on the parent. A pair listed on either side (the parent's
// <children> or the child's <father>) is given once, in the order of the parents' <children>
// lists first, then of the <father> lists for pairs written on that side only. An index that no
// object has is left out and counted in `dangling` (when given); where two objects share an
// index, the first one in the file stands for it.
std::vector<std::pair<std::size_t, std::size_t>> relation_pairs(const Annotation& annotation,
                                                                std::size_t* dangling = nullptr);

// "1 relation", "3 relations": a count as the reports print it.
std::string count_of(std::size_t n, const char* one, const char* many);

// Unknown XML elements (Annotation::extra and Object::extra) of a dataset, with the comments,
// processing instructions and text kept there: how many, and their distinct names as
// "<a>, <b>, comments" (sorted). Empty when there are none.
std::string describe_extras(const Dataset& dataset, std::size_t* count = nullptr);

// The number of grasp rectangles in ROOT/Grasps/<id>.txt for the dataset's ids (non-blank lines;
// 0 when the dataset has no root or no Grasps folder).
std::size_t count_grasps(const Dataset& dataset);

// What a VMRD folder holds beside a Dataset, per image (parallel to Dataset::ids), as an
// import found it (read_coco fills it from "file_name" and "vmrd_grasps"; REGRAD gives each
// view's rgb.jpg).
struct DatasetFiles {
  // The picture of each image: copied as JPEGImages/<id>.jpg, the one name the toolkit reads,
  // whatever its own name (a PNG keeps its bytes: images are read by their content). An empty
  // path, or one that is not a file, leaves the image to the search in
  // VmrdWriteOptions::images_from. Shorter than the ids: the rest are empty.
  std::vector<std::filesystem::path> images;
  // Grasps/<id>.txt of each image (write_grasps); std::nullopt: none. Shorter: the rest none.
  std::vector<std::optional<std::vector<Grasp>>> grasps;
};

struct VmrdWriteOptions {
  bool force = false;  // write into a non-empty `out` (files of the same name are replaced)
  // A folder searched for each image without one in `files`: the annotation's <filename>, then
  // <id>.jpg, in that folder, then in its JPEGImages/ and images/ subfolders. Empty: none.
  std::filesystem::path images_from;
  const DatasetFiles* files = nullptr;
  // Asked before each image: true stops the write (vmrd::Cancelled, vmrd/staged_folder.hpp);
  // an exception it throws fails it. Either way `out` is left as it was.
  std::function<bool()> cancelled;
};

struct VmrdWriteResult {
  std::size_t images = 0;       // pictures copied
  std::size_t grasp_files = 0;  // Grasps/<id>.txt written
};

// Writes `dataset` as a VMRD folder: Annotations/<id>.xml (write_annotation), ImageSets/Main/
// <split>.txt for every split in Dataset::splits, classes.txt when Dataset::has_class_file, the
// images and grasp files of options.files and the images found under options.images_from.
// Refuses a non-empty `out` without force, and an `out` that is Dataset::root or inside it
// (check_output_folder). Whole or nothing: everything is written into a temporary folder beside
// `out` (`.OUT.convert-tmp.XXXXXX`) and moved into place at the end (StagedFolder); a failure
// or a cancel leaves `out` as it was. With `report`: notes how many images were copied (when
// there was a folder to search), and a temporary of an earlier run removed or left.
VmrdWriteResult write_vmrd_dataset(const Dataset& dataset, const std::filesystem::path& out,
                                   const VmrdWriteOptions& options,
                                   ConversionReport* report = nullptr);
// The same with options {force, images_from}.
void write_vmrd_dataset(const Dataset& dataset, const std::filesystem::path& out, bool force,
                        const std::filesystem::path& images_from,
                        ConversionReport* report = nullptr);

}  // namespace vmrd

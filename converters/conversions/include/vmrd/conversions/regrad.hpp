// Import of REGRAD (Zhang et al., "REGRAD: A Large-Scale Relational Grasp Dataset for Safe and
// Object-Specific Robotic Grasping in Clutter") into VMRD. See docs/conversions.md, "REGRAD".
//
// REGRAD's layout (poisonwine/REGRAD, README.md):
//
//   INPUT/<scene>/mrt.json            {"<model_name>-<k>": ["<model_name>-<k>", ...], ...}
//   INPUT/<scene>/<view>/info.json    [{"model_name", "obj_id", "bbox", "6D_pose", ...}, ...]
//   INPUT/<scene>/<view>/rgb.jpg      also depth.png, segment.jpg, camera_info.json, ...
//
// Contract:
// - Direction. The list under a key of mrt.json names the objects that key *rests on*: REGRAD's
//   generator puts j in i's list when removing j makes i move (Relation_generation/
//   relation_generate.py, gen_mrt), and the VMRN authors' loader reads it as "value is the
//   parent node list ... k is the child of p". So the list is the key's VMRD <father>
//   (Object::parents), and the key is a <children> entry of each object listed
//   (kRegradListNamesSupports; flip it to read the other way).
// - Node index: k, the number after the last '-' of the mrt.json name, which info.json gives as
//   obj_id = 10 k + 1 (read as obj_id / 10, as the VMRN loader does).
// - Boxes: REGRAD's "bbox" is [x_min, y_min, x_max, y_max], the 0-based first and last pixel
//   columns and rows of the object's segmentation (inclusive). VMRD is 1-based inclusive, so
//   every coordinate gets +1. "bbox": null means the object is not visible in the view: it is
//   left out of that view's annotation, and its relations there are dropped (and counted).
// - Class: "model_name" (ShapeNet's name, e.g. "mug"), kept as written.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vmrd/conversions/conversion.hpp"
#include "vmrd/types.hpp"

namespace vmrd {

// True: the list under an mrt.json key names the key's supports (VMRD <father>), the reading
// the REGRAD code supports. False would read it as the objects resting on the key.
inline constexpr bool kRegradListNamesSupports = true;

// One REGRAD view, with what VMRD cannot hold counted rather than kept.
struct RegradView {
  Annotation annotation;             // objects in info.json order, relations on both sides
  std::size_t hidden_objects = 0;    // objects of the scene (mrt.json) not visible in the view
  std::size_t hidden_relations = 0;  // relations of mrt.json with an end not visible in the view
  std::size_t poses = 0;             // "6D_pose" values that are not null
  std::size_t segmentations = 0;     // "segmentation" pixel lists that are not null
  std::size_t min_area_rects = 0;    // "MinAreaRect"/"minAreaRect" values that are not null
  bool operator==(const RegradView&) const = default;
};

// Parses one view: its info.json and its scene's mrt.json. `info_source` and `mrt_source` name
// the files in messages. Throws ParseError: JSON syntax at `file:line:col`, and entries that do
// not fit at `file: entry: why` (e.g. `scene_3/mrt.json: "mug-7": parent "box-12" is not an
// object of the scene`).
RegradView parse_regrad_view(std::string_view info_json, std::string_view mrt_json,
                             const std::string& info_source, const std::string& mrt_source);

// Reads a REGRAD folder: every <scene>/<view>/info.json below `input` whose scene has an
// mrt.json. One annotation per view, id "<scene>_<view>", ids sorted; classes = the model names
// met, sorted (has_class_file = true); splits["all"] = every id; root = input. What VMRD cannot
// hold is counted in report.dropped; where images were looked for goes to report.notes. With
// `images`, it receives each view's <scene>/<view>/rgb.jpg, parallel to the ids (an empty path
// for a view without one), for the caller to copy as JPEGImages/<id>.jpg.
Dataset import_regrad(const std::filesystem::path& input, ConversionReport& report,
                      std::vector<std::filesystem::path>* images = nullptr);

}  // namespace vmrd

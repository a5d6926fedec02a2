// Object models for synthetic scenes, described in URDF (docs/synthetic-data.md).
//
// A model is a set of primitive parts (boxes, cylinders, spheres) of the links of one URDF
// robot, joined by fixed joints, in the object's own frame. Units are metres and kilograms.
// The object frame is normalised when a model is loaded: the object rests on the plane z = 0 in
// its natural pose (bounds.min().z() == 0) and its bounds are centred on x = y = 0.
#pragma once

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vmrd {

enum class Shape { box, cylinder, sphere };

struct Part {
  std::string link;  // the URDF link the part comes from
  Shape shape = Shape::box;
  // box: the full extents along x, y, z; cylinder: (radius, radius, length), axis along z;
  // sphere: (radius, radius, radius).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // part frame -> object frame
  Eigen::Vector3d color{0.5, 0.5, 0.5};                    // the link material's RGB, in [0, 1]
  // A part a gripper closes on: the parts of links whose name starts with "grasp"; when no link
  // of the model has such a name, every part.
  bool graspable = false;
};

struct ObjectModel {
  std::string class_name;  // a VMRD class: the `name` of the URDF <robot>
  std::string source;      // where it was read: a file path, or "builtin:<file name>"
  // The root link's visuals first, then the other links depth first (children in joint-name
  // order), each link's visuals in file order.
  std::vector<Part> parts;
  double mass = 0;                                // sum of the links' <inertial> masses
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // centre of mass, object frame
  Eigen::AlignedBox3d bounds;                     // tight bounds of the parts, object frame
};

// Parses one model. `text` is URDF; `source` names it in errors. Throws vmrd::ParseError naming
// the source (and, where it can, the link) for anything that is not a usable model: not URDF,
// no links, a joint that is not fixed, a visual that is not a box, cylinder or sphere, a
// non-positive size or mass, a robot name that is not a VMRD class of `classes`.
ObjectModel parse_object_model(std::string_view text, const std::string& source,
                               const std::vector<std::string>& classes);
ObjectModel load_object_model(const std::filesystem::path& path,
                              const std::vector<std::string>& classes);

// The models compiled into the library: at least one per VMRD class.
const std::vector<ObjectModel>& builtin_object_models();

// The builtin models of the classes in `classes` (file-name order), with the *.urdf files of
// `dir` (when not empty; file-name order) after them; a model of `dir` replaces the builtin ones
// of its class. A model's class must be in `classes`; class_name takes the list's spelling.
// Errors name the file.
std::vector<ObjectModel> load_object_library(const std::filesystem::path& dir,
                                             const std::vector<std::string>& classes);

}  // namespace vmrd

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

// The volume of a part (m^3): a box's extents multiplied, a cylinder's pi r^2 length, a sphere's
// 4/3 pi r^3.
double part_volume(const Part& part);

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

// The tight bounds of a part in the object frame.
Eigen::AlignedBox3d part_bounds(const Part& part);

// Recomputes `model.bounds` from its parts and moves the object frame (parts, centre of mass and
// bounds) so that the model rests on z = 0 with its bounds centred on x = y = 0.
void normalise_frame(ObjectModel& model);

// Parses one model. `text` is URDF; `source` names it in errors. Throws vmrd::ParseError naming
// the source (and, where it can, the link) for anything that is not a usable model: not URDF,
// no links, a joint that is not fixed, a visual that is not a box, cylinder or sphere, a
// non-positive size or mass, a robot name that is not a VMRD class of `classes`.
ObjectModel parse_object_model(std::string_view text, const std::string& source,
                               const std::vector<std::string>& classes);
ObjectModel load_object_model(const std::filesystem::path& path,
                              const std::vector<std::string>& classes);

// The models compiled into the library (converters/scene/objects/*.urdf, file-name order): at
// least three designs per VMRD class, two for "apple".
const std::vector<ObjectModel>& builtin_object_models();

// What the models of a folder do to the builtin ones (`vmrd synth --objects-mode`).
enum class ObjectsMode {
  add,      // the folder's models are used beside the builtin ones of their class
  replace,  // a model of the folder replaces the builtin ones of its class
};

// The builtin models of the classes in `classes` (file-name order), with the *.urdf files of
// `dir` (when not empty; file-name order) after them, beside the builtin models of their class
// or, with ObjectsMode::replace, instead of them. A model whose class is in `classes` takes the
// list's spelling; one whose class is not (a robot name that is not blank and has no control
// character) is of a new class, spelt as the first file of that class (class_key) spells it.
// Errors name the file.
std::vector<ObjectModel> load_object_library(const std::filesystem::path& dir,
                                             const std::vector<std::string>& classes,
                                             ObjectsMode mode = ObjectsMode::add);

// The class list of a library: `classes`, then the classes of `models` that are not in it, in
// the order the models first name them (for load_object_library's result: the new classes in
// file-name order).
std::vector<std::string> library_classes(const std::vector<std::string>& classes,
                                         const std::vector<ObjectModel>& models);

}  // namespace vmrd

// Object models from URDF. urdfdom reads the file; pugixml then looks at the same text for what
// urdfdom drops without failing (a <visual> or <inertial> it could not read loses the link's
// visuals, a bad rgba becomes black, two materials of one name share the first one's colour), so
// that a user's file is used as written or rejected with a message, never half read.
#include "vmrd/scene/object_model.hpp"

#include <urdf_parser/urdf_parser.h>
#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <system_error>
#include <utility>

#include "builtin_objects.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw ParseError(source, 0, 0, what);
}

std::string link_prefix(std::string_view link) {
  return "link " + in_quotes(link) + ": ";
}

bool starts_with_grasp(std::string_view name) {
  return name.substr(0, 5) == "grasp";
}

// ---- What urdfdom drops silently, checked on the XML ---------------------------------------

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// One number as urdfdom reads it (an istream in the classic locale that must reach the end):
// leading white space and one '+' are allowed, trailing characters are not, nor inf or nan.
std::optional<double> parse_number(std::string_view word) {
  while (!word.empty() && is_space(word.front())) word.remove_prefix(1);
  if (word.size() > 1 && word[0] == '+' && word[1] != '+' && word[1] != '-') word.remove_prefix(1);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty() || ec != std::errc() || ptr != word.data() + word.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// A list of numbers separated by spaces, as urdfdom reads vectors and colours; nullopt when a
// piece is not a number.
std::optional<std::vector<double>> parse_numbers(std::string_view text) {
  std::vector<double> out;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find(' '), text.size());
    if (end > 0) {
      const std::optional<double> value = parse_number(text.substr(0, end));
      if (!value) return std::nullopt;
      out.push_back(*value);
    }
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  return out;
}

bool is_number_list(const pugi::xml_attribute& attribute, std::size_t count) {
  const auto numbers = parse_numbers(attribute.value());
  return numbers && numbers->size() == count;
}

bool is_number(const pugi::xml_attribute& attribute) {
  return attribute && parse_number(attribute.value()).has_value();
}

// Colours: urdfdom turns an rgba it cannot read into black or into "material undefined", and
// gives every use of a material name the colour of the first definition it meets.
void check_materials(const pugi::xml_node& robot, const std::string& source) {
  std::map<std::string, std::vector<double>> colours;
  auto check = [&](const pugi::xml_node& material) {
    const std::string name = material.attribute("name").value();
    const pugi::xml_node colour = material.child("color");
    if (!colour) {
      if (material.child("texture")) {
        fail(source,
             "material " + in_quotes(name) + ": a texture is not supported: use <color rgba>");
      }
      return;  // a reference to a material defined elsewhere
    }
    const std::string rgba = colour.attribute("rgba").value();
    const auto numbers = parse_numbers(rgba);
    if (!numbers || numbers->size() != 4 ||
        std::any_of(numbers->begin(), numbers->end(), [](double v) { return v < 0 || v > 1; })) {
      fail(source, "material " + in_quotes(name) + ": rgba " + in_quotes(rgba) +
                       " is not four numbers in [0, 1]");
    }
    const auto [it, inserted] = colours.emplace(name, *numbers);
    if (!inserted && it->second != *numbers) {
      fail(source, "material " + in_quotes(name) + " is defined twice with different colours");
    }
  };
  for (const pugi::xml_node& material : robot.children("material")) check(material);
  for (const pugi::xml_node& link : robot.children("link")) {
    for (const pugi::xml_node& visual : link.children("visual")) {
      if (const pugi::xml_node material = visual.child("material")) check(material);
    }
  }
}

void check_origin(const pugi::xml_node& element, const std::string& source,
                  const std::string& prefix, const char* what) {
  const pugi::xml_node origin = element.child("origin");
  if (!origin) return;
  for (const char* name : {"xyz", "rpy"}) {
    const pugi::xml_attribute attribute = origin.attribute(name);
    if (attribute && !is_number_list(attribute, 3)) {
      fail(source, prefix + what + " origin " + name + " " + in_quotes(attribute.value()) +
                       " is not three numbers");
    }
  }
}

// An <inertial> urdfdom cannot read makes it drop the link's visuals; say what is wrong instead.
void check_inertial(const pugi::xml_node& link, const std::string& source) {
  const pugi::xml_node inertial = link.child("inertial");
  if (!inertial) return;
  const std::string prefix = link_prefix(link.attribute("name").value());
  check_origin(inertial, source, prefix, "the inertial");
  const pugi::xml_node mass = inertial.child("mass");
  const pugi::xml_node inertia = inertial.child("inertia");
  if (!mass || !mass.attribute("value") || !inertia) {
    fail(source, prefix + "<inertial> needs <mass value> and <inertia ixx ixy ixz iyy iyz izz>");
  }
  if (!is_number(mass.attribute("value"))) {
    fail(source,
         prefix + "mass " + in_quotes(mass.attribute("value").value()) + " is not a number");
  }
  for (const char* name : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
    if (!is_number(inertia.attribute(name))) {
      fail(source, prefix + "<inertia> " + name + " " + in_quotes(inertia.attribute(name).value()) +
                       " is not a number");
    }
  }
}

// Why urdfdom dropped a <visual> of `link` (it reads each one whole or not at all).
[[noreturn]] void explain_dropped_visual(const pugi::xml_node& link, const std::string& source) {
  const std::string prefix = link_prefix(link.attribute("name").value());
  for (const pugi::xml_node& visual : link.children("visual")) {
    check_origin(visual, source, prefix, "a visual");
    const pugi::xml_node shape = visual.child("geometry").first_child();
    if (!shape || shape.type() != pugi::node_element) {
      fail(source, prefix + "a <visual> has no <geometry> shape: use box, cylinder or sphere");
    }
    const std::string kind = shape.name();
    if (kind == "mesh")
      fail(source, prefix + "a mesh is not supported: use box, cylinder or sphere");
    if (kind == "box") {
      if (!is_number_list(shape.attribute("size"), 3)) {
        fail(source, prefix + "a box size must be three numbers");
      }
    } else if (kind == "cylinder") {
      if (!is_number(shape.attribute("radius")) || !is_number(shape.attribute("length"))) {
        fail(source, prefix + "a cylinder needs a number radius and a number length");
      }
    } else if (kind == "sphere") {
      if (!is_number(shape.attribute("radius"))) {
        fail(source, prefix + "a sphere needs a number radius");
      }
    } else {
      fail(source, prefix + "a " + kind + " is not supported: use box, cylinder or sphere");
    }
  }
  fail(source, prefix + "urdfdom could not read one of its <visual> elements");
}

void check_xml(std::string_view text, const std::string& source,
               const urdf::ModelInterface& model) {
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_buffer(text.data(), text.size());
  if (!parsed) fail(source, std::string("not well-formed XML: ") + parsed.description());
  const pugi::xml_node robot = document.child("robot");
  if (!robot) fail(source, "not a URDF robot (no <robot> element)");
  check_materials(robot, source);
  for (const pugi::xml_node& link : robot.children("link")) {
    check_inertial(link, source);
    const urdf::LinkConstSharedPtr read = model.getLink(link.attribute("name").value());
    const auto visuals = static_cast<std::size_t>(
        std::distance(link.children("visual").begin(), link.children("visual").end()));
    if (!read || read->visual_array.size() != visuals) explain_dropped_visual(link, source);
  }
}

// ---- The model ------------------------------------------------------------------------------

const char* joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "of an unknown type";
  }
}

bool is_finite(const urdf::Pose& pose) {
  const urdf::Vector3& p = pose.position;
  const urdf::Rotation& r = pose.rotation;
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(r.x) &&
         std::isfinite(r.y) && std::isfinite(r.z) && std::isfinite(r.w);
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  if (q.norm() == 0) q = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

void check_size(double value, const std::string& source, const std::string& prefix,
                const std::string& what) {
  if (!(value > 0)) fail(source, prefix + what + " must be positive");
  if (!std::isfinite(value)) fail(source, prefix + what + " must be finite");
}

Part make_part(const urdf::Link& link, const urdf::Visual& visual, const Eigen::Isometry3d& pose,
               const std::string& source) {
  const std::string prefix = link_prefix(link.name);
  if (!visual.geometry) {
    fail(source, prefix + "a <visual> has no <geometry> shape: use box, cylinder or sphere");
  }
  if (!is_finite(visual.origin)) fail(source, prefix + "a visual origin is not finite");
  Part part;
  part.link = link.name;
  part.pose = pose * to_isometry(visual.origin);
  switch (visual.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*visual.geometry);
      for (double v : {box.dim.x, box.dim.y, box.dim.z})
        check_size(v, source, prefix, "a box size");
      part.shape = Shape::box;
      part.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*visual.geometry);
      check_size(cylinder.radius, source, prefix, "a cylinder radius");
      check_size(cylinder.length, source, prefix, "a cylinder length");
      part.shape = Shape::cylinder;
      part.size = Eigen::Vector3d(cylinder.radius, cylinder.radius, cylinder.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*visual.geometry);
      check_size(sphere.radius, source, prefix, "a sphere radius");
      part.shape = Shape::sphere;
      part.size = Eigen::Vector3d::Constant(sphere.radius);
      break;
    }
    case urdf::Geometry::MESH:
      fail(source, prefix + "a mesh is not supported: use box, cylinder or sphere");
    default:
      fail(source, prefix + "a geometry of an unknown type is not supported");
  }
  if (visual.material) {
    const urdf::Color& c = visual.material->color;
    part.color = Eigen::Vector3d(c.r, c.g, c.b);
  } else if (!visual.material_name.empty()) {
    fail(source, prefix + "material " + in_quotes(visual.material_name) + " is not defined");
  }
  return part;
}

// The links from the root, each before its children (children in urdfdom's order: by joint
// name), with its pose in the URDF root frame.
std::vector<std::pair<urdf::LinkConstSharedPtr, Eigen::Isometry3d>> link_poses(
    const urdf::ModelInterface& model, const std::string& source) {
  // urdfdom lets a link be the child of two joints, and lets links that form a cycle hang apart
  // from the root; neither is a tree of parts.
  std::map<std::string, std::string> parent_joint;
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, inserted] = parent_joint.emplace(joint->child_link_name, name);
    if (!inserted) {
      fail(source, link_prefix(joint->child_link_name) + "it is the child of two joints (" +
                       in_quotes(it->second) + " and " + in_quotes(name) + ")");
    }
  }
  std::vector<std::pair<urdf::LinkConstSharedPtr, Eigen::Isometry3d>> out;
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) fail(source, "not a URDF robot (no root link)");
  std::set<std::string> seen;
  std::vector<std::pair<urdf::LinkConstSharedPtr, Eigen::Isometry3d>> stack{
      {root, Eigen::Isometry3d::Identity()}};
  while (!stack.empty()) {
    auto [link, pose] = stack.back();
    stack.pop_back();
    if (!seen.insert(link->name).second) continue;
    out.emplace_back(link, pose);
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) {
      const urdf::LinkConstSharedPtr child = *it;
      const urdf::JointConstSharedPtr joint = child->parent_joint;
      if (!joint) continue;
      if (!is_finite(joint->parent_to_joint_origin_transform)) {
        fail(source, "joint " + in_quotes(joint->name) + ": its origin is not finite");
      }
      stack.emplace_back(child, pose * to_isometry(joint->parent_to_joint_origin_transform));
    }
  }
  for (const auto& [name, link] : model.links_) {
    if (!seen.count(name)) {
      fail(source,
           link_prefix(name) + "it is not connected to the root link " + in_quotes(root->name));
    }
  }
  return out;
}

// The class of a model: its robot name as `classes` spells it; with `new_class`, a name not in
// `classes` is a class of its own (trimmed), when it can be written in classes.txt.
std::string model_class(const std::string& name, const std::string& source,
                        const std::vector<std::string>& classes, bool new_class) {
  const int position = class_position(classes, name);
  if (position >= 0) return classes[static_cast<std::size_t>(position)];
  if (!new_class) {
    fail(source, "robot name " + in_quotes(name) + " is not a class of the class list");
  }
  const std::string key = class_key(name);
  const bool control = std::any_of(name.begin(), name.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (key.empty() || control) {
    fail(source, "robot name " + in_quotes(name) +
                     " is not a class name: it must not be blank nor hold a control character");
  }
  const std::size_t first = name.find_first_not_of(' ');
  return name.substr(first, name.find_last_not_of(' ') - first + 1);
}

ObjectModel build_model(const urdf::ModelInterface& urdf_model, const std::string& source,
                        const std::vector<std::string>& classes, bool new_class) {
  const std::string class_name = model_class(urdf_model.getName(), source, classes, new_class);
  for (const auto& [name, joint] : urdf_model.joints_) {
    if (joint->type != urdf::Joint::FIXED) {
      fail(source, "joint " + in_quotes(name) + " is " + joint_type_name(joint->type) +
                       ": only fixed joints are supported");
    }
  }

  ObjectModel model;
  model.class_name = class_name;
  model.source = source;
  bool marked = false;  // some link is named grasp*
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (const auto& [link, pose] : link_poses(urdf_model, source)) {
    const bool grasp = starts_with_grasp(link->name);
    marked = marked || grasp;
    if (grasp && link->visual_array.empty()) {
      fail(source, link_prefix(link->name) +
                       "a link named grasp* marks parts to grasp, but it has no <visual>");
    }
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      if (!visual) continue;
      model.parts.push_back(make_part(*link, *visual, pose, source));
      model.parts.back().graspable = grasp;
    }
    if (const urdf::InertialSharedPtr& inertial = link->inertial) {
      const std::string prefix = link_prefix(link->name);
      if (!(inertial->mass > 0)) fail(source, prefix + "the mass must be positive");
      if (!std::isfinite(inertial->mass)) fail(source, prefix + "the mass must be finite");
      if (!is_finite(inertial->origin)) fail(source, prefix + "the inertial origin is not finite");
      const urdf::Vector3& c = inertial->origin.position;
      model.mass += inertial->mass;
      weighted += inertial->mass * (pose * Eigen::Vector3d(c.x, c.y, c.z));
    }
  }
  if (model.parts.empty()) {
    fail(source, "no <visual>: a model needs at least one box, cylinder or sphere");
  }
  if (!(model.mass > 0)) {
    fail(source, "no mass: give at least one link an <inertial> with a positive <mass>");
  }
  if (!marked) {
    for (Part& part : model.parts) part.graspable = true;
  }
  model.com = weighted / model.mass;

  Eigen::AlignedBox3d bounds;
  for (const Part& part : model.parts) bounds.extend(part_bounds(part));
  if (!bounds.min().allFinite() || !bounds.max().allFinite() ||
      !(bounds.min() + bounds.max()).allFinite() || !model.com.allFinite() ||
      !std::isfinite(model.mass)) {
    fail(source, "the model's coordinates are too large to compute with");
  }
  normalise_frame(model);
  return model;
}

// The links must form one tree: checked on the XML before urdfdom sees it, because urdfdom
// builds a link cycle out of shared pointers that it never frees (LeakSanitizer reports it).
void check_link_tree(std::string_view text, const std::string& source) {
  pugi::xml_document document;
  if (!document.load_buffer(text.data(), text.size())) return;  // urdfdom reports it
  const pugi::xml_node robot = document.child("robot");
  if (!robot) return;
  std::vector<std::string> links;
  for (const pugi::xml_node& link : robot.children("link")) {
    links.emplace_back(link.attribute("name").value());
  }
  std::map<std::string, std::pair<std::string, std::string>> joints;  // name -> (parent, child)
  for (const pugi::xml_node& joint : robot.children("joint")) {
    joints[joint.attribute("name").value()] = {joint.child("parent").attribute("link").value(),
                                               joint.child("child").attribute("link").value()};
  }
  std::map<std::string, std::string> parent_joint;
  for (const auto& entry : joints) {
    const std::string& child = entry.second.second;
    const auto inserted = parent_joint.emplace(child, entry.first);
    if (!inserted.second) {
      fail(source, link_prefix(child) + "it is the child of two joints (" +
                       in_quotes(inserted.first->second) + " and " + in_quotes(entry.first) + ")");
    }
  }
  std::vector<std::string> roots;
  for (const std::string& link : links) {
    if (!parent_joint.count(link)) roots.push_back(link);
  }
  if (roots.empty() && !links.empty()) {
    fail(source, "not a URDF robot (its links form a cycle: no link is the root)");
  }
  if (roots.size() != 1) return;  // none, or several: urdfdom reports it
  std::set<std::string> reached{roots[0]};
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& entry : joints) {
      if (reached.count(entry.second.first) && reached.insert(entry.second.second).second) {
        grew = true;
      }
    }
  }
  for (const std::string& link : links) {
    if (!reached.count(link)) {
      fail(source,
           link_prefix(link) + "it is not connected to the root link " + in_quotes(roots[0]));
    }
  }
}

ObjectModel parse_model(std::string_view text, const std::string& source,
                        const std::vector<std::string>& classes, bool new_class) {
  check_link_tree(text, source);
  urdf::ModelInterfaceSharedPtr urdf_model;
  try {
    urdf_model = urdf::parseURDF(std::string(text));
  } catch (const std::exception&) {
    urdf_model.reset();
  }
  if (!urdf_model) fail(source, "not a URDF robot (urdfdom could not parse it)");
  check_xml(text, source, *urdf_model);
  return build_model(*urdf_model, source, classes, new_class);
}

}  // namespace

// A box's rotated half extents are sum_j |R_ij| h_j; a cylinder (axis a = R e_z, radius r, half
// length h) reaches |a_i| h + r sqrt(1 - a_i^2) along axis i; a sphere reaches r along every axis.
Eigen::AlignedBox3d part_bounds(const Part& part) {
  const Eigen::Matrix3d rotation = part.pose.linear();
  Eigen::Vector3d reach = Eigen::Vector3d::Zero();
  switch (part.shape) {
    case Shape::box:
      reach = rotation.cwiseAbs() * (part.size / 2);
      break;
    case Shape::cylinder: {
      const Eigen::Vector3d axis = rotation.col(2);
      for (int i = 0; i < 3; ++i) {
        // sqrt(1 - a_i^2) as the length of the axis' other two coordinates: no cancellation
        // when the axis is almost along i.
        reach[i] = std::abs(axis[i]) * part.size.z() / 2 +
                   part.size.x() * std::hypot(axis[(i + 1) % 3], axis[(i + 2) % 3]);
      }
      break;
    }
    case Shape::sphere:
      reach = part.size;
      break;
  }
  const Eigen::Vector3d centre = part.pose.translation();
  return Eigen::AlignedBox3d(centre - reach, centre + reach);
}

void normalise_frame(ObjectModel& model) {
  Eigen::AlignedBox3d bounds;
  for (const Part& part : model.parts) bounds.extend(part_bounds(part));
  const Eigen::Vector3d shift(-(bounds.min().x() + bounds.max().x()) / 2,
                              -(bounds.min().y() + bounds.max().y()) / 2, -bounds.min().z());
  for (Part& part : model.parts) part.pose.pretranslate(shift);
  model.com += shift;
  model.bounds = bounds.translate(shift);
}

ObjectModel parse_object_model(std::string_view text, const std::string& source,
                               const std::vector<std::string>& classes) {
  return parse_model(text, source, classes, false);
}

ObjectModel load_object_model(const std::filesystem::path& path,
                              const std::vector<std::string>& classes) {
  return parse_object_model(read_file(path), path.string(), classes);
}

const std::vector<ObjectModel>& builtin_object_models() {
  static const std::vector<ObjectModel> models = [] {
    std::vector<ObjectModel> out;
    for (const auto& [name, text] : detail::builtin_object_files()) {
      out.push_back(parse_object_model(text, "builtin:" + std::string(name), vmrd_classes()));
    }
    return out;
  }();
  return models;
}

std::vector<ObjectModel> load_object_library(const std::filesystem::path& dir,
                                             const std::vector<std::string>& classes,
                                             ObjectsMode mode) {
  std::vector<ObjectModel> user;
  if (!dir.empty()) {
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) fail(dir.string(), "no such folder");
    if (!std::filesystem::is_directory(dir, ec)) fail(dir.string(), "not a folder");
    std::vector<std::filesystem::path> files;
    std::filesystem::directory_iterator it(dir, ec);
    for (; !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
      const std::filesystem::path& path = it->path();
      std::error_code type_ec;
      if (path.extension() == ".urdf" && std::filesystem::is_regular_file(path, type_ec)) {
        files.push_back(path);
      }
    }
    if (ec) fail(dir.string(), "cannot read the folder: " + ec.message());
    std::sort(files.begin(), files.end(),
              [](const std::filesystem::path& a, const std::filesystem::path& b) {
                return a.filename().string() < b.filename().string();
              });
    // A new class is spelt as its first file spells it: each file is read with the class list
    // grown by the new classes of the files before it.
    std::vector<std::string> known = classes;
    for (const std::filesystem::path& file : files) {
      user.push_back(parse_model(read_file(file), file.string(), known, true));
      if (class_position(known, user.back().class_name) < 0) {
        known.push_back(user.back().class_name);
      }
    }
  }

  std::set<std::string> replaced;
  if (mode == ObjectsMode::replace) {
    for (const ObjectModel& model : user) replaced.insert(class_key(model.class_name));
  }
  std::vector<ObjectModel> out;
  for (const ObjectModel& model : builtin_object_models()) {
    const int position = class_position(classes, model.class_name);
    if (position < 0 || replaced.count(class_key(model.class_name))) continue;
    out.push_back(model);
    out.back().class_name = classes[static_cast<std::size_t>(position)];  // the list's spelling
  }
  for (ObjectModel& model : user) out.push_back(std::move(model));
  return out;
}

std::vector<std::string> library_classes(const std::vector<std::string>& classes,
                                         const std::vector<ObjectModel>& models) {
  std::vector<std::string> out = classes;
  for (const ObjectModel& model : models) {
    if (class_position(out, model.class_name) < 0) out.push_back(model.class_name);
  }
  return out;
}

double part_volume(const Part& part) {
  switch (part.shape) {
    case Shape::box:
      return part.size.prod();
    case Shape::cylinder:
      return std::numbers::pi * part.size.x() * part.size.x() * part.size.z();
    case Shape::sphere:
      return 4.0 / 3.0 * std::numbers::pi * std::pow(part.size.x(), 3);
  }
  return 0;
}

}  // namespace vmrd

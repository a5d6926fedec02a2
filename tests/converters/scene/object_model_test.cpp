// Object models from URDF: the builtin library (every class, realistic sizes and masses, the
// files pass check_urdf), the loader's geometry (link poses through fixed joints, exact bounds of
// rotated primitives, the normalised frame, mass and centre of mass), every error message, and
// the folder of user models that replace builtin ones.
#include "vmrd/scene/object_model.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/error.hpp"

namespace vmrd {
namespace {

using vmrd::testing::TempDir;
using vmrd::testing::write_text;

constexpr double kPi = 3.14159265358979323846;
constexpr double kExact = 1e-12;

const std::filesystem::path kObjectsDir = VMRD_TEST_DATA_DIR "/../../converters/scene/objects";

// The message of the ParseError that `f` throws; "" when it throws none.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

std::string parse_error(const std::string& text, const std::string& source = "cup.urdf") {
  return error_of([&] { parse_object_model(text, source, vmrd_classes()); });
}

ObjectModel parse(const std::string& text,
                  const std::vector<std::string>& classes = vmrd_classes()) {
  return parse_object_model(text, "test.urdf", classes);
}

const std::string kInertia =
    R"(<inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/>)";

std::string inertial(const std::string& mass, const std::string& xyz = "0 0 0") {
  return "<inertial><origin xyz=\"" + xyz + "\"/><mass value=\"" + mass + "\"/>" + kInertia +
         "</inertial>";
}

std::string visual(const std::string& geometry, const std::string& xyz = "0 0 0",
                   const std::string& rpy = "0 0 0") {
  return "<visual><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><geometry>" + geometry +
         "</geometry></visual>";
}

std::string link(const std::string& name, const std::string& content) {
  return "<link name=\"" + name + "\">" + content + "</link>";
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
                  const std::string& type = "fixed") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy +
         "\"/></joint>";
}

std::string robot(const std::string& name, const std::string& body) {
  return "<robot name=\"" + name + "\">" + body + "</robot>";
}

const std::string kBox = R"(<box size="0.1 0.1 0.1"/>)";

// A one-link cup with `content` in the link.
std::string cup_with(const std::string& content) {
  return robot("cup", link("body", content));
}

void expect_vector_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                        double tolerance = kExact) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(actual[i], expected[i], tolerance)
        << "coordinate " << i << " of (" << actual.transpose() << ")";
  }
}

void expect_matrix_near(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(actual(i, j), expected(i, j), kExact) << i << "," << j;
  }
}

// The bounds of a part, computed independently of the library: a box's 8 corners, a cylinder's
// two rims sampled densely (so these bounds are inside the exact ones, by at most r(1 -
// cos(pi/n))), a sphere's centre +- r.
Eigen::AlignedBox3d sampled_bounds(const Part& part) {
  Eigen::AlignedBox3d b;
  const Eigen::Vector3d h = part.size / 2;
  switch (part.shape) {
    case Shape::box:
      for (int corner = 0; corner < 8; ++corner) {
        b.extend(part.pose * Eigen::Vector3d((corner & 1) ? h.x() : -h.x(),
                                             (corner & 2) ? h.y() : -h.y(),
                                             (corner & 4) ? h.z() : -h.z()));
      }
      break;
    case Shape::cylinder: {
      const int n = 20000;
      for (int i = 0; i < n; ++i) {
        const double angle = 2 * kPi * i / n;
        for (double z : {-h.z(), h.z()}) {
          b.extend(part.pose * Eigen::Vector3d(part.size.x() * std::cos(angle),
                                               part.size.x() * std::sin(angle), z));
        }
      }
      break;
    }
    case Shape::sphere:
      b.extend(part.pose.translation() - part.size);
      b.extend(part.pose.translation() + part.size);
      break;
  }
  return b;
}

std::string file_name_of(const std::string& class_name) {
  std::string name = class_name;
  std::replace(name.begin(), name.end(), ' ', '_');
  return name + ".urdf";
}

// ---- The builtin library -------------------------------------------------------------------

// The file name of a builtin model without "builtin:" and ".urdf".
std::string builtin_stem(const ObjectModel& m) {
  const std::string name = m.source.substr(std::string("builtin:").size());
  return name.substr(0, name.size() - 5);
}

TEST(ObjectModelBuiltin, ThreeDesignsPerVmrdClassNamedAfterIt) {
  const std::vector<ObjectModel>& models = builtin_object_models();
  std::map<std::string, int> designs;
  for (const ObjectModel& m : models) {
    // builtin:<class>.urdf or builtin:<class>_<design>.urdf, the class's spaces as '_'.
    const std::string stem =
        file_name_of(m.class_name).substr(0, file_name_of(m.class_name).size() - 5);
    EXPECT_EQ(m.source.rfind("builtin:", 0), 0u) << m.source;
    EXPECT_TRUE(builtin_stem(m) == stem || builtin_stem(m).rfind(stem + "_", 0) == 0) << m.source;
    EXPECT_EQ(m.source.substr(m.source.size() - 5), ".urdf");
    ++designs[m.class_name];
  }
  ASSERT_EQ(designs.size(), vmrd_classes().size());
  for (const std::string& c : vmrd_classes()) {
    // An apple is round whatever its kind: two designs, and the variants vary its size and colour.
    EXPECT_GE(designs[c], c == "apple" ? 2 : 3) << c;
  }
  EXPECT_EQ(models.size(), 95u);
  EXPECT_TRUE(std::is_sorted(
      models.begin(), models.end(),
      [](const ObjectModel& a, const ObjectModel& b) { return a.source < b.source; }));
  EXPECT_EQ(&builtin_object_models(), &models);  // parsed once
}

TEST(ObjectModelBuiltin, CompiledInModelsAreTheFilesOfConvertersObjects) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kObjectsDir)) {
    if (entry.path().extension() != ".urdf") continue;
    ++files;
    const ObjectModel from_file = load_object_model(entry.path(), vmrd_classes());
    const auto it = std::find_if(builtin_object_models().begin(), builtin_object_models().end(),
                                 [&](const ObjectModel& m) {
                                   return m.source == "builtin:" + entry.path().filename().string();
                                 });
    ASSERT_NE(it, builtin_object_models().end()) << entry.path();
    EXPECT_EQ(from_file.source, entry.path().string());
    EXPECT_EQ(from_file.class_name, it->class_name);
    ASSERT_EQ(from_file.parts.size(), it->parts.size()) << entry.path();
    EXPECT_EQ(from_file.mass, it->mass);
    EXPECT_EQ(from_file.bounds.min(), it->bounds.min());
    EXPECT_EQ(from_file.bounds.max(), it->bounds.max());
  }
  EXPECT_EQ(files, builtin_object_models().size());
}

TEST(ObjectModelBuiltin, SizesMassesAndDensitiesAreRealistic) {
  for (const ObjectModel& m : builtin_object_models()) {
    SCOPED_TRACE(m.source);
    const Eigen::Vector3d size = m.bounds.sizes();
    // From a sheet of paper (0.1 mm thick) to a folded umbrella or an A4 sheet (about 30 cm);
    // nothing on a table top is larger than 60 cm or smaller than 2 cm in every direction.
    EXPECT_GE(size.minCoeff(), 0.00005);
    EXPECT_LE(size.maxCoeff(), 0.60);
    EXPECT_GE(size.maxCoeff(), 0.02);
    EXPECT_GE(m.mass, 0.001);
    EXPECT_LE(m.mass, 3.0);
    // Mass over the summed volume of the parts: from a shuttlecock's feathers (about 40 kg/m3)
    // to solid steel (7850 kg/m3).
    double parts_volume = 0;
    for (const Part& part : m.parts) parts_volume += part_volume(part);
    EXPECT_GE(m.mass / parts_volume, 30.0);
    EXPECT_LE(m.mass / parts_volume, 9000.0);
    EXPECT_TRUE(m.bounds.contains(m.com)) << m.com.transpose();
  }
}

TEST(ObjectModelBuiltin, FrameIsNormalisedExactly) {
  for (const ObjectModel& m : builtin_object_models()) {
    SCOPED_TRACE(m.source);
    EXPECT_NEAR(m.bounds.min().z(), 0, kExact);
    EXPECT_NEAR(m.bounds.min().x() + m.bounds.max().x(), 0, kExact);
    EXPECT_NEAR(m.bounds.min().y() + m.bounds.max().y(), 0, kExact);
  }
}

TEST(ObjectModelBuiltin, BoundsAreTheTightBoundsOfTheParts) {
  for (const ObjectModel& m : builtin_object_models()) {
    SCOPED_TRACE(m.source);
    Eigen::AlignedBox3d sampled;
    for (const Part& part : m.parts) sampled.extend(sampled_bounds(part));
    // Sampled rims lie inside the exact bounds, and reach them to within r (1 - cos(pi / n)).
    expect_vector_near(m.bounds.min(), sampled.min(), 1e-9);
    expect_vector_near(m.bounds.max(), sampled.max(), 1e-9);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(m.bounds.min()[i], sampled.min()[i] + kExact) << i;
      EXPECT_GE(m.bounds.max()[i], sampled.max()[i] - kExact) << i;
    }
  }
}

TEST(ObjectModelBuiltin, PartsAreWellFormed) {
  for (const ObjectModel& m : builtin_object_models()) {
    SCOPED_TRACE(m.source);
    ASSERT_FALSE(m.parts.empty());
    std::set<std::vector<double>> colours;
    for (const Part& part : m.parts) {
      EXPECT_FALSE(part.link.empty());
      EXPECT_GT(part.size.minCoeff(), 0);
      EXPECT_GE(part.color.minCoeff(), 0);
      EXPECT_LE(part.color.maxCoeff(), 1);
      expect_matrix_near(part.pose.linear() * part.pose.linear().transpose(),
                         Eigen::Matrix3d::Identity());
      EXPECT_NEAR(part.pose.linear().determinant(), 1, kExact);
      colours.insert({part.color.x(), part.color.y(), part.color.z()});
    }
    if (m.parts.size() > 1) {
      EXPECT_GE(colours.size(), 2u);  // the links' materials differ
    }
  }
}

TEST(ObjectModelBuiltin, GraspLinksMarkTheGraspableParts) {
  // The models with a link named grasp* (by file name): only those links' parts are graspable.
  const std::set<std::string> body = {"grasp_body"}, handle = {"grasp_handle"},
                              shaft = {"grasp_shaft"}, band = {"grasp_band"},
                              two = {"grasp_handle_a", "grasp_handle_b"};
  const std::map<std::string, std::set<std::string>> marked = {
      {"bottle", body},
      {"bottle_short", body},
      {"bottle_sport", body},
      {"bottle_wine", body},
      {"cans", body},
      {"cans_food", body},
      {"cans_tall", body},
      {"cup", body},
      {"cup_espresso", body},
      {"cup_paper", body},
      {"cup_tumbler", body},
      {"headset", band},
      {"headset_gaming", band},
      {"headset_onear", band},
      {"knife", handle},
      {"knife_butter", handle},
      {"knife_paring", handle},
      {"pliers", two},
      {"pliers_cutter", two},
      {"pliers_needle", two},
      {"screwdriver", handle},
      {"screwdriver_precision", handle},
      {"screwdriver_stubby", handle},
      {"shaver", body},
      {"shaver_razor", handle},
      {"shaver_rotary", body},
      {"toothbrush", handle},
      {"toothbrush_electric", handle},
      {"toothbrush_kids", handle},
      {"toothpaste", {"grasp_tube"}},
      {"toothpaste_standing", {"grasp_tube"}},
      {"toothpaste_travel", {"grasp_tube"}},
      {"umbrella", handle},
      {"umbrella_compact", handle},
      {"umbrella_long", handle},
      {"wrench", shaft},
      {"wrench_adjustable", shaft},
      {"wrench_double", shaft},
      {"wrist_developer", two},
      {"wrist_developer_foam", two},
  };
  for (const ObjectModel& m : builtin_object_models()) {
    SCOPED_TRACE(m.source);
    const auto it = marked.find(builtin_stem(m));
    std::set<std::string> graspable, links;
    for (const Part& part : m.parts) {
      links.insert(part.link);
      if (part.graspable) graspable.insert(part.link);
    }
    EXPECT_EQ(graspable, it == marked.end() ? links : it->second);
  }
}

TEST(ObjectModelCheckUrdf, EveryBuiltinFilePassesCheckUrdf) {
  if (!std::filesystem::exists("/usr/bin/check_urdf")) {
    GTEST_SKIP() << "/usr/bin/check_urdf is not installed (package liburdfdom-tools)";
  }
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kObjectsDir)) {
    if (entry.path().extension() != ".urdf") continue;
    ++files;
    const std::string command =
        "/usr/bin/check_urdf '" + entry.path().string() + "' > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    ASSERT_NE(status, -1);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << entry.path();
  }
  EXPECT_EQ(files, builtin_object_models().size());
}

// ---- Geometry of one model -----------------------------------------------------------------

TEST(ObjectModelParse, TwoLinksAndARotatedFixedJointByHand) {
  // A 10 x 6 x 10 cm body resting on z = 0, and a handle link 5 cm along x and 5 cm up, turned
  // 90 degrees about z; the handle's cylinder lies along its link's x (pitch 90 degrees), which
  // the joint turns onto the object's y; its centre, 2 cm along the link's x, is 2 cm along y.
  const std::string text = robot(
      " Cup ",
      link("grasp_body",
           "<visual><origin xyz=\"0 0 0.05\"/><geometry><box size=\"0.1 0.06 0.1\"/></geometry>"
           "<material name=\"red\"><color rgba=\"1 0 0 1\"/></material></visual>" +
               inertial("0.3", "0 0 0.05")) +
          link("handle", visual(R"(<cylinder radius="0.01" length="0.04"/>)", "0.02 0 0",
                                "0 1.5707963267948966 0") +
                             inertial("0.1", "0.02 0 0")) +
          joint("j", "grasp_body", "handle", "0.05 0 0.05", "0 0 1.5707963267948966"));
  const ObjectModel m = parse(text);
  EXPECT_EQ(m.class_name, "cup");
  EXPECT_EQ(m.source, "test.urdf");
  ASSERT_EQ(m.parts.size(), 2u);

  // Before normalisation: the box spans x [-0.05, 0.05], y [-0.03, 0.03], z [0, 0.1]; the
  // cylinder (axis along y, centre (0.05, 0.02, 0.05)) spans x [0.04, 0.06], y [0, 0.04],
  // z [0.04, 0.06]. Together x [-0.05, 0.06], y [-0.03, 0.04], z [0, 0.1]: the frame moves by
  // (-0.005, -0.005, 0).
  const Part& body = m.parts[0];
  EXPECT_EQ(body.link, "grasp_body");
  EXPECT_EQ(body.shape, Shape::box);
  expect_vector_near(body.size, {0.1, 0.06, 0.1});
  expect_vector_near(body.pose.translation(), {-0.005, -0.005, 0.05});
  expect_matrix_near(body.pose.linear(), Eigen::Matrix3d::Identity());
  expect_vector_near(body.color, {1, 0, 0});
  EXPECT_TRUE(body.graspable);

  const Part& handle = m.parts[1];
  EXPECT_EQ(handle.link, "handle");
  EXPECT_EQ(handle.shape, Shape::cylinder);
  expect_vector_near(handle.size, {0.01, 0.01, 0.04});
  expect_vector_near(handle.pose.translation(), {0.045, 0.015, 0.05});
  Eigen::Matrix3d rotation;  // Rz(90) * Ry(90)
  rotation << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  expect_matrix_near(handle.pose.linear(), rotation);
  expect_vector_near(handle.color, {0.5, 0.5, 0.5});  // no material
  EXPECT_FALSE(handle.graspable);

  expect_vector_near(m.bounds.min(), {-0.055, -0.035, 0});
  expect_vector_near(m.bounds.max(), {0.055, 0.035, 0.1});
  EXPECT_NEAR(m.mass, 0.4, kExact);
  // (0.3 (0, 0, 0.05) + 0.1 (0.05, 0.02, 0.05)) / 0.4 = (0.0125, 0.005, 0.05), moved.
  expect_vector_near(m.com, {0.0075, 0, 0.05});
}

TEST(ObjectModelParse, JointsComposeFromTheRoot) {
  // a -> b -> c, each joint 10 cm along its parent's x and turned 90 degrees about z; each 2 cm
  // cube sits 10 cm along its link's x. Frames: b at (0.1, 0, 0) turned 90, c at (0.1, 0.1, 0)
  // turned 180; cubes at (0, 0, 0), (0.1, 0.1, 0), (0, 0.1, 0); bounds x, y [-0.01, 0.11],
  // z [-0.01, 0.01]: the frame moves by (-0.05, -0.05, 0.01).
  const std::string cube = R"(<box size="0.02 0.02 0.02"/>)";
  const std::string text =
      robot("box", link("a", visual(cube) + inertial("1")) + link("b", visual(cube, "0.1 0 0")) +
                       link("c", visual(cube, "0.1 0 0")) +
                       joint("j_ab", "a", "b", "0.1 0 0", "0 0 1.5707963267948966") +
                       joint("j_bc", "b", "c", "0.1 0 0", "0 0 1.5707963267948966"));
  const ObjectModel m = parse(text);
  ASSERT_EQ(m.parts.size(), 3u);
  EXPECT_EQ(m.parts[0].link, "a");
  EXPECT_EQ(m.parts[1].link, "b");
  EXPECT_EQ(m.parts[2].link, "c");
  expect_vector_near(m.parts[0].pose.translation(), {-0.05, -0.05, 0.01});
  expect_vector_near(m.parts[1].pose.translation(), {0.05, 0.05, 0.01});
  expect_vector_near(m.parts[2].pose.translation(), {-0.05, 0.05, 0.01});
  Eigen::Matrix3d half_turn;
  half_turn << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  expect_matrix_near(m.parts[2].pose.linear(), half_turn);
  expect_vector_near(m.bounds.min(), {-0.06, -0.06, 0});
  expect_vector_near(m.bounds.max(), {0.06, 0.06, 0.02});
  // Only a has a mass: the centre of mass is a's inertial origin.
  EXPECT_EQ(m.mass, 1);
  expect_vector_near(m.com, {-0.05, -0.05, 0.01});
  for (const Part& part : m.parts) EXPECT_TRUE(part.graspable);  // no grasp* link
}

TEST(ObjectModelParse, CylinderBoundsUnderRotation) {
  // Radius 1 cm, length 10 cm, rolled 45 degrees about x: the axis is (0, -s, s) with
  // s = sqrt(1/2); it reaches r along x and (L/2 + r) s along y and z.
  const ObjectModel m =
      parse(robot("pen", link("barrel", visual(R"(<cylinder radius="0.01" length="0.1"/>)",
                                               "0.3 -0.2 0.7", "0.7853981633974483 0 0") +
                                            inertial("0.01", "0.3 -0.2 0.7"))));
  const double reach = 0.06 * std::sqrt(0.5);
  expect_vector_near(m.bounds.min(), {-0.01, -reach, 0});
  expect_vector_near(m.bounds.max(), {0.01, reach, 2 * reach});
  expect_vector_near(m.parts[0].pose.translation(), {0, 0, reach});
  expect_vector_near(m.com, {0, 0, reach});

  // Any rotation: the exact bounds contain the rims and touch them.
  const ObjectModel tilted =
      parse(robot("pen", link("barrel", visual(R"(<cylinder radius="0.013" length="0.07"/>)",
                                               "0 0 0", "0.3 -0.5 0.7") +
                                            inertial("0.01"))));
  const Eigen::AlignedBox3d sampled = sampled_bounds(tilted.parts[0]);
  expect_vector_near(tilted.bounds.min(), sampled.min(), 1e-9);
  expect_vector_near(tilted.bounds.max(), sampled.max(), 1e-9);
  EXPECT_TRUE(tilted.bounds.contains(sampled));
}

TEST(ObjectModelParse, SphereBoundsIgnoreRotationAndBoxBoundsFollowIt) {
  const ObjectModel ball = parse(
      robot("apple", link("fruit", visual(R"(<sphere radius="0.04"/>)", "1 2 3", "0.4 0.5 0.6") +
                                       inertial("0.2", "1 2 3"))));
  expect_vector_near(ball.bounds.min(), {-0.04, -0.04, 0});
  expect_vector_near(ball.bounds.max(), {0.04, 0.04, 0.08});
  expect_vector_near(ball.com, {0, 0, 0.04});
  expect_vector_near(ball.parts[0].size, {0.04, 0.04, 0.04});

  // A 10 x 4 x 2 cm box turned 45 degrees about z reaches (0.05 + 0.02) sqrt(1/2) along x and y.
  const ObjectModel box = parse(robot(
      "box",
      link("body", visual(R"(<box size="0.1 0.04 0.02"/>)", "0 0 0", "0 0 0.7853981633974483") +
                       inertial("0.2"))));
  const double reach = 0.07 * std::sqrt(0.5);
  expect_vector_near(box.bounds.min(), {-reach, -reach, 0});
  expect_vector_near(box.bounds.max(), {reach, reach, 0.02});
}

TEST(ObjectModelParse, EveryVisualIsAPartAndMaterialsAreShared) {
  const std::string text = robot(
      "glasses",
      "<material name=\"black\"><color rgba=\"0.1 0.1 0.1 1\"/></material>" +
          link("frame",
               "<visual><origin xyz=\"-0.03 0 0\"/><geometry><sphere radius=\"0.02\"/></geometry>"
               "<material name=\"black\"/></visual>"
               "<visual><origin xyz=\"0.03 0 0\"/><geometry><sphere radius=\"0.02\"/></geometry>"
               "<material name=\"blue\"><color rgba=\"0 0 1 0.5\"/></material></visual>" +
                   inertial("0.02")) +
          link("grasp_temple",
               "<visual><geometry><box size=\"0.003 0.14 0.004\"/></geometry>"
               "<material name=\"blue\"/></visual>" +
                   inertial("0.005")) +
          joint("j", "frame", "grasp_temple", "0 0.09 0"));
  const ObjectModel m = parse(text);
  ASSERT_EQ(m.parts.size(), 3u);
  EXPECT_EQ(m.parts[0].link, "frame");
  EXPECT_EQ(m.parts[1].link, "frame");
  EXPECT_EQ(m.parts[2].link, "grasp_temple");
  expect_vector_near(m.parts[0].color, {0.1, 0.1, 0.1}, 1e-7);  // urdfdom keeps floats
  expect_vector_near(m.parts[1].color, {0, 0, 1});
  expect_vector_near(m.parts[2].color, {0, 0, 1});
  EXPECT_FALSE(m.parts[0].graspable);
  EXPECT_FALSE(m.parts[1].graspable);
  EXPECT_TRUE(m.parts[2].graspable);
  EXPECT_NEAR(m.mass, 0.025, kExact);
}

TEST(ObjectModelParse, ClassNameIsSpelledAsInTheClassList) {
  const std::string body = link("body", visual(kBox) + inertial("0.1"));
  EXPECT_EQ(parse(robot(" Mobile PHONE ", body)).class_name, "mobile phone");
  EXPECT_EQ(parse(robot("mug", body), {"Spoon", "Mug"}).class_name, "Mug");
}

TEST(ObjectModelLoad, UnreadableFileNamesIt) {
  TempDir dir;
  const std::filesystem::path missing = dir / "missing.urdf";
  const std::string message = error_of([&] { load_object_model(missing, vmrd_classes()); });
  EXPECT_EQ(message.rfind(missing.string() + ": cannot read", 0), 0u) << message;
}

// ---- Errors --------------------------------------------------------------------------------

TEST(ObjectModelErrors, NotAUrdfRobot) {
  const std::string expected = "cup.urdf: not a URDF robot (urdfdom could not parse it)";
  EXPECT_EQ(parse_error(""), expected);
  EXPECT_EQ(parse_error("a cup"), expected);
  EXPECT_EQ(parse_error("<robot name=\"cup\">"), expected);
  EXPECT_EQ(parse_error("<robot name=\"cup\"></robot>"), expected);  // no links
  EXPECT_EQ(parse_error("<cup name=\"cup\"><link name=\"a\"/></cup>"), expected);
  EXPECT_EQ(parse_error(robot("cup", link("a", "") + link("b", ""))), expected);  // two roots
  EXPECT_EQ(parse_error(robot("cup", link("a", "") + link("a", ""))), expected);
  EXPECT_EQ(parse_error(robot("cup", link("a", "") + joint("j", "a", "b"))), expected);
}

TEST(ObjectModelErrors, ShapesOtherThanBoxCylinderSphere) {
  const std::string body = link("body", visual(kBox) + inertial("0.2"));
  EXPECT_EQ(parse_error(robot("cup", body + link("handle", visual(R"(<mesh filename="h.stl"/>)")) +
                                         joint("j", "body", "handle"))),
            "cup.urdf: link \"handle\": a mesh is not supported: use box, cylinder or sphere");
  // Without a file name urdfdom drops the visual instead: same message.
  EXPECT_EQ(parse_error(robot(
                "cup", body + link("handle", visual("<mesh/>")) + joint("j", "body", "handle"))),
            "cup.urdf: link \"handle\": a mesh is not supported: use box, cylinder or sphere");
  EXPECT_EQ(parse_error(
                robot("cup", body + link("handle", visual(R"(<capsule radius="1" length="1"/>)")) +
                                 joint("j", "body", "handle"))),
            "cup.urdf: link \"handle\": a capsule is not supported: use box, cylinder or sphere");
  EXPECT_EQ(parse_error(cup_with("<visual><geometry/></visual>" + inertial("1"))),
            "cup.urdf: link \"body\": a <visual> has no <geometry> shape: use box, cylinder or "
            "sphere");
}

TEST(ObjectModelErrors, JointsThatAreNotFixed) {
  const std::string links = link("body", visual(kBox) + inertial("0.2")) + link("handle", "");
  const auto with_joint = [&](const std::string& type, const std::string& extra) {
    return robot("cup", links + "<joint name=\"j1\" type=\"" + type +
                            "\"><parent link=\"body\"/><child link=\"handle\"/>" + extra +
                            "</joint>");
  };
  const std::string limit = R"(<limit effort="1" velocity="1" lower="0" upper="1"/>)";
  EXPECT_EQ(parse_error(with_joint("revolute", limit)),
            "cup.urdf: joint \"j1\" is revolute: only fixed joints are supported");
  EXPECT_EQ(parse_error(with_joint("prismatic", limit)),
            "cup.urdf: joint \"j1\" is prismatic: only fixed joints are supported");
  EXPECT_EQ(parse_error(with_joint("continuous", "")),
            "cup.urdf: joint \"j1\" is continuous: only fixed joints are supported");
  EXPECT_EQ(parse_error(with_joint("floating", "")),
            "cup.urdf: joint \"j1\" is floating: only fixed joints are supported");
}

TEST(ObjectModelErrors, RobotNameNotInTheClassList) {
  const std::string body = link("body", visual(kBox) + inertial("0.2"));
  EXPECT_EQ(parse_error(robot("spoon", body)),
            "cup.urdf: robot name \"spoon\" is not a class of the class list");
  EXPECT_EQ(parse_error(robot("", body)),
            "cup.urdf: robot name \"\" is not a class of the class list");
  EXPECT_EQ(error_of([&] { parse_object_model(robot("cup", body), "cup.urdf", {"apple"}); }),
            "cup.urdf: robot name \"cup\" is not a class of the class list");
}

TEST(ObjectModelErrors, SizesMustBePositive) {
  const auto error = [](const std::string& geometry) {
    return parse_error(robot("box", link("body", visual(geometry) + inertial("0.2"))), "x.urdf");
  };
  EXPECT_EQ(error(R"(<box size="0.1 -0.1 0.1"/>)"),
            "x.urdf: link \"body\": a box size must be positive");
  EXPECT_EQ(error(R"(<box size="0.1 0.1 0"/>)"),
            "x.urdf: link \"body\": a box size must be positive");
  EXPECT_EQ(error(R"(<cylinder radius="0" length="0.1"/>)"),
            "x.urdf: link \"body\": a cylinder radius must be positive");
  EXPECT_EQ(error(R"(<cylinder radius="0.1" length="-0.1"/>)"),
            "x.urdf: link \"body\": a cylinder length must be positive");
  EXPECT_EQ(error(R"(<sphere radius="-1"/>)"),
            "x.urdf: link \"body\": a sphere radius must be positive");
}

TEST(ObjectModelErrors, NumbersUrdfdomCannotRead) {
  // urdfdom drops such a visual (or the whole link's visuals) and goes on; we say why.
  const auto error = [](const std::string& content) {
    return parse_error(robot("box", link("body", content)), "x.urdf");
  };
  EXPECT_EQ(error(visual(R"(<box size="0.1 0.1"/>)") + inertial("1")),
            "x.urdf: link \"body\": a box size must be three numbers");
  EXPECT_EQ(error(visual(R"(<box size="0.1 0.1 inf"/>)") + inertial("1")),
            "x.urdf: link \"body\": a box size must be three numbers");
  EXPECT_EQ(error(visual(R"(<cylinder radius="x" length="1"/>)") + inertial("1")),
            "x.urdf: link \"body\": a cylinder needs a number radius and a number length");
  EXPECT_EQ(error(visual(R"(<sphere radius="1e400"/>)") + inertial("1")),
            "x.urdf: link \"body\": a sphere needs a number radius");
  EXPECT_EQ(error(visual(kBox, "1 2") + inertial("1")),
            "x.urdf: link \"body\": a visual origin xyz \"1 2\" is not three numbers");
  EXPECT_EQ(error(visual(kBox, "0 0 0", "0 nan 0") + inertial("1")),
            "x.urdf: link \"body\": a visual origin rpy \"0 nan 0\" is not three numbers");
}

TEST(ObjectModelErrors, Masses) {
  const auto error = [](const std::string& inertial_xml) {
    return parse_error(cup_with(visual(kBox) + inertial_xml));
  };
  EXPECT_EQ(error(inertial("-0.2")), "cup.urdf: link \"body\": the mass must be positive");
  EXPECT_EQ(error(inertial("0")), "cup.urdf: link \"body\": the mass must be positive");
  EXPECT_EQ(error(inertial("heavy")), "cup.urdf: link \"body\": mass \"heavy\" is not a number");
  EXPECT_EQ(error("<inertial><mass value=\"1\"/></inertial>"),
            "cup.urdf: link \"body\": <inertial> needs <mass value> and <inertia ixx ixy ixz iyy "
            "iyz izz>");
  // urdfdom reads a number to its end: a trailing space makes it drop the link's visuals.
  EXPECT_EQ(error("<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0 \" ixz=\"0\" "
                  "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"),
            "cup.urdf: link \"body\": <inertia> ixy \"0 \" is not a number");
  EXPECT_EQ(error("<inertial><mass value=\"1\"/><inertia ixx=\"1\"/></inertial>"),
            "cup.urdf: link \"body\": <inertia> ixy \"\" is not a number");
  EXPECT_EQ(
      error("<inertial><origin xyz=\"0 0 x\"/><mass value=\"1\"/>" + kInertia + "</inertial>"),
      "cup.urdf: link \"body\": the inertial origin xyz \"0 0 x\" is not three numbers");
  EXPECT_EQ(error(""),
            "cup.urdf: no mass: give at least one link an <inertial> with a positive <mass>");
}

TEST(ObjectModelErrors, NothingToDraw) {
  EXPECT_EQ(parse_error(cup_with(inertial("0.2"))),
            "cup.urdf: no <visual>: a model needs at least one box, cylinder or sphere");
  EXPECT_EQ(
      parse_error(robot("cup", link("body", visual(kBox) + inertial("0.2")) +
                                   link("grasp_handle", "") + joint("j", "body", "grasp_handle"))),
      "cup.urdf: link \"grasp_handle\": a link named grasp* marks parts to grasp, but it "
      "has no <visual>");
}

TEST(ObjectModelErrors, LinksThatAreNotATree) {
  const std::string a = link("a", visual(kBox) + inertial("0.2"));
  EXPECT_EQ(
      parse_error(robot("cup", a + link("b", "") + joint("j1", "a", "b") + joint("j2", "a", "b"))),
      "cup.urdf: link \"b\": it is the child of two joints (\"j1\" and \"j2\")");
  EXPECT_EQ(parse_error(robot("cup", a + link("b", "") + link("c", "") + joint("j1", "b", "c") +
                                         joint("j2", "c", "b"))),
            "cup.urdf: link \"b\": it is not connected to the root link \"a\"");
}

TEST(ObjectModelErrors, Materials) {
  const auto error = [](const std::string& body) { return parse_error(robot("cup", body)); };
  const std::string box = "<geometry><box size=\"0.1 0.1 0.1\"/></geometry>";
  EXPECT_EQ(
      error(link("body", "<visual>" + box + "<material name=\"red\"/></visual>" + inertial("1"))),
      "cup.urdf: link \"body\": material \"red\" is not defined");
  EXPECT_EQ(error(link("body", "<visual>" + box +
                                   "<material name=\"red\"><color rgba=\"1 0 0\"/></material>"
                                   "</visual>" +
                                   inertial("1"))),
            "cup.urdf: material \"red\": rgba \"1 0 0\" is not four numbers in [0, 1]");
  EXPECT_EQ(error(link("body", "<visual>" + box +
                                   "<material name=\"red\"><color rgba=\"2 0 0 1\"/></material>"
                                   "</visual>" +
                                   inertial("1"))),
            "cup.urdf: material \"red\": rgba \"2 0 0 1\" is not four numbers in [0, 1]");
  EXPECT_EQ(error(link("body", "<visual>" + box +
                                   "<material name=\"wood\"><texture filename=\"w.png\"/>"
                                   "</material></visual>" +
                                   inertial("1"))),
            "cup.urdf: material \"wood\": a texture is not supported: use <color rgba>");
  EXPECT_EQ(error(link("a", "<visual>" + box +
                                "<material name=\"m\"><color rgba=\"1 0 0 1\"/></material>"
                                "</visual>" +
                                inertial("1")) +
                  link("b", "<visual>" + box +
                                "<material name=\"m\"><color rgba=\"0 1 0 1\"/></material>"
                                "</visual>") +
                  joint("j", "a", "b")),
            "cup.urdf: material \"m\" is defined twice with different colours");
}

// ---- The library: builtin models and a folder of user models --------------------------------

const std::string kUserCup = robot(
    "cup", link("grasp_body", visual(R"(<cylinder radius="0.05" length="0.12"/>)", "0 0 0.06") +
                                  inertial("0.4", "0 0 0.06")));

TEST(ObjectModelLibrary, WithoutAFolderItIsTheBuiltinModelsOfTheClassList) {
  const std::vector<ObjectModel> all = load_object_library({}, vmrd_classes());
  ASSERT_EQ(all.size(), builtin_object_models().size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].source, builtin_object_models()[i].source);
  }
  const std::vector<ObjectModel> two = load_object_library({}, {"Cup", "apple"});
  ASSERT_EQ(two.size(), 6u);
  EXPECT_EQ(two[0].class_name, "apple");
  EXPECT_EQ(two[1].class_name, "apple");
  EXPECT_EQ(two[2].class_name, "Cup");  // the class list's spelling
  EXPECT_EQ(two[2].source, "builtin:cup.urdf");
  EXPECT_EQ(two[5].source, "builtin:cup_tumbler.urdf");
}

std::size_t count_class(const std::vector<ObjectModel>& library, const std::string& name) {
  return static_cast<std::size_t>(std::count_if(
      library.begin(), library.end(), [&](const ObjectModel& m) { return m.class_name == name; }));
}

TEST(ObjectModelLibrary, AUserModelJoinsTheBuiltinOnesOfItsClassByDefault) {
  TempDir dir;
  write_text(dir / "my_cup.urdf", kUserCup);
  write_text(dir / "notes.txt", "not a model");
  std::filesystem::create_directory(dir / "old.urdf");  // a folder, not a model
  const std::vector<ObjectModel> builtin = load_object_library({}, vmrd_classes());
  const std::vector<ObjectModel> library = load_object_library(dir.path(), vmrd_classes());
  ASSERT_EQ(library.size(), builtin.size() + 1);
  for (std::size_t i = 0; i < builtin.size(); ++i) EXPECT_EQ(library[i].source, builtin[i].source);
  EXPECT_EQ(library.back().source, (dir / "my_cup.urdf").string());
  EXPECT_EQ(library.back().class_name, "cup");
  EXPECT_EQ(count_class(library, "cup"), count_class(builtin, "cup") + 1);
  EXPECT_EQ(load_object_library(dir.path(), vmrd_classes(), ObjectsMode::add).size(),
            library.size());
  EXPECT_EQ(library_classes(vmrd_classes(), library), vmrd_classes());
}

TEST(ObjectModelLibrary, ReplaceModeReplacesTheBuiltinOnesOfItsClass) {
  TempDir dir;
  write_text(dir / "my_cup.urdf", kUserCup);
  const std::vector<ObjectModel> builtin = load_object_library({}, vmrd_classes());
  const std::vector<ObjectModel> library =
      load_object_library(dir.path(), vmrd_classes(), ObjectsMode::replace);
  ASSERT_EQ(library.size(), builtin.size() - count_class(builtin, "cup") + 1);
  std::size_t cups = 0;
  for (const ObjectModel& m : library) {
    if (m.class_name == "cup") {
      ++cups;
      EXPECT_EQ(m.source, (dir / "my_cup.urdf").string());
      EXPECT_NEAR(m.mass, 0.4, kExact);
    } else {
      EXPECT_EQ(m.source.rfind("builtin:", 0), 0u) << m.source;
    }
  }
  EXPECT_EQ(cups, 1u);
  EXPECT_EQ(count_class(library, "bottle"), count_class(builtin, "bottle"));
}

TEST(ObjectModelLibrary, SeveralUserModelsOfAClassAreKeptInFileNameOrder) {
  TempDir dir;
  write_text(dir / "b_cup.urdf", kUserCup);
  write_text(dir / "a_cup.urdf", kUserCup);
  write_text(
      dir / "spoon.urdf",
      robot("Spoon", link("bowl", visual(R"(<box size="0.15 0.03 0.01"/>)") + inertial("0.03"))));
  const std::vector<ObjectModel> library =
      load_object_library(dir.path(), {"cup", "spoon", "box"}, ObjectsMode::replace);
  ASSERT_EQ(library.size(), 7u);
  EXPECT_EQ(library[0].source, "builtin:box.urdf");
  EXPECT_EQ(library[1].source, "builtin:box_cube.urdf");
  EXPECT_EQ(library[3].source, "builtin:box_tall.urdf");
  EXPECT_EQ(library[4].source, (dir / "a_cup.urdf").string());
  EXPECT_EQ(library[5].source, (dir / "b_cup.urdf").string());
  EXPECT_EQ(library[6].source, (dir / "spoon.urdf").string());
  EXPECT_EQ(library[6].class_name, "spoon");
}

TEST(ObjectModelLibrary, AModelOfAnotherClassAddsThatClass) {
  TempDir dir;
  const std::string bowl =
      link("bowl", visual(R"(<box size="0.15 0.03 0.01"/>)") + inertial("0.03"));
  write_text(dir / "b_spoon.urdf", robot(" Spoon ", bowl));
  write_text(dir / "c_spoon.urdf", robot("SPOON", bowl));  // the same class, spelt as b_spoon
  write_text(dir / "a_fork.urdf", robot("fork", bowl));
  write_text(dir / "d_cup.urdf", robot("Cup", bowl));  // a VMRD class, spelt as VMRD spells it
  for (const ObjectsMode mode : {ObjectsMode::add, ObjectsMode::replace}) {
    const std::vector<ObjectModel> library = load_object_library(dir.path(), vmrd_classes(), mode);
    const std::size_t n = library.size();
    ASSERT_GE(n, 4u);
    EXPECT_EQ(library[n - 4].class_name, "fork");
    EXPECT_EQ(library[n - 3].class_name, "Spoon");
    EXPECT_EQ(library[n - 2].class_name, "Spoon");
    EXPECT_EQ(library[n - 1].class_name, "cup");
    std::vector<std::string> expected = vmrd_classes();
    expected.push_back("fork");
    expected.push_back("Spoon");
    EXPECT_EQ(library_classes(vmrd_classes(), library), expected);
  }
  // A class list that has the class already: the list's spelling, nothing new.
  const std::vector<ObjectModel> listed = load_object_library(dir.path(), {"spoon", "fork", "cup"});
  EXPECT_EQ(library_classes({"spoon", "fork", "cup"}, listed),
            (std::vector<std::string>{"spoon", "fork", "cup"}));
  EXPECT_EQ(count_class(listed, "spoon"), 2u);
}

TEST(ObjectModelLibrary, ErrorsNameTheFileOrTheFolder) {
  TempDir dir;
  write_text(dir / "broken.urdf", "<robot name=\"cup\">");
  EXPECT_EQ(error_of([&] { load_object_library(dir.path(), vmrd_classes()); }),
            (dir / "broken.urdf").string() + ": not a URDF robot (urdfdom could not parse it)");

  // A new class must be a name classes.txt can hold.
  const std::string bowl = link("bowl", visual(kBox) + inertial("0.03"));
  TempDir other;
  write_text(other / "blank.urdf", robot("  ", bowl));
  EXPECT_EQ(error_of([&] { load_object_library(other.path(), vmrd_classes()); }),
            (other / "blank.urdf").string() +
                ": robot name \"  \" is not a class name: it must not be blank nor hold a "
                "control character");
  TempDir third;
  write_text(third / "tab.urdf", robot("big&#9;spoon", bowl));
  EXPECT_EQ(
      error_of([&] { load_object_library(third.path(), vmrd_classes(), ObjectsMode::replace); }),
      (third / "tab.urdf").string() +
          ": robot name \"big\tspoon\" is not a class name: it must not be blank nor hold a "
          "control character");

  EXPECT_EQ(error_of([&] { load_object_library(dir / "missing", vmrd_classes()); }),
            (dir / "missing").string() + ": no such folder");
  EXPECT_EQ(error_of([&] { load_object_library(dir / "broken.urdf", vmrd_classes()); }),
            (dir / "broken.urdf").string() + ": not a folder");
}

}  // namespace
}  // namespace vmrd

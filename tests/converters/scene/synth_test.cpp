// Synthetic scenes and datasets: determinism, the physical truth of every relation, the VMRD
// invariants (checked again by the validator), the hard cases, and the URDF export.
#include "vmrd/scene/synth.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <atomic>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/scene/physics.hpp"
#include "vmrd/scene/scene.hpp"
#include "vmrd/staged_folder.hpp"
#include "vmrd/validators/validate.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {
namespace {

using testing::folder_bytes;
using testing::names_in;

namespace fs = std::filesystem;

const SceneComposer& composer() {
  static const SceneComposer c(synth_library(SynthOptions{}));
  return c;
}

// FNV-1a over "path\0bytes\0" of every file, in path order.
std::uint64_t folder_hash(const std::map<std::string, std::string>& files) {
  std::uint64_t h = 0xcbf29ce484222325u;
  auto eat = [&](std::string_view s) {
    for (char c : s) {
      h ^= static_cast<unsigned char>(c);
      h *= 0x100000001b3u;
    }
  };
  for (const auto& [name, bytes] : files) {
    eat(name);
    eat(std::string_view("\0", 1));
    eat(bytes);
    eat(std::string_view("\0", 1));
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char text[32];
  std::snprintf(text, sizeof text, "%016" PRIx64, v);
  return text;
}

mode_t umask_now() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

mode_t mode_of(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_mode & 07777;
}

// The small dataset whose bytes the writer made before it wrote through a temporary folder
// (hash and sizes taken from that writer's output, made again when the builtin models gained
// their designs and variants).
SynthOptions small_options() {
  SynthOptions options;
  options.images = 3;
  options.seed = 7;
  options.width = 160;
  options.height = 120;
  options.scene.min_objects = 1;
  options.scene.max_objects = 3;
  options.urdf = true;
  options.threads = 2;
  return options;
}
constexpr std::uint64_t kSmallHash = 0xb4bfc1cd1dc5b736u;

void expect_small_dataset(const fs::path& out) {
  const auto files = folder_bytes(out);
  const std::map<std::string, std::size_t> sizes = {
      {"Annotations/00001.xml", 449}, {"Annotations/00002.xml", 1065},
      {"Annotations/00003.xml", 448}, {"Grasps/00001.txt", 78},
      {"Grasps/00002.txt", 163},      {"Grasps/00003.txt", 78},
      {"ImageSets/Main/test.txt", 0}, {"ImageSets/Main/trainval.txt", 18},
      {"JPEGImages/00001.jpg", 5429}, {"JPEGImages/00002.jpg", 3493},
      {"JPEGImages/00003.jpg", 4198}, {"Scenes/00001.camera.json", 462},
      {"Scenes/00001.urdf", 4549},    {"Scenes/00002.camera.json", 470},
      {"Scenes/00002.urdf", 7176},    {"Scenes/00003.camera.json", 470},
      {"Scenes/00003.urdf", 4044},    {"classes.txt", 246}};
  std::map<std::string, std::size_t> got;
  for (const auto& [name, bytes] : files) got[name] = bytes.size();
  EXPECT_EQ(got, sizes);
  EXPECT_EQ(hex(folder_hash(files)), hex(kSmallHash));
}

// The lowest point of a model's parts at `pose` (world z).
double lowest_point(const ObjectModel& model, const Eigen::Isometry3d& pose) {
  double low = 1e9;
  for (const Part& p : model.parts) {
    const Eigen::Isometry3d w = pose * p.pose;
    const Eigen::Vector3d c = w.translation();
    const Eigen::Matrix3d r = w.linear();
    double reach = 0;  // how far the part reaches below its centre
    if (p.shape == Shape::box) {
      for (int k = 0; k < 3; ++k) reach += std::abs(r(2, k)) * p.size[k] / 2;
    } else if (p.shape == Shape::cylinder) {
      const double az = std::abs(r(2, 2));
      reach = az * p.size.z() / 2 + std::sqrt(std::max(0.0, 1 - az * az)) * p.size.x();
    } else {
      reach = p.size.x();
    }
    low = std::min(low, c.z() - reach);
  }
  return low;
}

// The pairs (upper, lower) of a scene in contact from above, in a simulation of its poses.
std::vector<std::pair<int, int>> contacts_of(const Scene& scene) {
  Simulation sim;
  for (const PlacedObject& o : scene.objects) {
    sim.add(composer().library()[static_cast<std::size_t>(o.model)], o.pose());
  }
  return sim.contacts_from_above();
}

TEST(SynthScenes, PilesSettleAndTheirRelationsAreThePhysicalSupports) {
  const SceneComposer& sc = composer();
  std::mt19937_64 rng(11);
  const SceneOptions options;
  int stacked = 0, two_parents = 0, ok = 0;
  for (int round = 0; round < 40; ++round) {
    const int count = 2 + round % 5;
    const Composed c = sc.compose(rng, count, options);
    if (c.status != ComposeStatus::ok) continue;
    ++ok;
    const Scene& scene = c.scene;
    ASSERT_EQ(static_cast<int>(scene.objects.size()), count);
    EXPECT_GT(c.settle_steps, 0);
    const auto contacts = contacts_of(scene);
    for (int a = 0; a < count; ++a) {
      const PlacedObject& o = scene.objects[a];
      // Never sunk into the table (by more than the contact margins).
      EXPECT_GT(lowest_point(sc.library()[o.model], o.pose()), -0.002)
          << "scene " << round << " object " << a;
      if (o.supports.size() >= 2) ++two_parents;
      if (!o.supports.empty()) ++stacked;
      // Every support touches it from below.
      for (int s : o.supports) {
        EXPECT_NE(std::find(contacts.begin(), contacts.end(), std::make_pair(a, s)), contacts.end())
            << "scene " << round << ": " << a << " on " << s;
      }
    }
    // The relations are what the support test says of the settled poses, again.
    const SupportTest again = sc.supports(scene, options.physics);
    for (int a = 0; a < count; ++a) EXPECT_EQ(again.supports[a], scene.objects[a].supports);
  }
  EXPECT_GE(ok, 36);  // most piles settle at the first draw
  EXPECT_GT(stacked, 40);
  EXPECT_GT(two_parents, 0);
}

TEST(SynthScenes, ComposingIsDeterministic) {
  std::mt19937_64 a(5), b(5);
  const Composed x = composer().compose(a, 5, SceneOptions{});
  const Composed y = composer().compose(b, 5, SceneOptions{});
  EXPECT_EQ(x.scene, y.scene);
  EXPECT_EQ(x.settle_steps, y.settle_steps);
  EXPECT_EQ(a(), b());
}

TEST(SynthImages, InvariantsOverManyImages) {
  SynthOptions options;
  options.seed = 5;
  options.scene.max_objects = 6;
  int image_only_overlaps = 0, difficult = 0, two_parents = 0;
  for (std::size_t k = 0; k < 60; ++k) {
    const SynthImage im = synthesize_image(composer(), options, k);
    const Annotation& a = im.annotation;
    ASSERT_EQ(a.objects.size(), im.scene.objects.size());
    ASSERT_GE(a.objects.size(), 2u);
    ASSERT_LE(a.objects.size(), 6u);
    EXPECT_EQ(a.size, (ImageSize{640, 480, 3}));
    EXPECT_TRUE(find_cycle(a).empty());
    EXPECT_FALSE(im.jpeg.empty());
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      const Object& o = a.objects[i];
      EXPECT_EQ(o.index, static_cast<int>(i) + 1);
      EXPECT_GE(o.box.xmin, 1);
      EXPECT_GE(o.box.ymin, 1);
      EXPECT_LE(o.box.xmax, 640);
      EXPECT_LE(o.box.ymax, 480);
      EXPECT_LE(o.box.xmin, o.box.xmax);
      EXPECT_LE(o.box.ymin, o.box.ymax);
      EXPECT_EQ(o.difficult, im.visible_fraction[i] < 0.25);
      difficult += o.difficult ? 1 : 0;
      two_parents += o.parents.size() >= 2 ? 1 : 0;
      // Both sides of every relation, and the relations are the scene's supports.
      for (int p : o.parents) {
        const Object* parent = a.find(p);
        ASSERT_NE(parent, nullptr);
        EXPECT_EQ(std::count(parent->children.begin(), parent->children.end(), o.index), 1);
        const auto& supports = im.scene.objects[i].supports;
        EXPECT_NE(std::find(supports.begin(), supports.end(), p - 1), supports.end());
      }
      for (int c : o.children) {
        const Object* child = a.find(c);
        ASSERT_NE(child, nullptr);
        EXPECT_EQ(std::count(child->parents.begin(), child->parents.end(), o.index), 1);
      }
    }
    // Every object has a grasp, and every grasp lies within its object's pixels (plain image
    // coordinates: [xmin - 1, xmax] for a 1-based box).
    std::set<int> grasped;
    for (const Grasp& g : im.grasps) {
      const Object* o = a.find(g.object_index);
      ASSERT_NE(o, nullptr);
      grasped.insert(g.object_index);
      EXPECT_TRUE(grasp_inside(g, o->box));
      for (const Point& p : g.corners) {
        EXPECT_GE(p.x, o->box.xmin - 1);
        EXPECT_LE(p.x, o->box.xmax);
        EXPECT_GE(p.y, o->box.ymin - 1);
        EXPECT_LE(p.y, o->box.ymax);
      }
    }
    EXPECT_EQ(grasped.size(), a.objects.size());
    // Overlap in the image only: boxes that overlap between objects with no relation.
    const RelationGraph g = build_relation_graph(a);
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      for (std::size_t j = i + 1; j < a.objects.size(); ++j) {
        const Box& x = a.objects[i].box;
        const Box& y = a.objects[j].box;
        const bool boxes_overlap = std::min(x.xmax, y.xmax) > std::max(x.xmin, y.xmin) &&
                                   std::min(x.ymax, y.ymax) > std::max(x.ymin, y.ymin);
        if (boxes_overlap && g.at(i, j) == Relation::none) ++image_only_overlaps;
      }
    }
  }
  EXPECT_GT(image_only_overlaps, 20);
  EXPECT_GT(two_parents, 3);
  EXPECT_GT(difficult, 0);
}

TEST(SynthImages, EveryObjectCountIsAsLikelyAndLargeScenesSucceed) {
  SynthOptions options;
  options.seed = 8;
  options.width = 320;
  options.height = 240;
  std::map<std::size_t, int> per_count;
  const int images = 120;
  for (int k = 0; k < images; ++k) {
    ++per_count[synthesize_image(composer(), options, static_cast<std::size_t>(k))
                    .annotation.objects.size()];
  }
  // 2 to 5 objects, each about a quarter of the images (a redrawn scene keeps its count).
  ASSERT_EQ(per_count.size(), 4u);
  for (const auto& [count, n] : per_count) {
    EXPECT_GE(count, 2u);
    EXPECT_LE(count, 5u);
    EXPECT_NEAR(static_cast<double>(n) / images, 0.25, 0.12) << count << " objects";
  }
  options.scene.min_objects = options.scene.max_objects = 15;
  options.width = 640;
  options.height = 480;
  for (std::size_t k = 0; k < 2; ++k) {
    const SynthImage im = synthesize_image(composer(), options, k);
    EXPECT_EQ(im.annotation.objects.size(), 15u);
    EXPECT_EQ(im.scene.objects.size(), 15u);
  }
}

TEST(SynthImages, DeterministicPerImage) {
  SynthOptions options;
  options.seed = 99;
  const SynthImage a = synthesize_image(composer(), options, 17);
  const SynthImage b = synthesize_image(composer(), options, 17);
  EXPECT_EQ(a.jpeg, b.jpeg);
  EXPECT_EQ(a.annotation, b.annotation);
  EXPECT_EQ(a.grasps, b.grasps);
  options.seed = 100;
  EXPECT_NE(synthesize_image(composer(), options, 17).jpeg, a.jpeg);
  EXPECT_EQ(synth_id(0, 10), "00001");
  EXPECT_EQ(synth_id(99999, 100000), "100000");
  EXPECT_EQ(synth_id(0, 100000), "000001");
}

// A scene URDF read back with urdfdom: each object link as a model (its collisions, its
// inertial) at its joint's origin.
struct UrdfBody {
  ObjectModel model;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

Eigen::Isometry3d urdf_pose(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

std::vector<UrdfBody> bodies_of_scene_urdf(const std::string& text) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(text);
  std::vector<UrdfBody> out;
  if (!urdf) return out;
  for (const auto& [name, joint] : urdf->joints_) {
    if (joint->child_link_name.rfind("object_", 0) != 0) continue;
    const urdf::LinkConstSharedPtr link = urdf->getLink(joint->child_link_name);
    UrdfBody b;
    b.pose = urdf_pose(joint->parent_to_joint_origin_transform);
    b.model.class_name = name;
    b.model.source = name;
    b.model.mass = link->inertial->mass;
    b.model.com = urdf_pose(link->inertial->origin).translation();
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      Part p;
      p.pose = urdf_pose(c->origin);
      double reach = 0;
      if (c->geometry->type == urdf::Geometry::BOX) {
        const auto& d = std::static_pointer_cast<urdf::Box>(c->geometry)->dim;
        p.shape = Shape::box;
        p.size = Eigen::Vector3d(d.x, d.y, d.z);
        reach = p.size.norm() / 2;
      } else if (c->geometry->type == urdf::Geometry::CYLINDER) {
        const auto g = std::static_pointer_cast<urdf::Cylinder>(c->geometry);
        p.shape = Shape::cylinder;
        p.size = Eigen::Vector3d(g->radius, g->radius, g->length);
        reach = std::hypot(g->radius, g->length / 2);
      } else {
        const auto g = std::static_pointer_cast<urdf::Sphere>(c->geometry);
        p.shape = Shape::sphere;
        p.size = Eigen::Vector3d::Constant(g->radius);
        reach = g->radius;
      }
      b.model.bounds.extend(p.pose.translation() - Eigen::Vector3d::Constant(reach));
      b.model.bounds.extend(p.pose.translation() + Eigen::Vector3d::Constant(reach));
      b.model.parts.push_back(p);
    }
    out.push_back(std::move(b));
  }
  return out;
}

TEST(SynthDataset, AnExportedSceneStaysPutInASimulatorBuiltFromItsUrdf) {
  testing::TempDir dir;
  SynthOptions options;
  options.images = 8;
  options.seed = 21;
  options.urdf = true;
  synthesize_dataset(dir / "ds", options);
  const Dataset ds = load_dataset(dir / "ds");
  for (const std::string& id : ds.ids) {
    const std::vector<UrdfBody> bodies =
        bodies_of_scene_urdf(read_file(dir / "ds" / "Scenes" / (id + ".urdf")));
    const Annotation a = read_annotation(annotation_path(dir / "ds", id));
    ASSERT_EQ(bodies.size(), a.objects.size()) << id;
    Simulation sim;
    for (const UrdfBody& b : bodies) {
      ASSERT_FALSE(b.model.parts.empty()) << id;  // collisions are there
      sim.add(b.model, b.pose);
    }
    sim.run(1.0);
    for (int k = 0; k < sim.size(); ++k) {
      const Motion m = motion_between(bodies[k].model, bodies[k].pose, sim.pose(k));
      EXPECT_LE(m.distance, 0.005) << id << " " << bodies[k].model.class_name;
    }
  }
}

TEST(SynthDataset, ByteIdenticalWhateverTheThreadsAndValid) {
  testing::TempDir dir;
  SynthOptions options;
  options.images = 30;
  options.seed = 3;
  options.urdf = true;
  options.threads = 1;
  const SynthSummary one = synthesize_dataset(dir / "one", options);
  options.threads = 2;
  const SynthSummary two = synthesize_dataset(dir / "two", options);
  EXPECT_EQ(one.objects, two.objects);
  const auto a = folder_bytes(dir / "one");
  const auto b = folder_bytes(dir / "two");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);
  // 30 annotations, images, grasp files, URDF scenes and cameras, 2 splits, classes.txt.
  EXPECT_EQ(a.size(), 30u * 5 + 3);
  EXPECT_EQ(read_image_set(image_set_path(dir / "one", "test")).size(), 3u);
  EXPECT_EQ(read_image_set(image_set_path(dir / "one", "trainval")).size(), 27u);

  const validators::ValidationReport report = validators::validate_dataset(dir / "one", {});
  for (const auto& f : report.findings) ADD_FAILURE() << validators::format_finding(f);
  EXPECT_EQ(report.annotations, 30u);

  // Every scene is a URDF that urdfdom and check_urdf accept, with one link per object.
  const Dataset ds = load_dataset(dir / "one");
  for (std::size_t k = 0; k < ds.ids.size(); ++k) {
    const fs::path urdf = dir / "one" / "Scenes" / (ds.ids[k] + ".urdf");
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(read_file(urdf));
    ASSERT_NE(model, nullptr) << urdf;
    EXPECT_EQ(model->links_.size(), ds.annotations[k].objects.size() + 2);
    if (k < 3) {
      const std::string cmd = "check_urdf '" + urdf.string() + "' >/dev/null 2>&1";
      EXPECT_EQ(std::system(cmd.c_str()), 0) << urdf;
    }
  }
}

TEST(SynthDataset, ANewClassOfObjectsIsInClassesTxtAndValidates) {
  testing::TempDir dir;
  testing::write_text(
      dir / "objects" / "spoon.urdf",
      "<robot name=\"Spoon\"><link name=\"bowl\"><visual><geometry><box size=\"0.15 0.04 "
      "0.02\"/></geometry><material name=\"steel\"><color rgba=\"0.7 0.7 0.7 1\"/></material>"
      "</visual><inertial><mass value=\"0.05\"/><inertia ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"1e-5\" iyz=\"0\" izz=\"1e-5\"/></inertial></link></robot>");
  SynthOptions options;
  options.images = 40;
  options.seed = 5;
  options.objects = dir / "objects";
  const SynthSummary summary = synthesize_dataset(dir / "out", options);
  EXPECT_EQ(summary.new_classes, std::vector<std::string>{"Spoon"});
  std::vector<std::string> expected = vmrd_classes();
  expected.push_back("Spoon");
  EXPECT_EQ(read_class_file(dir / "out" / "classes.txt"), expected);
  const Dataset ds = load_dataset(dir / "out");
  std::size_t spoons = 0;
  for (const Annotation& a : ds.annotations) {
    for (const Object& o : a.objects) spoons += o.name == "Spoon" ? 1 : 0;
  }
  EXPECT_GT(spoons, 0u);
  const validators::ValidationReport report = validators::validate_dataset(dir / "out", {});
  for (const auto& f : report.findings) ADD_FAILURE() << validators::format_finding(f);
  EXPECT_EQ(report.annotations, 40u);
}

TEST(SynthDataset, RefusesBadOptionsAndNonEmptyFolders) {
  testing::TempDir dir;
  testing::write_text(dir / "out" / "x.txt", "keep me");
  SynthOptions options;
  options.images = 2;
  try {
    synthesize_dataset(dir / "out", options);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "out").string() +
                                         ": folder exists and is not empty (use --force to "
                                         "write into it)");
  }
  EXPECT_EQ(read_file(dir / "out" / "x.txt"), "keep me");
  options.scene.min_objects = 4;
  options.scene.max_objects = 3;
  EXPECT_THROW(synthesize_dataset(dir / "new", options), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "new"));
}

TEST(SynthDataset, AGoodRunWritesTheSameBytesAsBefore) {
  testing::TempDir dir;
  // A new folder (and its missing parents), with the modes a new folder and file get.
  const SynthSummary s = synthesize_dataset(dir / "a" / "b" / "out", small_options());
  EXPECT_EQ(s.images, 3u);
  EXPECT_TRUE(s.notes.empty());
  expect_small_dataset(dir / "a" / "b" / "out");
  EXPECT_EQ(mode_of(dir / "a" / "b" / "out"), 0777 & ~umask_now());
  EXPECT_EQ(mode_of(dir / "a" / "b" / "out" / "Annotations"), 0777 & ~umask_now());
  EXPECT_EQ(mode_of(dir / "a" / "b" / "out" / "classes.txt"), 0666 & ~umask_now());
  EXPECT_EQ(names_in(dir / "a" / "b"), std::vector<std::string>{"out"});  // no temporary left
  // One thread: the same bytes.
  SynthOptions one = small_options();
  one.threads = 1;
  synthesize_dataset(dir / "one", one);
  expect_small_dataset(dir / "one");

  // An existing empty folder stays that folder (its mode, its inode), now holding the dataset.
  fs::create_directory(dir / "empty");
  ::chmod((dir / "empty").c_str(), 0750);
  struct stat before {};
  ASSERT_EQ(::stat((dir / "empty").c_str(), &before), 0);
  synthesize_dataset(dir / "empty", small_options());
  expect_small_dataset(dir / "empty");
  struct stat after {};
  ASSERT_EQ(::stat((dir / "empty").c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);
  EXPECT_EQ(after.st_mode & 07777, 0750u);

  // --force into a non-empty folder: as writing in place did, other files stay, files of the
  // same name are replaced (keeping their mode).
  testing::write_text(dir / "full" / "notes.txt", "keep me");
  testing::write_text(dir / "full" / "Annotations" / "00002.xml", "old");
  testing::write_text(dir / "full" / "Annotations" / "00099.xml", "other");
  ::chmod((dir / "full" / "Annotations" / "00002.xml").c_str(), 0600);
  SynthOptions force = small_options();
  force.force = true;
  synthesize_dataset(dir / "full", force);
  auto files = folder_bytes(dir / "full");
  EXPECT_EQ(files["notes.txt"], "keep me");
  EXPECT_EQ(files["Annotations/00099.xml"], "other");
  files.erase("notes.txt");
  files.erase("Annotations/00099.xml");
  EXPECT_EQ(hex(folder_hash(files)), hex(kSmallHash));
  EXPECT_EQ(mode_of(dir / "full" / "Annotations" / "00002.xml"), 0600u);
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"a", "empty", "full", "one"}));
}

TEST(SynthDataset, ARunThatFailsMidwayLeavesNothing) {
  testing::TempDir dir;
  // An exception in a worker thread, after some images were written (64 images: two threads).
  SynthOptions options;
  options.images = 64;
  options.seed = 3;
  options.width = 160;
  options.height = 120;
  options.threads = 2;
  std::atomic<int> calls{0};
  options.cancelled = [&] {
    if (++calls >= 12) throw std::runtime_error("disk on fire");
    return false;
  };
  try {
    synthesize_dataset(dir / "out", options);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "disk on fire");
  }
  EXPECT_GE(calls.load(), 12);
  EXPECT_TRUE(names_in(dir.path()).empty());  // no OUT, no temporary

  // Cancelled (the command's Ctrl-C): vmrd::Cancelled, and an existing empty OUT stays empty.
  fs::create_directory(dir / "empty");
  calls = 0;
  options.cancelled = [&] { return ++calls > 5; };
  EXPECT_THROW(synthesize_dataset(dir / "empty", options), Cancelled);
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"empty"});
  EXPECT_TRUE(fs::is_empty(dir / "empty"));

  // A scene that cannot be made (8 objects in 64x64 pixels) fails some images and not others:
  // nothing is left either, not even the missing parents of OUT.
  options = SynthOptions{};
  options.images = 5;
  options.seed = 1;
  options.width = options.height = 64;
  options.scene.min_objects = options.scene.max_objects = 8;
  options.threads = 1;
  try {
    synthesize_dataset(dir / "new" / "out", options);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "synth: image 2: no scene of 8 objects with every object visible after 40 tries");
  }
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"empty"});
}

TEST(SynthDataset, ATemporaryLeftBehindIsRemovedOrSaidToBeThere) {
  testing::TempDir dir;
  // A run that died (its lock is gone) left a temporary: removed, and said.
  testing::write_text(dir / ".out.synth-tmp.Ab12cD" / "Annotations" / "00001.xml", "half");
  // Something of that name that is not a folder: left alone, and said.
  testing::write_text(dir / ".out.synth-tmp.zzzzzz", "not ours");
  const SynthSummary s = synthesize_dataset(dir / "out", small_options());
  EXPECT_EQ(s.notes,
            (std::vector<std::string>{"removed " + (dir / ".out.synth-tmp.Ab12cD").string() +
                                          ", left by a run that did not finish",
                                      (dir / ".out.synth-tmp.zzzzzz").string() +
                                          " is there and was left alone: not a folder"}));
  expect_small_dataset(dir / "out");
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{".out.synth-tmp.zzzzzz", "out"}));

  // A temporary whose run is alive (it holds the lock): another run is writing OUT; refused,
  // and the live run's folder is untouched.
  testing::write_text(dir / ".next.convert-tmp.q1w2e3" / "classes.txt", "busy");
  const int fd = ::open((dir / ".next.convert-tmp.q1w2e3").c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  try {
    synthesize_dataset(dir / "next", small_options());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "next").string() + ": another run is writing it (" +
                                         (dir / ".next.convert-tmp.q1w2e3").string() +
                                         " is in use)");
  }
  ::close(fd);
  EXPECT_EQ(read_file(dir / ".next.convert-tmp.q1w2e3" / "classes.txt"), "busy");
  EXPECT_FALSE(fs::exists(dir / "next"));
  // Once that run has ended, its folder goes.
  synthesize_dataset(dir / "next", small_options());
  EXPECT_FALSE(fs::exists(dir / ".next.convert-tmp.q1w2e3"));
  expect_small_dataset(dir / "next");
}

}  // namespace
}  // namespace vmrd

// Table-top scenes for synthetic data: object models dropped in turn onto the table and onto one
// another in a physics simulation, the pile left to settle, and the relations derived by physics
// (docs/synthetic-data.md, "Scenes").
//
// World frame: metres, z up, the table top is the plane z = 0. An object's supports are the
// objects whose removal makes it move (vmrd/scene/physics.hpp, physical_supports): its parents
// in VMRD's sense (its <father>); nothing else is a relation.
#pragma once

#include <Eigen/Geometry>

#include <random>
#include <string>
#include <vector>

#include "vmrd/scene/object_model.hpp"
#include "vmrd/scene/physics.hpp"

namespace vmrd {

struct PlacedObject {
  int model = -1;                                          // position in the model library
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // of the object frame's origin, world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // object frame -> world
  std::vector<int> supports;  // positions in Scene::objects of what it rests on; empty: the table
  Eigen::Isometry3d pose() const;  // object frame -> world
  bool operator==(const PlacedObject&) const = default;
};

struct Scene {
  std::vector<PlacedObject> objects;  // in dropping order
  bool operator==(const Scene&) const = default;
};

struct SceneOptions {
  int min_objects = 2;
  int max_objects = 5;
  // Where objects are dropped: a drop aims at an object already down with `stack_chance` (one with
  // a larger top more likely), at the
  // gap between two with `bridge_chance`, else anywhere in a disc of radius
  // pile_radius * sqrt(objects) around the pile's centre.
  double pile_radius = 0.04;
  double stack_chance = 0.8;
  double bridge_chance = 0.1;
  // Chance that one object of a scene of two or more is one that can carry others (a flat top of
  // 7 x 7 cm or more: a box, a notebook, a towel); the others are of any class, each as likely.
  double carrier_chance = 0.6;
  double max_tilt = 0.15;        // rad: an object is dropped in its natural pose tilted up to this
  double drop_gap = 0.004;       // m: released this far above what lies under it
  double max_settle_time = 3.0;  // s simulated per drop before the scene counts as unsettled
  double still_motion = 0.005;   // m: a settled scene moves less than this when left alone
  PhysicsOptions physics;
};

// Why a composition failed, or ok.
enum class ComposeStatus { ok, unsettled, fell_off };

struct Composed {
  Scene scene;
  ComposeStatus status = ComposeStatus::ok;
  long long settle_steps = 0;    // time steps simulated while dropping
  long long relation_steps = 0;  // time steps simulated by the support test
  Motion still;                  // the support test's motion when nothing is removed
};

class SceneComposer {
 public:
  explicit SceneComposer(std::vector<ObjectModel> library);
  const std::vector<ObjectModel>& library() const { return library_; }

  // A scene of `count` objects of random models (each class as likely, then each model of the
  // class), dropped and settled, with its supports. Deterministic for a given generator state.
  Composed compose(std::mt19937_64& rng, int count, const SceneOptions& options) const;

  // The supports of each object of `scene` (its poses, settled) by the physical test.
  SupportTest supports(const Scene& scene, const PhysicsOptions& options) const;

 private:
  std::vector<ObjectModel> library_;
  std::vector<std::vector<int>> models_of_class_;  // by class, in order of first appearance
  std::vector<int> carriers_;                      // the models that can carry others
};

}  // namespace vmrd

// Table-top scenes for synthetic data: object models placed on a table and on each other, in
// physically plausible poses (docs/synthetic-data.md).
//
// World frame: metres, z up, the table top is the plane z = 0. An object stands in its model's
// natural pose (the object frame's z axis up), turned by a yaw about z. An object rests on the
// table or on one or two others, its supports; those are its parents in VMRD's sense (its
// <father>), and nothing else is a relation.
#pragma once

#include <Eigen/Geometry>

#include <random>
#include <vector>

#include "vmrd/scene/object_model.hpp"

namespace vmrd {

struct PlacedObject {
  int model = -1;                                      // position in the model library
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // of the object frame's origin, world
  double yaw = 0;                                      // radians about z
  std::vector<int> supports;       // positions in Scene::objects of what it rests on; empty: table
  Eigen::Isometry3d pose() const;  // object frame -> world
  bool operator==(const PlacedObject&) const = default;
};

struct Scene {
  std::vector<PlacedObject> objects;  // in placing order: supports come before what they carry
  bool operator==(const Scene&) const = default;
};

struct SceneOptions {
  int min_objects = 2;
  int max_objects = 5;
  double area_half_size = 0.2;  // objects are placed with their centre in |x|, |y| <= this
  double stack_chance = 0.5;    // chance that an object is put on another one
  double bridge_chance = 0.2;   // chance that a scene has an object lying across two others
  double touch_chance = 0.2;    // chance that an object is put against another, side by side
  double behind_chance = 0.15;  // chance that an object is put just behind another
  int attempts = 60;            // placements tried per object before giving up on it
};

// The geometry of a model that placing uses (object frame): its footprint (the bounds' xy
// rectangle), the flat faces on top that can carry something, and the faces it stands on.
struct ModelGeometry {
  std::vector<Eigen::Vector2d> footprint;                // convex, counter-clockwise
  std::vector<std::vector<Eigen::Vector2d>> top_faces;   // convex polygons at height `height`
  std::vector<std::vector<Eigen::Vector2d>> base_faces;  // convex polygons at height 0
  double height = 0;
  Eigen::Vector2d com_xy = Eigen::Vector2d::Zero();
};
ModelGeometry analyse_model(const ObjectModel& model);

class SceneComposer {
 public:
  explicit SceneComposer(std::vector<ObjectModel> library);
  const std::vector<ObjectModel>& library() const { return library_; }
  const ModelGeometry& geometry(int model) const { return geometry_[model]; }

  // A scene with min_objects..max_objects objects (fewer only when placing keeps failing; the
  // caller may try again). Deterministic for a given generator state.
  Scene compose(std::mt19937_64& rng, const SceneOptions& options) const;

  // Whether `child` physically rests on `parent` in `scene`: its base is at the height of the
  // parent's top and part of its base lies on the parent's top faces.
  bool rests_on(const Scene& scene, int child, int parent) const;

  // Whether the bounds of two objects overlap in volume (touching is not overlapping).
  bool overlap(const Scene& scene, int a, int b) const;

 private:
  std::vector<ObjectModel> library_;
  std::vector<ModelGeometry> geometry_;
  std::vector<std::vector<int>> models_of_class_;  // by class, in order of first appearance
};

// 2D helpers (exposed for tests): the signed area of a polygon, the intersection of two convex
// polygons, the convex hull of points, and whether a point lies in a convex polygon (boundary
// included, within `margin`).
double polygon_area(const std::vector<Eigen::Vector2d>& polygon);
std::vector<Eigen::Vector2d> convex_intersection(const std::vector<Eigen::Vector2d>& a,
                                                 const std::vector<Eigen::Vector2d>& b);
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);
bool inside_convex(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p,
                   double margin = 0);

}  // namespace vmrd

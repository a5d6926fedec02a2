// Rigid-body physics for synthetic scenes, on Bullet (docs/synthetic-data.md, "Physics").
//
// Each object is one rigid body: a compound collision shape of its model's parts (boxes,
// cylinders, spheres, as the visuals), the mass of its <inertial>s, its centre of mass there, and
// the inertia of its parts filled uniformly (the mass spread over the parts by volume).
// The table is a static slab whose top is the plane z = 0. World frame: metres, z up, gravity
// 9.81 m/s^2 down. Bullet stays inside the library: nothing here includes it.
//
// Determinism: a Simulation is single-threaded with a fixed time step and no random draws, so the
// same calls give the same poses, bit for bit, on any thread.
#pragma once

#include <Eigen/Geometry>

#include <memory>
#include <utility>
#include <vector>

#include "vmrd/scene/object_model.hpp"

namespace vmrd {

struct PhysicsOptions {
  double time_step = 1.0 / 240;  // seconds, fixed
  double friction = 0.8;         // objects and table
  double rolling_friction = 0.03;
  double restitution = 0.0;
  // At rest: over `rest_time` seconds, every body moved less than rest_speed x rest_time and
  // turned less than rest_spin x rest_time (the thresholds also put bodies to sleep).
  double rest_speed = 0.01;  // m/s
  double rest_spin = 0.15;   // rad/s
  double rest_time = 0.1;    // s
  // The support test (physical_supports): how long to simulate after a removal, and how far an
  // object must then have moved (its centre of mass, or turned) to count as having moved.
  double removal_time = 0.4;        // s
  double move_threshold = 0.005;    // m
  double turn_threshold = 0.087;    // rad (5 degrees)
  double contact_distance = 0.002;  // m: closer than this is in contact
  double contact_from_above = 0.5;  // the contact normal's z (cos 60 degrees) at least
  double table_half_size = 1.0;     // m: the table slab covers |x|, |y| <= this
};

// A world of bodies on the table.
class Simulation {
 public:
  explicit Simulation(const PhysicsOptions& options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Adds `model` with its object frame at `pose` (object frame -> world), at rest; its index.
  // The model must outlive the simulation.
  int add(const ObjectModel& model, const Eigen::Isometry3d& pose);
  // Takes body `k` out of the world (its index stays; it no longer collides or moves).
  void remove(int k);
  int size() const;

  // Advances by whole time steps covering `seconds`.
  void run(double seconds);
  // Steps until every body is at rest (options.rest_*, judged over windows of rest_time), or until
  // `max_seconds`; whether it came to rest.
  bool settle(double max_seconds);
  double simulated_seconds() const;
  long long steps() const;

  // The object frame of body k in the world.
  Eigen::Isometry3d pose(int k) const;
  // The world bounds of body k's collision shape.
  Eigen::AlignedBox3d bounds(int k) const;
  // The highest point of the bodies whose world bounds overlap `xy` (|x|, |y| ranges), or 0 (the
  // table) when none does.
  double top_over(const Eigen::AlignedBox2d& xy) const;
  // The pairs (upper, lower) of bodies in contact where the contact normal from lower to upper
  // is within 60 degrees of up (options.contact_from_above), sorted, without duplicates.
  std::vector<std::pair<int, int>> contacts_from_above();

 private:
  struct Body;
  struct World;
  std::unique_ptr<World> world_;
};

// How far an object moved between two poses: its centre of mass's distance, and the angle of the
// rotation between them.
struct Motion {
  double distance = 0;  // m
  double angle = 0;     // rad
};
Motion motion_between(const ObjectModel& model, const Eigen::Isometry3d& from,
                      const Eigen::Isometry3d& to);

// The result of the support test on a settled scene.
struct SupportTest {
  // supports[a]: the bodies that support body a (ascending); empty: it rests on the table alone.
  std::vector<std::vector<int>> supports;
  // The largest motion of any body when nothing is removed (a settled scene barely moves).
  Motion still;
  long long steps = 0;  // time steps simulated in all
};

// REGRAD's rule: B supports A when A is in contact with B from above and, with B removed (and
// nothing else changed), A moves more than options.move_threshold or turns more than
// options.turn_threshold at some time within options.removal_time (checked every 6 steps; a
// removal's simulation ends once everything on B has moved). Each removal is simulated in a fresh
// world built from `poses`, so the answer does not depend on the order of the tests.
SupportTest physical_supports(const std::vector<const ObjectModel*>& models,
                              const std::vector<Eigen::Isometry3d>& poses,
                              const PhysicsOptions& options);

// The inertia tensor of `model` about its centre of mass (object frame axes), its mass spread
// over its parts by volume: what the simulation and the scene URDF's <inertia> use.
Eigen::Matrix3d model_inertia(const ObjectModel& model);

}  // namespace vmrd

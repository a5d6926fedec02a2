// The scene physics on Bullet: one compound rigid body per object, a static table, fixed steps.
//
// Conventions the header leaves open: a body's frame is its principal frame (origin at the
// model's centre of mass, axes along the principal axes of model_inertia), so Bullet's diagonal
// inertia is exact; the collision margin of a part is 0.5 mm or a fifth of its smallest half
// extent, whichever is smaller (Bullet's default, 4 cm, would round a pen into a sausage); bodies
// sleep when slower than the rest thresholds, and continuous collision detection keeps thin
// objects (a card, paper) from passing through one another.
#include "vmrd/scene/physics.hpp"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vmrd {

namespace {

constexpr double kGravity = 9.81;
constexpr double kTableThickness = 0.05;
// Bullet works in units of 10 cm: its tolerances (contact breaking at 0.02 units, the solver's
// slop) suit objects of a few units, and ours are a few centimetres. Lengths are multiplied by
// this on the way in and divided on the way out; masses stay in kilograms.
constexpr double kScale = 10;

btScalar len(double metres) {
  return static_cast<btScalar>(metres * kScale);
}

// A length vector (a position, half extents) into Bullet's units.
btVector3 bt(const Eigen::Vector3d& v) {
  return {len(v.x()), len(v.y()), len(v.z())};
}

Eigen::Vector3d eig(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z()) / kScale;
}

btTransform bt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d r = t.linear();
  btMatrix3x3 m(static_cast<btScalar>(r(0, 0)), static_cast<btScalar>(r(0, 1)),
                static_cast<btScalar>(r(0, 2)), static_cast<btScalar>(r(1, 0)),
                static_cast<btScalar>(r(1, 1)), static_cast<btScalar>(r(1, 2)),
                static_cast<btScalar>(r(2, 0)), static_cast<btScalar>(r(2, 1)),
                static_cast<btScalar>(r(2, 2)));
  return btTransform(m, bt(Eigen::Vector3d(t.translation())));
}

Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& m = t.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = m[r][c];
  }
  out.translation() = eig(t.getOrigin());
  return out;
}

// The inertia of a solid part of mass m about its own centre, in its own axes.
Eigen::Matrix3d part_inertia(const Part& p, double m) {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  switch (p.shape) {
    case Shape::box: {
      const Eigen::Vector3d s = p.size.cwiseProduct(p.size);
      d = {s.y() + s.z(), s.x() + s.z(), s.x() + s.y()};
      d *= m / 12;
      break;
    }
    case Shape::cylinder: {
      const double r2 = p.size.x() * p.size.x(), h2 = p.size.z() * p.size.z();
      d = {m * (3 * r2 + h2) / 12, m * (3 * r2 + h2) / 12, m * r2 / 2};
      break;
    }
    case Shape::sphere:
      d = Eigen::Vector3d::Constant(0.4 * m * p.size.x() * p.size.x());
      break;
  }
  return d.asDiagonal();
}

std::unique_ptr<btCollisionShape> part_shape(const Part& p) {
  std::unique_ptr<btConvexInternalShape> s;
  double smallest = 0;
  switch (p.shape) {
    case Shape::box:
      s = std::make_unique<btBoxShape>(bt(Eigen::Vector3d(p.size / 2)));
      smallest = p.size.minCoeff() / 2;
      break;
    case Shape::cylinder:
      s = std::make_unique<btCylinderShapeZ>(
          btVector3(len(p.size.x()), len(p.size.x()), len(p.size.z() / 2)));
      smallest = std::min(p.size.x(), p.size.z() / 2);
      break;
    case Shape::sphere:
      return std::make_unique<btSphereShape>(len(p.size.x()));
  }
  s->setMargin(len(std::min(0.0005, smallest / 5)));
  return s;
}

}  // namespace

Eigen::Matrix3d model_inertia(const ObjectModel& model) {
  double volume = 0;
  for (const Part& p : model.parts) volume += part_volume(p);
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  if (volume <= 0) return inertia;
  for (const Part& p : model.parts) {
    const double m = model.mass * part_volume(p) / volume;
    const Eigen::Matrix3d r = p.pose.linear();
    const Eigen::Vector3d d = p.pose.translation() - model.com;
    inertia += r * part_inertia(p, m) * r.transpose() +
               m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return inertia;
}

Motion motion_between(const ObjectModel& model, const Eigen::Isometry3d& from,
                      const Eigen::Isometry3d& to) {
  Motion m;
  m.distance = (to * model.com - from * model.com).norm();
  m.angle = Eigen::AngleAxisd(from.linear().transpose() * to.linear()).angle();
  return m;
}

// Owns the shapes of one body.
struct Simulation::Body {
  std::vector<std::unique_ptr<btCollisionShape>> parts;
  std::unique_ptr<btCompoundShape> compound;
  std::unique_ptr<btRigidBody> rigid;
  Eigen::Isometry3d object_to_body = Eigen::Isometry3d::Identity();  // body frame in object frame
  bool removed = false;
};

struct Simulation::World {
  explicit World(const PhysicsOptions& o)
      : options(o),
        dispatcher(&configuration),
        dynamics(&dispatcher, &broadphase, &solver, &configuration) {
    dynamics.setGravity(btVector3(0, 0, len(-kGravity)));
    dynamics.getSolverInfo().m_numIterations = 20;
    // Friction along two cached directions: resting objects do not creep down slight slopes.
    dynamics.getSolverInfo().m_solverMode |=
        SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
    const double h = o.table_half_size;
    table_shape = std::make_unique<btBoxShape>(btVector3(len(h), len(h), len(kTableThickness / 2)));
    table_shape->setMargin(len(0.0005));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, table_shape.get());
    info.m_startWorldTransform.setOrigin(btVector3(0, 0, len(-kTableThickness / 2)));
    info.m_friction = static_cast<btScalar>(o.friction);
    info.m_rollingFriction = static_cast<btScalar>(o.rolling_friction);
    info.m_restitution = static_cast<btScalar>(o.restitution);
    table = std::make_unique<btRigidBody>(info);
    dynamics.addRigidBody(table.get());
  }
  ~World() {
    for (Body& b : bodies) {
      if (!b.removed) dynamics.removeRigidBody(b.rigid.get());
    }
    dynamics.removeRigidBody(table.get());
  }

  PhysicsOptions options;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld dynamics;
  std::unique_ptr<btBoxShape> table_shape;
  std::unique_ptr<btRigidBody> table;
  std::vector<Body> bodies;
  std::vector<const ObjectModel*> models;
  long long steps = 0;

  void step() {
    const auto dt = static_cast<btScalar>(options.time_step);
    dynamics.stepSimulation(dt, 1, dt);
    ++steps;
  }
};

Simulation::Simulation(const PhysicsOptions& options) : world_(std::make_unique<World>(options)) {
  if (!(options.time_step > 0)) throw std::invalid_argument("physics: time_step must be > 0");
}

Simulation::~Simulation() = default;

int Simulation::add(const ObjectModel& model, const Eigen::Isometry3d& pose) {
  if (model.parts.empty() || !(model.mass > 0)) {
    throw std::invalid_argument("physics: model " + model.source + " has no parts or no mass");
  }
  World& w = *world_;
  Body b;
  // The principal frame: at the centre of mass, along the inertia's eigenvectors.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(model_inertia(model));
  Eigen::Matrix3d axes = eigen.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  b.object_to_body.linear() = axes;
  b.object_to_body.translation() = model.com;
  const Eigen::Isometry3d body_from_object = b.object_to_body.inverse();
  b.compound = std::make_unique<btCompoundShape>(false, static_cast<int>(model.parts.size()));
  for (const Part& p : model.parts) {
    b.parts.push_back(part_shape(p));
    b.compound->addChildShape(bt(body_from_object * p.pose), b.parts.back().get());
  }
  // Inertia is mass x length^2: in Bullet's units, scaled twice.
  const Eigen::Vector3d moments = eigen.eigenvalues().cwiseMax(1e-12) * (kScale * kScale);
  btRigidBody::btRigidBodyConstructionInfo info(
      static_cast<btScalar>(model.mass), nullptr, b.compound.get(),
      btVector3(static_cast<btScalar>(moments.x()), static_cast<btScalar>(moments.y()),
                static_cast<btScalar>(moments.z())));
  info.m_startWorldTransform = bt(pose * b.object_to_body);
  info.m_friction = static_cast<btScalar>(w.options.friction);
  info.m_rollingFriction = static_cast<btScalar>(w.options.rolling_friction);
  info.m_spinningFriction = static_cast<btScalar>(w.options.rolling_friction);
  info.m_restitution = static_cast<btScalar>(w.options.restitution);
  info.m_linearSleepingThreshold = len(w.options.rest_speed);
  info.m_angularSleepingThreshold = static_cast<btScalar>(w.options.rest_spin);
  b.rigid = std::make_unique<btRigidBody>(info);
  const double thinnest = model.bounds.sizes().minCoeff();
  b.rigid->setCcdMotionThreshold(len(thinnest / 2));
  b.rigid->setCcdSweptSphereRadius(len(thinnest / 4));
  w.dynamics.addRigidBody(b.rigid.get());
  w.bodies.push_back(std::move(b));
  w.models.push_back(&model);
  return static_cast<int>(w.bodies.size()) - 1;
}

void Simulation::remove(int k) {
  Body& b = world_->bodies.at(static_cast<std::size_t>(k));
  if (b.removed) return;
  world_->dynamics.removeRigidBody(b.rigid.get());
  b.removed = true;
  // Whatever rested on it must notice.
  for (Body& other : world_->bodies) {
    if (!other.removed) other.rigid->activate(true);
  }
}

int Simulation::size() const {
  return static_cast<int>(world_->bodies.size());
}

void Simulation::run(double seconds) {
  const auto n = static_cast<long long>(std::ceil(seconds / world_->options.time_step - 1e-9));
  for (long long k = 0; k < n; ++k) world_->step();
}

bool Simulation::settle(double max_seconds) {
  World& w = *world_;
  const auto limit = static_cast<long long>(std::ceil(max_seconds / w.options.time_step));
  const auto window = std::max(1LL, std::llround(w.options.rest_time / w.options.time_step));
  // At rest: over a whole window, no body moved further than rest_speed or turned faster than
  // rest_spin would take it (contact jitter does not add up; sliding does).
  const double far = len(w.options.rest_speed * w.options.rest_time);
  const double turned = w.options.rest_spin * w.options.rest_time;
  std::vector<btTransform> start;
  for (long long k = 0; k < limit; ++k) {
    if (k % window == 0) {
      if (k > 0) {
        bool still = true;
        for (std::size_t b = 0; b < w.bodies.size() && still; ++b) {
          if (w.bodies[b].removed) continue;
          const btTransform& now = w.bodies[b].rigid->getWorldTransform();
          btQuaternion turn;
          (start[b].getBasis().transpose() * now.getBasis()).getRotation(turn);
          still =
              (now.getOrigin() - start[b].getOrigin()).length() <= far && turn.getAngle() <= turned;
        }
        if (still) return true;
      }
      start.clear();
      for (const Body& b : w.bodies) start.push_back(b.rigid->getWorldTransform());
    }
    w.step();
  }
  return false;
}

double Simulation::simulated_seconds() const {
  return static_cast<double>(world_->steps) * world_->options.time_step;
}

long long Simulation::steps() const {
  return world_->steps;
}

Eigen::Isometry3d Simulation::pose(int k) const {
  const Body& b = world_->bodies.at(static_cast<std::size_t>(k));
  return eig(b.rigid->getWorldTransform()) * b.object_to_body.inverse();
}

Eigen::AlignedBox3d Simulation::bounds(int k) const {
  const Body& b = world_->bodies.at(static_cast<std::size_t>(k));
  btVector3 lo, hi;
  b.compound->getAabb(b.rigid->getWorldTransform(), lo, hi);
  return {eig(lo), eig(hi)};
}

double Simulation::top_over(const Eigen::AlignedBox2d& xy) const {
  double top = 0;
  for (int k = 0; k < size(); ++k) {
    if (world_->bodies[static_cast<std::size_t>(k)].removed) continue;
    const Eigen::AlignedBox3d b = bounds(k);
    const Eigen::AlignedBox2d flat(b.min().head<2>(), b.max().head<2>());
    if (flat.intersects(xy)) top = std::max(top, b.max().z());
  }
  return top;
}

std::vector<std::pair<int, int>> Simulation::contacts_from_above() {
  World& w = *world_;
  w.dynamics.performDiscreteCollisionDetection();
  std::vector<std::pair<int, int>> out;
  auto index_of = [&](const btCollisionObject* o) {
    for (std::size_t k = 0; k < w.bodies.size(); ++k) {
      if (w.bodies[k].rigid.get() == o) return static_cast<int>(k);
    }
    return -1;  // the table
  };
  const int manifolds = w.dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = w.dispatcher.getManifoldByIndexInternal(m);
    const int a = index_of(manifold->getBody0()), b = index_of(manifold->getBody1());
    if (a < 0 || b < 0) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& pt = manifold->getContactPoint(c);
      if (pt.getDistance() > len(w.options.contact_distance)) continue;
      // The normal on B points from B towards A (body 0).
      const double nz = pt.m_normalWorldOnB.z();
      if (nz >= w.options.contact_from_above) out.emplace_back(a, b);
      if (nz <= -w.options.contact_from_above) out.emplace_back(b, a);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

SupportTest physical_supports(const std::vector<const ObjectModel*>& models,
                              const std::vector<Eigen::Isometry3d>& poses,
                              const PhysicsOptions& options) {
  if (models.size() != poses.size()) {
    throw std::invalid_argument("physics: as many poses as models needed");
  }
  const auto n = static_cast<int>(models.size());
  SupportTest test;
  test.supports.assign(models.size(), {});
  auto build = [&](Simulation& sim, int skip) {
    for (int k = 0; k < n; ++k) sim.add(*models[k], poses[k]);
    if (skip >= 0) sim.remove(skip);
  };
  auto largest = [&](const Simulation& sim, int k) {
    return motion_between(*models[k], poses[k], sim.pose(k));
  };
  std::vector<std::pair<int, int>> contacts;
  {
    Simulation still(options);
    build(still, -1);
    contacts = still.contacts_from_above();
    still.run(options.removal_time);
    for (int k = 0; k < n; ++k) {
      const Motion m = largest(still, k);
      test.still.distance = std::max(test.still.distance, m.distance);
      test.still.angle = std::max(test.still.angle, m.angle);
    }
    test.steps += still.steps();
  }
  std::vector<int> lowers;
  for (const auto& [upper, lower] : contacts) lowers.push_back(lower);
  std::sort(lowers.begin(), lowers.end());
  lowers.erase(std::unique(lowers.begin(), lowers.end()), lowers.end());
  // Checked every kCheckSteps steps: once every object on `lower` has moved, the answer is known
  // (something that falls passes 5 mm within about 30 ms).
  constexpr long long kCheckSteps = 6;
  const auto total =
      static_cast<long long>(std::ceil(options.removal_time / options.time_step - 1e-9));
  for (int lower : lowers) {
    Simulation sim(options);
    build(sim, lower);
    std::vector<int> uppers, moved;
    for (const auto& [upper, l] : contacts) {
      if (l == lower) uppers.push_back(upper);
    }
    for (long long done = 0; done < total && moved.size() < uppers.size();) {
      const long long n = std::min(kCheckSteps, total - done);
      sim.run(static_cast<double>(n) * options.time_step);
      done += n;
      for (int upper : uppers) {
        if (std::find(moved.begin(), moved.end(), upper) != moved.end()) continue;
        const Motion m = largest(sim, upper);
        if (m.distance > options.move_threshold || m.angle > options.turn_threshold) {
          moved.push_back(upper);
        }
      }
    }
    test.steps += sim.steps();
    for (int upper : moved) test.supports[upper].push_back(lower);
  }
  for (std::vector<int>& s : test.supports) std::sort(s.begin(), s.end());
  return test;
}

}  // namespace vmrd

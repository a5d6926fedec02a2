// Composing a scene: objects dropped one after another onto the table and the pile in a physics
// simulation, each left to come to rest before the next, then the supports found by removal.
//
// The scene's models are drawn first and dropped broadest first (with some randomness), as people
// pile things up. A drop aims at the top of an object already down (stack_chance), at the middle of
// two of them (bridge_chance: something long may come to lie across both), or anywhere in a disc
// around the pile's centre whose area grows with the number of objects, so that larger scenes are
// not buried deeper. The object is released at rest in its natural pose, turned by a random yaw and
// tilted a little, drop_gap above the highest thing under its footprint.
#include "vmrd/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "random.hpp"
#include "vmrd/classes.hpp"

namespace vmrd {

namespace {

using scene_random::pick;
using scene_random::uniform;

constexpr double kTwoPi = 2 * std::numbers::pi;
// The rendered table is at least 0.5 m across each way from its centre; an object whose centre
// ends further out than this has fallen off it.
constexpr double kTableReach = 0.45;
// A model whose flat tops offer this much (m^2, 7 x 7 cm) can carry others.
constexpr double kCarrierArea = 0.0049;

// The world bounds of `model` at `pose`.
Eigen::AlignedBox3d world_bounds(const ObjectModel& model, const Eigen::Isometry3d& pose) {
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c) {
    out.extend(pose * model.bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return out;
}

Eigen::Vector2d centre_xy(const Eigen::AlignedBox3d& b) {
  return b.center().head<2>();
}

// The area of the flat tops of a model in its natural pose (m^2): the upward faces of its boxes
// and upright cylinders within 2 mm of its highest point. What another object can rest on.
double top_area(const ObjectModel& model) {
  const double top = model.bounds.max().z();
  double area = 0;
  for (const Part& p : model.parts) {
    const Eigen::Matrix3d r = p.pose.linear();
    const double z = p.pose.translation().z();
    if (p.shape == Shape::box) {
      for (int k = 0; k < 3; ++k) {
        if (std::abs(std::abs(r(2, k)) - 1) > 1e-6) continue;
        if (std::abs(z + p.size[k] / 2 - top) > 0.002) continue;
        area += p.size[(k + 1) % 3] * p.size[(k + 2) % 3];
      }
    } else if (p.shape == Shape::cylinder && std::abs(std::abs(r(2, 2)) - 1) <= 1e-6 &&
               std::abs(z + p.size.z() / 2 - top) <= 0.002) {
      area += std::numbers::pi * p.size.x() * p.size.x();
    }
  }
  return area;
}

}  // namespace

Eigen::Isometry3d PlacedObject::pose() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation;
  t.translation() = position;
  return t;
}

SceneComposer::SceneComposer(std::vector<ObjectModel> library) : library_(std::move(library)) {
  std::vector<std::string> keys;
  for (std::size_t m = 0; m < library_.size(); ++m) {
    if (top_area(library_[m]) >= kCarrierArea) carriers_.push_back(static_cast<int>(m));
    const std::string key = class_key(library_[m].class_name);
    auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      models_of_class_.emplace_back();
      it = keys.end() - 1;
    }
    models_of_class_[it - keys.begin()].push_back(static_cast<int>(m));
  }
}

namespace {

// One composition in progress.
class Drop {
 public:
  Drop(const std::vector<ObjectModel>& library, std::mt19937_64& rng, int count,
       const SceneOptions& options)
      : library_(library),
        rng_(rng),
        options_(options),
        sim_(options.physics),
        radius_(options.pile_radius * std::sqrt(static_cast<double>(count))) {}

  // Drops `model`; false when the pile did not come to rest in time.
  bool drop(int model) {
    const ObjectModel& m = library_[model];
    const double yaw = uniform(rng_, 0, kTwoPi);
    const double tilt = uniform(rng_, 0, options_.max_tilt);
    const double tilt_towards = uniform(rng_, 0, kTwoPi);
    const Eigen::Vector3d tilt_axis(std::cos(tilt_towards), std::sin(tilt_towards), 0);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() =
        (Eigen::AngleAxisd(tilt, tilt_axis) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    // Aim the model's centre (of its bounds) at a point; release it above what lies there.
    const Eigen::AlignedBox3d local = world_bounds(m, pose);
    const Eigen::Vector2d aim = aim_point();
    pose.translation().head<2>() = aim - centre_xy(local);
    const Eigen::AlignedBox3d at_aim = world_bounds(m, pose);
    const double under =
        sim_.top_over(Eigen::AlignedBox2d(at_aim.min().head<2>(), at_aim.max().head<2>()));
    pose.translation().z() = under + options_.drop_gap - at_aim.min().z();
    sim_.add(m, pose);
    models_.push_back(model);
    return sim_.settle(options_.max_settle_time);
  }

  // Whether every object stayed on the table.
  bool on_table() const {
    for (int k = 0; k < sim_.size(); ++k) {
      const Eigen::Vector3d c = sim_.bounds(k).center();
      if (std::abs(c.x()) > kTableReach || std::abs(c.y()) > kTableReach || c.z() < -0.01) {
        return false;
      }
    }
    return true;
  }

  Scene scene() const {
    Scene s;
    for (int k = 0; k < sim_.size(); ++k) {
      PlacedObject o;
      o.model = models_[k];
      const Eigen::Isometry3d pose = sim_.pose(k);
      o.position = pose.translation();
      o.rotation = pose.linear();
      s.objects.push_back(std::move(o));
    }
    return s;
  }

  long long steps() const { return sim_.steps(); }

 private:
  // Where the next drop aims (xy): at an object down, between two, or in the pile's disc.
  Eigen::Vector2d aim_point() {
    const double r = uniform(rng_, 0, 1);
    const auto down = static_cast<std::size_t>(sim_.size());
    if (down >= 1 && r < options_.stack_chance) {
      // An object down, the more likely the more room its top offers.
      std::vector<double> room;
      for (std::size_t k = 0; k < down; ++k) {
        const Eigen::Vector3d size = sim_.bounds(static_cast<int>(k)).sizes();
        room.push_back(size.x() * size.y());
      }
      std::discrete_distribution<std::size_t> which(room.begin(), room.end());
      const Eigen::AlignedBox3d b = sim_.bounds(static_cast<int>(which(rng_)));
      const double spread = 0.15 * std::min(b.sizes().x(), b.sizes().y());
      std::normal_distribution<double> offset(0, spread);
      const double dx = offset(rng_);  // one draw a statement: argument order is unspecified
      const double dy = offset(rng_);
      return centre_xy(b) + Eigen::Vector2d(dx, dy);
    }
    if (down >= 2 && r < options_.stack_chance + options_.bridge_chance) {
      const std::size_t i = pick(rng_, down);
      std::size_t j = pick(rng_, down - 1);
      if (j >= i) ++j;
      return (centre_xy(sim_.bounds(static_cast<int>(i))) +
              centre_xy(sim_.bounds(static_cast<int>(j)))) /
             2;
    }
    const double a = uniform(rng_, 0, kTwoPi), d = radius_ * std::sqrt(uniform(rng_, 0, 1));
    return {d * std::cos(a), d * std::sin(a)};
  }

  const std::vector<ObjectModel>& library_;
  std::mt19937_64& rng_;
  const SceneOptions& options_;
  Simulation sim_;
  double radius_;
  std::vector<int> models_;
};

}  // namespace

Composed SceneComposer::compose(std::mt19937_64& rng, int count,
                                const SceneOptions& options) const {
  Composed out;
  if (library_.empty() || count < 1) return out;
  // The models first (the first, with carrier_chance, one that can carry others); then the broad
  // ones tend to go down first, as people pile things up: in order of footprint area, each scaled
  // by a random factor (log-normal, sigma 0.5).
  std::vector<std::pair<double, int>> order;
  std::normal_distribution<double> noise(0, 0.5);
  for (int k = 0; k < count; ++k) {
    const std::vector<int>& models = models_of_class_[pick(rng, models_of_class_.size())];
    int model = models[pick(rng, models.size())];
    if (k == 0 && count >= 2 && !carriers_.empty() &&
        std::uniform_real_distribution<double>(0, 1)(rng) < options.carrier_chance) {
      model = carriers_[pick(rng, carriers_.size())];
    }
    const Eigen::Vector3d size = library_[model].bounds.sizes();
    order.emplace_back(size.x() * size.y() * std::exp(noise(rng)), model);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  Drop drop(library_, rng, count, options);
  for (const auto& [key, model] : order) {
    if (!drop.drop(model)) {
      out.status = ComposeStatus::unsettled;
      out.settle_steps = drop.steps();
      return out;
    }
  }
  out.settle_steps = drop.steps();
  out.scene = drop.scene();
  if (!drop.on_table()) {
    out.status = ComposeStatus::fell_off;
    return out;
  }
  const SupportTest test = supports(out.scene, options.physics);
  out.relation_steps = test.steps;
  out.still = test.still;
  if (test.still.distance > options.still_motion) {
    out.status = ComposeStatus::unsettled;
    return out;
  }
  for (std::size_t k = 0; k < out.scene.objects.size(); ++k) {
    out.scene.objects[k].supports = test.supports[k];
  }
  return out;
}

SupportTest SceneComposer::supports(const Scene& scene, const PhysicsOptions& options) const {
  std::vector<const ObjectModel*> models;
  std::vector<Eigen::Isometry3d> poses;
  for (const PlacedObject& o : scene.objects) {
    models.push_back(&library_[static_cast<std::size_t>(o.model)]);
    poses.push_back(o.pose());
  }
  return physical_supports(models, poses, options);
}

}  // namespace vmrd

// The scene physics: bodies come to rest where they should, the support rule of REGRAD on the
// cases that define it, determinism, and a scene URDF that a simulator can load and that stays
// put.
#include "vmrd/scene/physics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vmrd {
namespace {

// A model of one part resting on z = 0, centred on x = y = 0.
ObjectModel one_part(Shape shape, const Eigen::Vector3d& size, double mass) {
  ObjectModel m;
  m.class_name = "box";
  m.source = "test";
  Part p;
  p.link = "base";
  p.shape = shape;
  p.size = size;
  const double height = shape == Shape::box        ? size.z()
                        : shape == Shape::cylinder ? size.z()
                                                   : 2 * size.x();
  p.pose.translation() = Eigen::Vector3d(0, 0, height / 2);
  m.parts = {p};
  m.mass = mass;
  m.com = p.pose.translation();
  const Eigen::Vector3d half = shape == Shape::box
                                   ? Eigen::Vector3d(size / 2)
                                   : Eigen::Vector3d(size.x(), size.x(), height / 2);
  m.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-half.x(), -half.y(), 0),
                                 Eigen::Vector3d(half.x(), half.y(), height));
  return m;
}

ObjectModel box(double x, double y, double z, double mass) {
  return one_part(Shape::box, {x, y, z}, mass);
}

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

TEST(Physics, VolumesOfTheThreeShapes) {
  EXPECT_DOUBLE_EQ(part_volume(box(0.1, 0.2, 0.3, 1).parts[0]), 0.1 * 0.2 * 0.3);
  EXPECT_DOUBLE_EQ(part_volume(one_part(Shape::cylinder, {0.05, 0.05, 0.2}, 1).parts[0]),
                   std::numbers::pi * 0.05 * 0.05 * 0.2);
  EXPECT_DOUBLE_EQ(part_volume(one_part(Shape::sphere, {0.03, 0.03, 0.03}, 1).parts[0]),
                   4.0 / 3.0 * std::numbers::pi * 0.03 * 0.03 * 0.03);
}

TEST(Physics, InertiaOfABoxAndACylinder) {
  const ObjectModel b = box(0.1, 0.2, 0.3, 6);
  const Eigen::Matrix3d i = model_inertia(b);
  EXPECT_NEAR(i(0, 0), 6.0 / 12 * (0.04 + 0.09), 1e-12);
  EXPECT_NEAR(i(1, 1), 6.0 / 12 * (0.01 + 0.09), 1e-12);
  EXPECT_NEAR(i(2, 2), 6.0 / 12 * (0.01 + 0.04), 1e-12);
  EXPECT_NEAR(i(0, 1), 0, 1e-12);
  const ObjectModel c = one_part(Shape::cylinder, {0.05, 0.05, 0.2}, 2);
  const Eigen::Matrix3d j = model_inertia(c);
  EXPECT_NEAR(j(2, 2), 2 * 0.05 * 0.05 / 2, 1e-12);
  EXPECT_NEAR(j(0, 0), 2 * (3 * 0.0025 + 0.04) / 12, 1e-12);
  // Two equal boxes side by side: the parallel-axis term about the common centre.
  ObjectModel two = box(0.1, 0.1, 0.1, 2);
  two.parts.push_back(two.parts[0]);
  two.parts[0].pose.translation().x() = -0.05;
  two.parts[1].pose.translation().x() = 0.05;
  const Eigen::Matrix3d k = model_inertia(two);
  EXPECT_NEAR(k(1, 1), 2 * (0.02 / 12) + 2 * 0.0025, 1e-12);
  EXPECT_NEAR(k(0, 0), 2 * (0.02 / 12), 1e-12);
}

TEST(Physics, ABoxDroppedComesToRestOnTheTable) {
  const ObjectModel b = box(0.1, 0.06, 0.04, 0.3);
  Simulation sim;
  const int k = sim.add(b, at(0.02, -0.03, 0.01, 0.4));
  EXPECT_TRUE(sim.settle(2.0));
  const Eigen::Isometry3d p = sim.pose(k);
  EXPECT_NEAR(p.translation().z(), 0, 0.0015);    // resting on z = 0 (within the margin)
  EXPECT_NEAR(p.translation().x(), 0.02, 0.002);  // straight down
  EXPECT_NEAR(p.translation().y(), -0.03, 0.002);
  EXPECT_LT(motion_between(b, at(0.02, -0.03, 0, 0.4), p).angle, 0.01);
  EXPECT_LT(sim.simulated_seconds(), 1.0);  // a 1 cm drop settles quickly
  EXPECT_NEAR(sim.bounds(k).max().z(), 0.04, 0.002);
  EXPECT_NEAR(sim.top_over({Eigen::Vector2d(0.0, -0.04), Eigen::Vector2d(0.03, -0.02)}), 0.04,
              0.002);
  EXPECT_EQ(sim.top_over({Eigen::Vector2d(0.3, 0.3), Eigen::Vector2d(0.4, 0.4)}), 0);
}

TEST(Physics, SameCallsGiveTheSamePosesBitForBit) {
  const ObjectModel b = box(0.08, 0.05, 0.03, 0.2);
  const ObjectModel c = one_part(Shape::cylinder, {0.03, 0.03, 0.09}, 0.15);
  auto run = [&] {
    Simulation sim;
    sim.add(b, at(0, 0, 0.001, 0.3));
    sim.settle(1);
    sim.add(c, at(0.01, 0.005, 0.035));
    sim.settle(2);
    return std::make_pair(sim.pose(0).matrix(), sim.pose(1).matrix());
  };
  const auto first = run();
  const auto second = run();
  EXPECT_EQ(first.first, second.first);
  EXPECT_EQ(first.second, second.second);
}

// Settles the bodies (models[k] at poses[k]) and runs the support test on the result.
SupportTest settled_supports(const std::vector<const ObjectModel*>& models,
                             const std::vector<Eigen::Isometry3d>& poses) {
  Simulation sim;
  for (std::size_t k = 0; k < models.size(); ++k) sim.add(*models[k], poses[k]);
  EXPECT_TRUE(sim.settle(3.0));
  std::vector<Eigen::Isometry3d> settled;
  for (int k = 0; k < sim.size(); ++k) settled.push_back(sim.pose(k));
  return physical_supports(models, settled, PhysicsOptions{});
}

TEST(PhysicalSupports, ACupOnABookRestsOnTheBook) {
  const ObjectModel book = box(0.22, 0.15, 0.03, 0.6);
  const ObjectModel cup = one_part(Shape::cylinder, {0.04, 0.04, 0.1}, 0.25);
  const SupportTest t = settled_supports({&book, &cup}, {at(0, 0, 0), at(0.02, 0.01, 0.0305)});
  EXPECT_EQ(t.supports, (std::vector<std::vector<int>>{{}, {0}}));
  EXPECT_LT(t.still.distance, 0.001);
  EXPECT_GT(t.steps, 0);
}

TEST(PhysicalSupports, TwoBoxesSideBySideAreNotRelated) {
  const ObjectModel a = box(0.1, 0.1, 0.06, 0.4);
  // Touching along x: a contact, but a sideways one.
  const SupportTest t = settled_supports({&a, &a}, {at(-0.05, 0, 0), at(0.05, 0, 0)});
  EXPECT_EQ(t.supports, (std::vector<std::vector<int>>{{}, {}}));
}

TEST(PhysicalSupports, APlankOnTwoBoxesHasTwoParents) {
  const ObjectModel block = box(0.06, 0.06, 0.05, 0.5);
  const ObjectModel plank = box(0.3, 0.06, 0.015, 0.3);
  const SupportTest t =
      settled_supports({&block, &block, &plank}, {at(-0.1, 0, 0), at(0.1, 0, 0), at(0, 0, 0.0505)});
  EXPECT_EQ(t.supports, (std::vector<std::vector<int>>{{}, {}, {0, 1}}));
}

TEST(PhysicalSupports, AContactWhoseRemovalMovesNothingIsNoRelation) {
  // A pen lying on the table with one end on a card 1 mm thick: the pen touches the card from
  // above, but without the card it drops by a millimetre at one end: it does not move.
  const ObjectModel card = box(0.08, 0.05, 0.001, 0.005);
  const ObjectModel pen = one_part(Shape::cylinder, {0.005, 0.005, 0.14}, 0.01);
  // The pen's frame has its base at the origin; turned to lie along x, its axis 0.2 mm above
  // its radius, from x = -0.07 to 0.07, the card under x = 0.02 .. 0.07.
  Eigen::Isometry3d pen_pose = Eigen::Isometry3d::Identity();
  pen_pose.translation() = Eigen::Vector3d(-0.07, 0, 0.0052);
  pen_pose.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
  const SupportTest t = settled_supports({&card, &pen}, {at(0.06, 0, 0), pen_pose});
  EXPECT_EQ(t.supports, (std::vector<std::vector<int>>{{}, {}}));
  // A book instead of the card: the relation.
  const ObjectModel book = box(0.08, 0.05, 0.03, 0.4);
  const ObjectModel small = box(0.04, 0.04, 0.04, 0.1);
  const SupportTest u = settled_supports({&book, &small}, {at(0, 0, 0), at(0, 0, 0.0305)});
  EXPECT_EQ(u.supports, (std::vector<std::vector<int>>{{}, {0}}));
}

}  // namespace
}  // namespace vmrd

// Procedural variants of the object models: every builtin model's variants differ from it in size
// and colour, stay normalised, valid and realistic bodies whose mass follows their volume, print
// bands and labels that share no face with the model, and are the same for the same seed.
#include "vmrd/scene/object_variants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "vmrd/classes.hpp"
#include "vmrd/scene/synth.hpp"

namespace vmrd {
namespace {

constexpr double kVariantExact = 1e-12;

// The parts a variant adds to its model: the printed band or label.
std::vector<const Part*> added_parts(const ObjectModel& variant, const ObjectModel& base) {
  std::vector<const Part*> out;
  for (std::size_t k = base.parts.size(); k < variant.parts.size(); ++k) {
    out.push_back(&variant.parts[k]);
  }
  return out;
}

bool same_geometry(const ObjectModel& a, const ObjectModel& b) {
  if (a.parts.size() != b.parts.size() || a.mass != b.mass || a.com != b.com) return false;
  for (std::size_t k = 0; k < a.parts.size(); ++k) {
    const Part &p = a.parts[k], &q = b.parts[k];
    if (p.size != q.size || p.color != q.color || !p.pose.isApprox(q.pose, 0) || p.link != q.link ||
        p.graspable != q.graspable || p.shape != q.shape) {
      return false;
    }
  }
  return true;
}

const std::vector<ObjectModel>& variant_library() {
  static const std::vector<ObjectModel> library = with_variants(builtin_object_models(), 3);
  return library;
}

TEST(ObjectVariants, EachBuiltinModelIsFollowedByItsVariants) {
  const std::vector<ObjectModel>& library = variant_library();
  ASSERT_EQ(library.size(), builtin_object_models().size() * 4);
  std::map<std::string, int> per_class;
  for (std::size_t m = 0; m < builtin_object_models().size(); ++m) {
    const ObjectModel& base = builtin_object_models()[m];
    EXPECT_EQ(library[4 * m].source, base.source);
    EXPECT_TRUE(same_geometry(library[4 * m], base));
    for (int k = 1; k <= 3; ++k) {
      const ObjectModel& v = library[4 * m + k];
      EXPECT_EQ(v.source, base.source + "#" + std::to_string(k));
      EXPECT_EQ(v.class_name, base.class_name);
    }
  }
  for (const ObjectModel& m : library) ++per_class[m.class_name];
  for (const std::string& c : vmrd_classes()) EXPECT_GE(per_class[c], 8) << c;
}

TEST(ObjectVariants, VariantsDifferInSizeAndColour) {
  const std::vector<ObjectModel>& library = variant_library();
  for (std::size_t m = 0; m < library.size(); m += 4) {
    const ObjectModel& base = library[m];
    SCOPED_TRACE(base.source);
    std::set<std::vector<double>> sizes{{base.bounds.sizes().x(), base.bounds.sizes().z()}};
    std::set<std::vector<double>> colours;
    const Eigen::Vector3d c = base.parts[0].color;
    colours.insert({c.x(), c.y(), c.z()});
    for (int k = 1; k <= 3; ++k) {
      const ObjectModel& v = library[m + k];
      sizes.insert({v.bounds.sizes().x(), v.bounds.sizes().z()});
      colours.insert({v.parts[0].color.x(), v.parts[0].color.y(), v.parts[0].color.z()});
    }
    EXPECT_EQ(sizes.size(), 4u);    // each variant has its own size
    EXPECT_GE(colours.size(), 3u);  // and mostly its own colour
  }
}

TEST(ObjectVariants, VariantsAreNormalisedValidAndRealistic) {
  for (const ObjectModel& v : variant_library()) {
    SCOPED_TRACE(v.source);
    EXPECT_NEAR(v.bounds.min().z(), 0, kVariantExact);
    EXPECT_NEAR(v.bounds.min().x() + v.bounds.max().x(), 0, kVariantExact);
    EXPECT_NEAR(v.bounds.min().y() + v.bounds.max().y(), 0, kVariantExact);
    Eigen::AlignedBox3d tight;
    for (const Part& part : v.parts) {
      tight.extend(part_bounds(part));
      EXPECT_GT(part.size.minCoeff(), 0);
      EXPECT_GE(part.color.minCoeff(), 0);
      EXPECT_LE(part.color.maxCoeff(), 1);
      EXPECT_NEAR(part.pose.linear().determinant(), 1, 1e-9);
      if (part.shape == Shape::cylinder) {
        EXPECT_EQ(part.size.x(), part.size.y());
      }
    }
    EXPECT_LT((tight.min() - v.bounds.min()).norm(), kVariantExact);
    EXPECT_LT((tight.max() - v.bounds.max()).norm(), kVariantExact);
    // As realistic as the designs (object_model_test.cpp).
    const Eigen::Vector3d size = v.bounds.sizes();
    EXPECT_GE(size.minCoeff(), 0.00005);
    EXPECT_LE(size.maxCoeff(), 0.60);
    EXPECT_GE(size.maxCoeff(), 0.02);
    EXPECT_GE(v.mass, 0.001);
    EXPECT_LE(v.mass, 3.0);
    double parts_volume = 0;
    for (const Part& part : v.parts) parts_volume += part_volume(part);
    EXPECT_GE(v.mass / parts_volume, 30.0);
    EXPECT_LE(v.mass / parts_volume, 9000.0);
    EXPECT_TRUE(v.bounds.contains(v.com)) << v.com.transpose();
  }
}

TEST(ObjectVariants, MassScalesWithVolumeAndTheCentreOfMassMovesWithTheGeometry) {
  const std::vector<ObjectModel>& library = variant_library();
  for (std::size_t m = 0; m < library.size(); m += 4) {
    const ObjectModel& base = library[m];
    for (int k = 1; k <= 3; ++k) {
      const ObjectModel& v = library[m + k];
      SCOPED_TRACE(v.source);
      double base_volume = 0, scaled_volume = 0, layer_mass = 0;
      for (std::size_t p = 0; p < base.parts.size(); ++p) {
        base_volume += part_volume(base.parts[p]);
        scaled_volume += part_volume(v.parts[p]);
      }
      Eigen::Vector3d layer_moment = Eigen::Vector3d::Zero();
      for (const Part* part : added_parts(v, base)) {
        layer_mass += 700 * part_volume(*part);
        layer_moment += 700 * part_volume(*part) * part->pose.translation();
      }
      const double body_mass = v.mass - layer_mass;
      EXPECT_NEAR(body_mass / base.mass, scaled_volume / base_volume, 1e-9);
      // The centre of mass keeps its place among the parts' centres, which the scale moves
      // exactly: relative to the box of the centres, scaled by as much as that box is.
      const Eigen::Vector3d body_com = (v.com * v.mass - layer_moment) / body_mass;
      Eigen::AlignedBox3d before, after;
      for (std::size_t p = 0; p < base.parts.size(); ++p) {
        before.extend(base.parts[p].pose.translation());
        after.extend(v.parts[p].pose.translation());
      }
      for (int i = 0; i < 3; ++i) {
        if (before.sizes()[i] < 1e-6) continue;
        const double ratio = after.sizes()[i] / before.sizes()[i];
        EXPECT_NEAR(body_com[i] - after.min()[i], ratio * (base.com[i] - before.min()[i]), 1e-9)
            << i;
        if (i == 1 && before.sizes().x() >= 1e-6) {
          EXPECT_NEAR(ratio, after.sizes().x() / before.sizes().x(), 1e-9);  // s along x and y
        }
      }
      EXPECT_GT(body_mass, 0);
    }
  }
}

TEST(ObjectVariants, BandsAndLabelsShareNoFaceAndKeepTheTop) {
  int bands = 0, labels = 0;
  const std::vector<ObjectModel>& library = variant_library();
  for (std::size_t m = 0; m < library.size(); m += 4) {
    const ObjectModel& base = library[m];
    for (int k = 1; k <= 3; ++k) {
      const ObjectModel& v = library[m + k];
      SCOPED_TRACE(v.source);
      const std::vector<const Part*> added = added_parts(v, base);
      ASSERT_LE(added.size(), 1u);
      if (added.empty()) continue;
      const Part& layer = *added[0];
      EXPECT_EQ(layer.link, "label_variant");
      EXPECT_FALSE(layer.graspable);
      const std::set<std::string> printed = {"bottle", "cans",     "cup",
                                             "box",    "notebook", "toothpaste"};
      EXPECT_TRUE(printed.count(v.class_name)) << v.class_name;
      // Below the top of the model and above its base: the faces that carry and the faces it
      // stands on are the design's.
      EXPECT_LT(part_bounds(layer).max().z(), v.bounds.max().z() - 1e-4);
      EXPECT_GT(part_bounds(layer).min().z(), 1e-4);
      // It stands out of the faces it covers: a band 0.6 mm out of every upright cylinder on
      // its axis that it meets, a label 0.4 mm out of a side of a box (and 0.1 mm into it).
      const Eigen::AlignedBox3d lb = part_bounds(layer);
      bool covers = false;
      for (std::size_t p = 0; p + 1 < v.parts.size(); ++p) {
        const Part& other = v.parts[p];
        const Eigen::AlignedBox3d pb = part_bounds(other);
        if (pb.max().z() < lb.min().z() || pb.min().z() > lb.max().z()) continue;
        if (layer.shape == Shape::cylinder) {
          if (other.shape != Shape::cylinder ||
              (other.pose.translation() - layer.pose.translation()).head<2>().norm() > 1e-9) {
            continue;
          }
          EXPECT_GE(layer.size.x() - other.size.x(), 0.0006 - 1e-12);
          covers = true;
        } else {
          for (int i = 0; i < 2; ++i) {
            covers = covers || std::abs(lb.max()[i] - pb.max()[i] - 0.0004) < 1e-9 ||
                     std::abs(pb.min()[i] - lb.min()[i] - 0.0004) < 1e-9;
          }
        }
      }
      EXPECT_TRUE(covers);
      if (layer.shape == Shape::cylinder) {
        ++bands;
      } else {
        ++labels;
        EXPECT_NEAR(std::min(layer.size.x(), layer.size.y()), 0.0005, kVariantExact);
      }
    }
  }
  EXPECT_GT(bands, 5);
  EXPECT_GT(labels, 5);
}

TEST(ObjectVariants, DeterministicGivenTheSeedAndIndependentOfTheLibrary) {
  const std::vector<ObjectModel> again = with_variants(builtin_object_models(), 3);
  ASSERT_EQ(again.size(), variant_library().size());
  for (std::size_t k = 0; k < again.size(); ++k) {
    EXPECT_TRUE(same_geometry(again[k], variant_library()[k])) << again[k].source;
  }
  // A model's variants do not depend on the models before it.
  const ObjectModel& cup = builtin_object_models()[40];
  const std::vector<ObjectModel> alone = with_variants({cup}, 3);
  const auto at = static_cast<std::size_t>(4 * 40);
  for (int k = 0; k <= 3; ++k) EXPECT_TRUE(same_geometry(alone[k], variant_library()[at + k]));
  // Another seed, other variants; the generator's state alone decides vary_model.
  const std::vector<ObjectModel> other = with_variants({cup}, 3, 7);
  EXPECT_FALSE(same_geometry(other[1], alone[1]));
  std::mt19937_64 a(5), b(5);
  EXPECT_TRUE(same_geometry(vary_model(cup, a), vary_model(cup, b)));
  EXPECT_TRUE(with_variants({cup}, 0).size() == 1);
}

TEST(ObjectVariants, UserModelsAreKeptAsTheyAre) {
  ObjectModel user = builtin_object_models()[0];
  user.source = "/home/me/objects/box.urdf";
  const std::vector<ObjectModel> library = with_variants({user, builtin_object_models()[1]}, 2);
  ASSERT_EQ(library.size(), 4u);
  EXPECT_EQ(library[0].source, user.source);
  EXPECT_TRUE(same_geometry(library[0], user));
  EXPECT_EQ(library[1].source, builtin_object_models()[1].source);
  EXPECT_EQ(library[3].source, builtin_object_models()[1].source + "#2");
}

TEST(ObjectVariants, ScalesStayInTheClassRange) {
  // A model of a class outside VMRD's: scaled by 0.9 to 1.1, its proportions kept.
  ObjectModel spoon = builtin_object_models()[0];
  spoon.class_name = "spoon";
  std::mt19937_64 rng(11);
  for (int k = 0; k < 50; ++k) {
    const ObjectModel v = vary_model(spoon, rng);
    const Eigen::Vector3d ratio = v.bounds.sizes().cwiseQuotient(spoon.bounds.sizes());
    EXPECT_GE(ratio.x(), 0.9 - 1e-9);
    EXPECT_LE(ratio.x(), 1.1 + 1e-9);
    EXPECT_NEAR(ratio.y(), ratio.x(), 1e-9);
    EXPECT_NEAR(ratio.z(), ratio.x(), 1e-9);
    EXPECT_NEAR(v.mass / spoon.mass, std::pow(ratio.x(), 3), 1e-9);
  }
  // A card is a card: within 3%.
  for (const ObjectModel& v : variant_library()) {
    if (v.class_name != "card") continue;
    EXPECT_NEAR(v.bounds.sizes().x(), 0.0856, 0.0856 * 0.031 + 0.005) << v.source;
  }
}

TEST(ObjectVariants, SynthUsesTheVariantsOfTheBuiltinModels) {
  SynthOptions options;
  EXPECT_EQ(options.variants, 3);
  EXPECT_EQ(synth_library(options).size(), builtin_object_models().size() * 4);
  options.variants = 0;
  EXPECT_EQ(synth_library(options).size(), builtin_object_models().size());
}

}  // namespace
}  // namespace vmrd

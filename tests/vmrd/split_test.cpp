#include "vmrd/split.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "support/random_annotation.hpp"
#include "vmrd/classes.hpp"

namespace vmrd {
namespace {

Dataset random_dataset(int n, std::uint64_t seed) {
  Dataset ds;
  std::mt19937_64 rng(seed);
  testing::RandomOptions options;
  options.min_objects = 1;
  options.max_objects = 7;
  for (int k = 0; k < n; ++k) {
    char id[16];
    std::snprintf(id, sizeof id, "%05d", k + 1);
    ds.ids.emplace_back(id);
    ds.annotations.push_back(testing::random_annotation(rng, options));
  }
  return ds;
}

void expect_partition(const Dataset& ds, const SplitResult& r) {
  std::set<std::string> train(r.train.begin(), r.train.end()), test(r.test.begin(), r.test.end());
  EXPECT_EQ(train.size(), r.train.size());
  EXPECT_EQ(test.size(), r.test.size());
  for (const auto& id : test) EXPECT_FALSE(train.count(id)) << id << " in both";
  EXPECT_EQ(train.size() + test.size(), ds.ids.size());
}

TEST(Split, DeterministicDisjointAndExactRatio) {
  const Dataset ds = random_dataset(1037, 1);
  for (Stratify s : {Stratify::none, Stratify::objects, Stratify::classes}) {
    SplitOptions o;
    o.test_ratio = 0.1;
    o.seed = 42;
    o.stratify = s;
    const SplitResult a = make_split(ds, o);
    EXPECT_EQ(a, make_split(ds, o));
    expect_partition(ds, a);
    EXPECT_EQ(a.test.size(), 104u);  // round(103.7)
    o.seed = 43;
    EXPECT_NE(make_split(ds, o).test, a.test);
  }
}

TEST(Split, KnownSeedGivesKnownIds) {
  // Pins the split of a known seed (recorded from this implementation), so that a change of
  // random numbers between builds or standard libraries cannot pass unnoticed.
  Dataset ds;
  for (int k = 0; k < 10; ++k) {
    ds.ids.push_back("id" + std::to_string(k));
    ds.annotations.emplace_back();
  }
  SplitOptions o;
  o.test_ratio = 0.3;
  o.seed = 7;
  o.stratify = Stratify::none;
  EXPECT_EQ(make_split(ds, o).test, (std::vector<std::string>{"id0", "id4", "id7"}));
}

TEST(Split, KnownSeedGivesKnownIdsStratifiedAndGrouped) {
  // The same for the stratified splits, with and without groups (recorded from this
  // implementation).
  Dataset ds = random_dataset(24, 11);
  for (std::size_t k = 0; k < ds.ids.size(); ++k) {
    ds.ids[k] = "t" + std::to_string(k / 3) + "_" + std::to_string(k % 3);
  }
  SplitOptions o;
  o.test_ratio = 0.25;
  o.seed = 3;
  std::map<std::string, std::vector<std::string>> got;
  for (Stratify s : {Stratify::objects, Stratify::classes}) {
    o.stratify = s;
    o.group = "";
    got[std::string(s == Stratify::objects ? "objects" : "classes")] = make_split(ds, o).test;
    o.group = "^(t[0-9]+)_";
    got[std::string(s == Stratify::objects ? "objects, group" : "classes, group")] =
        make_split(ds, o).test;
  }
  using Ids = std::vector<std::string>;
  EXPECT_EQ(got["objects"], (Ids{"t0_1", "t3_2", "t5_1", "t5_2", "t6_2", "t7_0"}));
  EXPECT_EQ(got["classes"], (Ids{"t2_1", "t5_1", "t6_1", "t6_2", "t7_0", "t7_2"}));
  EXPECT_EQ(got["objects, group"], (Ids{"t0_0", "t0_1", "t0_2", "t6_0", "t6_1", "t6_2"}));
  EXPECT_EQ(got["classes, group"], (Ids{"t1_0", "t1_1", "t1_2", "t5_0", "t5_1", "t5_2"}));
}

TEST(Split, ObjectsStratificationKeepsEachCountsShare) {
  const Dataset ds = random_dataset(2000, 2);
  SplitOptions o;
  o.test_ratio = 0.25;
  o.seed = 5;
  const SplitResult r = make_split(ds, o);
  const SplitSide all = describe_split(ds, ds.ids), test = describe_split(ds, r.test);
  for (auto [count, images] : all.objects_per_image) {
    const double want = 0.25 * double(images);
    const double got =
        test.objects_per_image.count(count) ? double(test.objects_per_image.at(count)) : 0;
    EXPECT_LE(std::fabs(got - want), 1.0) << count << " objects: " << got << " vs " << want;
  }
}

TEST(Split, ClassesStratificationPutsEveryClassInBoth) {
  // 60 images, 30 classes each in exactly two images: a plain split misses many.
  Dataset ds;
  const auto& classes = vmrd_classes();
  for (int k = 0; k < 60; ++k) {
    ds.ids.push_back("img" + std::to_string(100 + k));
    Annotation a;
    Object o;
    o.name = classes[static_cast<std::size_t>(k % 30)];
    a.objects.push_back(o);
    ds.annotations.push_back(a);
  }
  SplitOptions o;
  o.test_ratio = 0.5;
  o.seed = 9;
  o.stratify = Stratify::classes;
  const SplitResult r = make_split(ds, o);
  expect_partition(ds, r);
  EXPECT_EQ(r.test.size(), 30u);
  const SplitSide train = describe_split(ds, r.train), test = describe_split(ds, r.test);
  for (int c = 0; c < 30; ++c) {
    EXPECT_EQ(train.images_per_class.count(classes[static_cast<std::size_t>(c)]), 1u) << c;
    EXPECT_EQ(test.images_per_class.count(classes[static_cast<std::size_t>(c)]), 1u) << c;
  }
  o.stratify = Stratify::none;
  const SplitResult plain = make_split(ds, o);
  EXPECT_LT(describe_split(ds, plain.test).images_per_class.size(), 30u);
}

TEST(Split, GroupsStayTogether) {
  Dataset ds = random_dataset(300, 3);
  for (std::size_t k = 0; k < ds.ids.size(); ++k) {
    ds.ids[k] = "table" + std::to_string(k / 6) + "_view" + std::to_string(k % 6);
  }
  SplitOptions o;
  o.test_ratio = 0.2;
  o.seed = 1;
  o.group = "^(table[0-9]+)_";
  const SplitResult r = make_split(ds, o);
  expect_partition(ds, r);
  std::map<std::string, std::set<bool>> sides;
  for (const auto& id : r.train) sides[id.substr(0, id.find('_'))].insert(false);
  for (const auto& id : r.test) sides[id.substr(0, id.find('_'))].insert(true);
  for (const auto& [group, s] : sides) EXPECT_EQ(s.size(), 1u) << group << " is split";
  EXPECT_EQ(r.test.size(), 60u);  // 10 whole groups of 6
}

// 300 images in groups of 8 to 12 ("scene<g>_<view>"), the sizes drawn from `seed`. With
// `one_count`, the images of a group have one number of objects, 1 to 10 (views of one table
// set-up); else each image has 1 to 7.
Dataset grouped_dataset(std::uint64_t seed, bool one_count, std::size_t* largest) {
  Dataset ds;
  std::mt19937_64 rng(seed + 100);
  *largest = 0;
  for (std::size_t group = 0; ds.ids.size() < 300; ++group) {
    const std::size_t size = std::min<std::size_t>(8 + rng() % 5, 300 - ds.ids.size());
    *largest = std::max(*largest, size);
    testing::RandomOptions options;
    options.min_objects = one_count ? 1 + static_cast<int>(rng() % 10) : 1;
    options.max_objects = one_count ? options.min_objects : 7;
    for (std::size_t v = 0; v < size; ++v) {
      ds.ids.push_back("scene" + std::to_string(group) + "_" + std::to_string(v));
      ds.annotations.push_back(testing::random_annotation(rng, options));
    }
  }
  return ds;
}

std::map<std::string, std::set<bool>> sides_of_groups(const SplitResult& r) {
  std::map<std::string, std::set<bool>> sides;
  for (const auto& id : r.train) sides[id.substr(0, id.find('_'))].insert(false);
  for (const auto& id : r.test) sides[id.substr(0, id.find('_'))].insert(true);
  return sides;
}

// Classes in at least two images that are not in both splits.
std::vector<std::string> classes_not_in_both(const Dataset& ds, const SplitResult& r) {
  const SplitSide all = describe_split(ds, ds.ids), train = describe_split(ds, r.train),
                  test = describe_split(ds, r.test);
  std::vector<std::string> missing;
  for (const auto& [c, images] : all.images_per_class) {
    if (images >= 2 && !(train.images_per_class.count(c) && test.images_per_class.count(c)))
      missing.push_back(c);
  }
  return missing;
}

// The largest distance of an objects-per-image count's test images from ratio x its images.
double count_deviation(const Dataset& ds, const SplitResult& r, double ratio) {
  const SplitSide all = describe_split(ds, ds.ids), test = describe_split(ds, r.test);
  double worst = 0;
  for (auto [count, images] : all.objects_per_image) {
    const double got =
        test.objects_per_image.count(count) ? double(test.objects_per_image.at(count)) : 0;
    worst = std::max(worst, std::fabs(got - ratio * double(images)));
  }
  return worst;
}

TEST(Split, GroupsWithStratificationKeepTheRatio) {
  // The test split gets round(0.3 x 300) = 90 images, give or take half the largest group, for
  // every seed and stratification; groups stay whole.
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::size_t largest = 0;
    const Dataset ds = grouped_dataset(seed, seed % 2 == 0, &largest);
    std::map<Stratify, double> deviation;
    std::map<Stratify, std::size_t> missing;
    for (Stratify s : {Stratify::objects, Stratify::classes, Stratify::none}) {
      SplitOptions o;
      o.test_ratio = 0.3;
      o.seed = seed;
      o.stratify = s;
      o.group = "^(scene[0-9]+)_";
      const SplitResult r = make_split(ds, o);
      expect_partition(ds, r);
      for (const auto& [group, side] : sides_of_groups(r)) EXPECT_EQ(side.size(), 1u) << group;
      const auto gap = static_cast<long long>(r.test.size()) - 90;
      EXPECT_LE(2 * std::llabs(gap), static_cast<long long>(largest))
          << "seed " << seed << ", stratify " << int(s) << ": " << r.test.size() << " in test";
      EXPECT_EQ(r, make_split(ds, o));
      deviation[s] = count_deviation(ds, r, 0.3);
      missing[s] = classes_not_in_both(ds, r).size();
    }
    // objects: the objects-per-image counts nearer their shares than a plain shuffle's; with
    // one count per image, within 2 images of them. classes: fewer classes missing from a side.
    EXPECT_LT(deviation[Stratify::objects], deviation[Stratify::none]) << "seed " << seed;
    if (seed % 2 == 1) {
      EXPECT_LE(deviation[Stratify::objects], 2.0) << "seed " << seed;
    }
    EXPECT_LT(missing[Stratify::classes], missing[Stratify::objects]) << "seed " << seed;
  }
}

// Every count's images in test are within one image of ratio x its images.
void expect_counts_within_one(const Dataset& ds, const SplitResult& r, double ratio,
                              const std::string& what) {
  const SplitSide all = describe_split(ds, ds.ids), test = describe_split(ds, r.test);
  for (auto [count, images] : all.objects_per_image) {
    const double want = ratio * double(images);
    const double got =
        test.objects_per_image.count(count) ? double(test.objects_per_image.at(count)) : 0;
    EXPECT_LE(std::fabs(got - want), 1.0)
        << what << ": " << count << " objects: " << got << " in test, target " << want;
  }
}

TEST(Split, ClassesStratificationKeepsTheObjectsPerImageBalance) {
  // 300 images of 1 to 7 objects; 12 rare classes each in exactly two images, which the
  // class swaps must bring into both splits without moving the objects-per-image shares.
  const auto& classes = vmrd_classes();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Dataset ds = random_dataset(300, seed);
    for (Annotation& a : ds.annotations) {
      for (Object& o : a.objects) o.name = classes[static_cast<std::size_t>(o.index) % 10];
    }
    std::mt19937_64 rng(seed);
    for (std::size_t c = 0; c < 12; ++c) {
      for (int copy = 0; copy < 2; ++copy) {
        Annotation& a = ds.annotations[rng() % ds.annotations.size()];
        a.objects[rng() % a.objects.size()].name = classes[10 + c];
      }
    }
    for (double ratio : {0.1, 0.25, 0.5}) {
      SplitOptions o;
      o.test_ratio = ratio;
      o.seed = seed;
      o.stratify = Stratify::classes;
      const SplitResult r = make_split(ds, o);
      expect_partition(ds, r);
      const std::string what = "seed " + std::to_string(seed) + ", ratio " + std::to_string(ratio);
      EXPECT_EQ(r.test.size(), static_cast<std::size_t>(std::llround(ratio * 300))) << what;
      expect_counts_within_one(ds, r, ratio, what);
      EXPECT_EQ(classes_not_in_both(ds, r), std::vector<std::string>{}) << what;
    }
  }
}

// The message of the std::invalid_argument make_split throws.
std::string refusal(const Dataset& ds, const SplitOptions& o) {
  try {
    make_split(ds, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no refusal)";
}

TEST(Split, BadOptions) {
  const Dataset ds = random_dataset(10, 4);
  SplitOptions o;
  o.test_ratio = 1.0;
  EXPECT_EQ(refusal(ds, o), "the test ratio must be between 0 and 1 (exclusive)");
  o.test_ratio = 0.5;
  o.group = "([";
  EXPECT_EQ(refusal(ds, o).rfind("--group '([' is not a valid regex: ", 0), 0u);
  o.group = "table";
  EXPECT_EQ(refusal(ds, o), "--group 'table' has no capture group");
  o.group = "^(0)";
  EXPECT_EQ(refusal(ds, o), "--group '^(0)' puts all 10 images in one group; two splits need two");
}

TEST(Split, RefusesASplitLeftEmpty) {
  SplitOptions o;
  o.test_ratio = 0.5;
  EXPECT_EQ(refusal(Dataset{}, o),
            "the dataset has 0 images; two splits need at least 2 (one in each)");
  EXPECT_EQ(refusal(random_dataset(1, 4), o),
            "the dataset has 1 image; two splits need at least 2 (one in each)");
  const Dataset ds = random_dataset(10, 4);
  o.test_ratio = 0.04;
  EXPECT_EQ(
      refusal(ds, o),
      "a test ratio of 0.04 gives the test split 0 of 10 images; each split needs at least one");
  o.test_ratio = 0.96;
  EXPECT_EQ(
      refusal(ds, o),
      "a test ratio of 0.96 gives the test split 10 of 10 images; each split needs at least one");
  EXPECT_EQ(test_split_size(0.05, 10), 1u);
  EXPECT_EQ(test_split_size(0.9499, 10), 9u);
  EXPECT_EQ(test_split_size(0.95, 10), 10u);
}

TEST(Split, GroupsLeaveNeitherSplitEmpty) {
  // A target of 2 images is nearer none than a group of 5: the smallest group goes to test
  // all the same, for every stratification.
  Dataset ds = random_dataset(20, 6);
  for (std::size_t k = 0; k < ds.ids.size(); ++k) {
    ds.ids[k] = "g" + std::to_string(k / 5) + "_" + std::to_string(k % 5);
  }
  for (Stratify s : {Stratify::none, Stratify::objects, Stratify::classes}) {
    SplitOptions o;
    o.test_ratio = 0.1;
    o.seed = 2;
    o.stratify = s;
    o.group = "^(g[0-9]+)_";
    const SplitResult r = make_split(ds, o);
    expect_partition(ds, r);
    EXPECT_EQ(r.test.size(), 5u) << int(s);
    o.test_ratio = 0.9;
    EXPECT_EQ(make_split(ds, o).train.size(), 5u) << int(s);
  }
}

}  // namespace
}  // namespace vmrd

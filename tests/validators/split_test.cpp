#include "vmrd/validators/split.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "support/random_annotation.hpp"
#include "vmrd/classes.hpp"

namespace vmrd::validators {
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

TEST(Split, BadOptions) {
  const Dataset ds = random_dataset(10, 4);
  SplitOptions o;
  o.test_ratio = 1.0;
  EXPECT_THROW(make_split(ds, o), std::invalid_argument);
  o.test_ratio = 0.5;
  o.group = "([";
  EXPECT_THROW(make_split(ds, o), std::invalid_argument);
  o.group = "table";
  EXPECT_THROW(make_split(ds, o), std::invalid_argument);
}

}  // namespace
}  // namespace vmrd::validators

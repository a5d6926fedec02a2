#include "vmrd/split.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numeric>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "vmrd/classes.hpp"

namespace vmrd {

namespace {

// Uniform integer in [0, n) from the raw 64-bit engine output, by rejection: the same numbers
// on every standard library (std::uniform_int_distribution and std::shuffle are not).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x;
  do {
    x = rng();
  } while (x >= limit);
  return x % n;
}

template <typename T>
void shuffle(std::vector<T>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(rng, i)]);
}

// A unit of assignment: one image, or a group of images that must stay together.
struct Unit {
  std::vector<std::size_t> images;  // positions in the dataset
  std::size_t bucket = 0;           // objects per image (mean, rounded, for groups)
};

// Largest-remainder shares of `total` over `weights`, in key order on ties.
std::map<std::size_t, std::size_t> apportion(const std::map<std::size_t, double>& wanted,
                                             std::size_t total) {
  std::map<std::size_t, std::size_t> out;
  std::vector<std::pair<double, std::size_t>> rest;  // (-remainder, key)
  std::size_t given = 0;
  for (auto [key, w] : wanted) {
    const auto whole = static_cast<std::size_t>(std::floor(w));
    out[key] = whole;
    given += whole;
    rest.emplace_back(-(w - std::floor(w)), key);
  }
  std::sort(rest.begin(), rest.end());
  for (std::size_t k = 0; given < total && k < rest.size(); ++k, ++given) ++out[rest[k].second];
  return out;
}

}  // namespace

std::size_t test_split_size(double ratio, std::size_t images) {
  return static_cast<std::size_t>(std::llround(ratio * double(images)));
}

namespace {

// "0.3" for 0.3, "0.05" for 0.05 (%g).
std::string shown(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// Test images beyond the split's share of the images assigned so far: `test` of `assigned`
// images in test, whose share is target/total. Zero when the split is on course; at the end
// (assigned == total) it is test - target. The numerator is an exact integer and the one division
// is correctly rounded, so the value is the same on every machine.
double excess(std::size_t test, std::size_t assigned, std::size_t target, std::size_t total) {
  const auto numerator =
      static_cast<long long>(test * total) - static_cast<long long>(target * assigned);
  return double(numerator) / double(total);
}

}  // namespace

namespace {

// The test split's size, after checking that the ratio and the dataset allow a split (throws
// std::invalid_argument otherwise).
std::size_t checked_target(const Dataset& ds, const SplitOptions& options) {
  if (!(options.test_ratio > 0 && options.test_ratio < 1)) {
    throw std::invalid_argument("the test ratio must be between 0 and 1 (exclusive)");
  }
  const std::size_t n = ds.ids.size();
  if (n < 2) {
    throw std::invalid_argument("the dataset has " + std::to_string(n) +
                                (n == 1 ? " image" : " images") +
                                "; two splits need at least 2 (one in each)");
  }
  const std::size_t target = test_split_size(options.test_ratio, n);
  if (target == 0 || target == n) {
    throw std::invalid_argument("a test ratio of " + shown(options.test_ratio) +
                                " gives the test split " + std::to_string(target) + " of " +
                                std::to_string(n) + " images; each split needs at least one");
  }
  return target;
}

// The units of assignment: each image, or the groups of `options.group` (throws
// std::invalid_argument for a bad regex or a single group).
std::vector<Unit> make_units(const Dataset& ds, const SplitOptions& options) {
  const std::size_t n = ds.ids.size();
  std::vector<Unit> units;
  if (options.group.empty()) {
    for (std::size_t k = 0; k < n; ++k) units.push_back({{k}, ds.annotations[k].objects.size()});
    return units;
  }
  std::regex re;
  try {
    re = std::regex(options.group);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument("--group '" + options.group +
                                "' is not a valid regex: " + e.what());
  }
  if (re.mark_count() < 1) {
    throw std::invalid_argument("--group '" + options.group + "' has no capture group");
  }
  std::map<std::string, std::size_t> by_key;
  for (std::size_t k = 0; k < n; ++k) {
    std::smatch m;
    const std::string key =
        std::regex_search(ds.ids[k], m, re) && m[1].matched ? "g:" + m[1].str() : "i:" + ds.ids[k];
    auto [it, inserted] = by_key.emplace(key, units.size());
    if (inserted) units.emplace_back();
    units[it->second].images.push_back(k);
  }
  if (units.size() < 2) {
    throw std::invalid_argument("--group '" + options.group + "' puts all " + std::to_string(n) +
                                " images in one group; two splits need two");
  }
  for (Unit& u : units) {
    std::size_t objects = 0;
    for (std::size_t k : u.images) objects += ds.annotations[k].objects.size();
    u.bucket = static_cast<std::size_t>(std::llround(double(objects) / double(u.images.size())));
  }
  return units;
}

// Objects per image: the counts that occur (numbered in order), the images with each, the test
// split's share of them (largest remainder, adding up to the target) and, per unit, its images
// of each count by count number.
struct CountShares {
  std::vector<std::size_t> images_with_count, count_target;
  std::map<std::size_t, std::size_t> count_number;  // objects per image -> its number
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> unit_counts;
};

// The objects-per-image counts of the dataset and of each unit, and the test split's shares.
CountShares count_shares(const Dataset& ds, const std::vector<Unit>& units, double ratio,
                         std::size_t target) {
  CountShares c;
  std::map<std::size_t, std::size_t> images_of;
  for (const Annotation& a : ds.annotations) ++images_of[a.objects.size()];
  std::map<std::size_t, double> wanted;
  for (auto [count, images] : images_of) {
    c.count_number.emplace(count, c.images_with_count.size());
    c.images_with_count.push_back(images);
    wanted[count] = ratio * double(images);
  }
  for (auto [count, images] : apportion(wanted, target)) c.count_target.push_back(images);
  c.unit_counts.resize(units.size());
  for (std::size_t u = 0; u < units.size(); ++u) {
    std::map<std::size_t, std::size_t> here;
    for (std::size_t k : units[u].images) {
      ++here[c.count_number.at(ds.annotations[k].objects.size())];
    }
    c.unit_counts[u].assign(here.begin(), here.end());
  }
  return c;
}

// Groups, stratified: groups in a shuffled order, the largest first (the small ones then even
// out what the large ones leave), each to the side that keeps every count (and then the total)
// nearest its share of the images assigned so far. A side whose total the group would carry
// further from its target than it is does not take it, so the test split ends within half the
// largest group of `target`. Returns which units go to test.
std::vector<bool> assign_groups(const std::vector<Unit>& units, const CountShares& c,
                                std::size_t target, std::size_t n, std::mt19937_64& rng) {
  std::vector<bool> in_test(units.size(), false);
  std::vector<std::size_t> order(units.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  shuffle(order, rng);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return units[a].images.size() > units[b].images.size();
  });
  std::vector<std::size_t> test_of(c.count_target.size()), assigned_of(c.count_target.size());
  std::size_t test_images = 0, assigned = 0;
  for (std::size_t u : order) {
    const std::size_t m = units[u].images.size();
    const auto want_test = static_cast<long long>(target) - static_cast<long long>(test_images);
    const auto want_train =
        static_cast<long long>(n - target) - static_cast<long long>(assigned - test_images);
    const bool test_ok = static_cast<long long>(m) < 2 * want_test;
    const bool train_ok = static_cast<long long>(m) < 2 * want_train;
    bool to_test;
    if (!test_ok && !train_ok) {
      to_test = want_test >= want_train;
    } else if (!test_ok || !train_ok) {
      to_test = test_ok;
    } else {
      double if_test = 0, if_train = 0;
      for (auto [count, images] : c.unit_counts[u]) {
        const std::size_t t = test_of[count], a = assigned_of[count];
        const std::size_t want = c.count_target[count], all = c.images_with_count[count];
        if_test += std::fabs(excess(t + images, a + images, want, all));
        if_train += std::fabs(excess(t, a + images, want, all));
      }
      if (if_test != if_train) {
        to_test = if_test < if_train;
      } else {
        to_test = std::fabs(excess(test_images + m, assigned + m, target, n)) <=
                  std::fabs(excess(test_images, assigned + m, target, n));
      }
    }
    in_test[u] = to_test;
    for (auto [count, images] : c.unit_counts[u]) {
      assigned_of[count] += images;
      if (to_test) test_of[count] += images;
    }
    assigned += m;
    if (to_test) test_images += m;
  }
  return in_test;
}

// Buckets: everything in one (none), or by objects per image; in each, the units in a shuffled
// order, each taken when that brings the bucket's test images closer to its quota. Returns
// which units go to test.
std::vector<bool> assign_buckets(const std::vector<Unit>& units, const SplitOptions& options,
                                 std::size_t target, std::mt19937_64& rng) {
  std::vector<bool> in_test(units.size(), false);
  std::map<std::size_t, std::vector<std::size_t>> buckets;
  std::map<std::size_t, double> wanted;
  for (std::size_t u = 0; u < units.size(); ++u) {
    const std::size_t b = options.stratify == Stratify::none ? 0 : units[u].bucket;
    buckets[b].push_back(u);
    wanted[b] += options.test_ratio * double(units[u].images.size());
  }
  const std::map<std::size_t, std::size_t> quota = apportion(wanted, target);
  for (auto& [b, members] : buckets) {
    shuffle(members, rng);
    std::size_t taken = 0;
    const std::size_t want = quota.at(b);
    for (std::size_t u : members) {
      const std::size_t size = units[u].images.size();
      // Take the unit when that brings the count closer to the quota.
      const auto gap_without = static_cast<long long>(want) - static_cast<long long>(taken);
      const auto gap_with = gap_without - static_cast<long long>(size);
      if (std::llabs(gap_with) < std::llabs(gap_without)) {
        in_test[u] = true;
        taken += size;
      }
    }
  }
  return in_test;
}

// Neither split empty: a target nearer none than the smallest group gets the smallest group.
void fill_empty_side(const std::vector<Unit>& units, std::vector<bool>& in_test) {
  for (bool side : {true, false}) {
    if (std::find(in_test.begin(), in_test.end(), side) != in_test.end()) continue;
    std::size_t smallest = 0;
    for (std::size_t u = 1; u < units.size(); ++u) {
      if (units[u].images.size() < units[smallest].images.size()) smallest = u;
    }
    in_test[smallest] = side;
  }
}

// Classes by number, in class key order: the classes each unit holds, the images with each
// class and the units holding each.
struct UnitClasses {
  std::vector<std::vector<std::size_t>> of_unit;
  std::vector<std::size_t> images_with, units_holding;
};

// The classes of each unit (by class key), numbered in key order.
UnitClasses unit_classes(const Dataset& ds, const std::vector<Unit>& units) {
  UnitClasses out;
  out.of_unit.resize(units.size());
  std::vector<std::set<std::string>> keys(units.size());
  std::map<std::string, std::size_t> images_of;
  for (std::size_t u = 0; u < units.size(); ++u) {
    for (std::size_t k : units[u].images) {
      std::set<std::string> here;
      for (const Object& o : ds.annotations[k].objects) here.insert(class_key(o.name));
      for (const std::string& c : here) ++images_of[c];
      keys[u].insert(here.begin(), here.end());
    }
  }
  std::map<std::string, std::size_t> number;
  for (auto [c, images] : images_of) {
    number.emplace(c, out.images_with.size());
    out.images_with.push_back(images);
  }
  out.units_holding.assign(out.images_with.size(), 0);
  for (std::size_t u = 0; u < units.size(); ++u) {
    for (const std::string& c : keys[u]) {
      out.of_unit[u].push_back(number.at(c));
      ++out.units_holding[number.at(c)];
    }
  }
  return out;
}

// Swaps: for classes, to bring every class to both splits; for groups, to bring the counts
// nearer their shares. State kept up to date by move(): the units holding each class on each
// side (index 1: test), the test images of each count, the test split's size.
class Swaps {
 public:
  Swaps(const std::vector<Unit>& units, const CountShares& counts, UnitClasses classes,
        std::vector<bool>& in_test, double ratio, std::size_t target, bool grouped)
      : units_(units),
        counts_(counts),
        classes_(std::move(classes)),
        in_test_(in_test),
        target_(target),
        grouped_(grouped) {
    classes_.of_unit.resize(units_.size());  // empty lists when the classes do not count
    const std::size_t class_count = classes_.images_with.size();
    units_with_[0].assign(class_count, 0);
    units_with_[1].assign(class_count, 0);
    test_of_.assign(counts_.count_target.size(), 0);
    for (std::size_t u = 0; u < units_.size(); ++u) {
      for (std::size_t c : classes_.of_unit[u]) ++units_with_[in_test_[u] ? 1 : 0][c];
      if (!in_test_[u]) continue;
      for (auto [count, images] : counts_.unit_counts[u]) {
        test_of_[count] += static_cast<long long>(images);
      }
      test_images_ += static_cast<long long>(units_[u].images.size());
    }
    // The share of each count the test split should hold: ratio x its images.
    for (std::size_t images : counts_.images_with_count) share_.push_back(ratio * double(images));
    std::size_t largest = 0;  // images in the largest unit
    for (const Unit& u : units_) largest = std::max(largest, u.images.size());
    far_ = std::max<long long>(2 * std::llabs(test_images_ - static_cast<long long>(target_)),
                               static_cast<long long>(largest));
  }

  // The units in a shuffled order, for the swaps' candidates.
  void shuffle_order(std::mt19937_64& rng) {
    order_.resize(units_.size());
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    shuffle(order_, rng);
  }

  // Class swaps until every class in at least two images is on both sides, where possible.
  void bring_classes();

  // Group swaps while one brings the counts and the size nearer their targets.
  void improve_groups();

 private:
  // Whether unit u holds class c.
  bool holds(std::size_t u, std::size_t c) const {
    return std::binary_search(classes_.of_unit[u].begin(), classes_.of_unit[u].end(), c);
  }
  // The units holding class c on the test side (test) or the other.
  std::size_t count_in(bool test, std::size_t c) const { return units_with_[test ? 1 : 0][c]; }
  // Moves unit u to the side `to_test` says, keeping the state up to date.
  void move(std::size_t u, bool to_test);
  // Whether moving unit u away from its side leaves every class it holds, that other units hold
  // too, on that side.
  bool can_leave(std::size_t u) const;
  // Whether swapping u with v leaves every class on both sides, unless the other unit brings it.
  bool can_swap(std::size_t u, std::size_t v) const;
  // The change in the counts' distance from their shares of swapping a (into test when to_test)
  // with b (out), or nothing when the swap goes too far.
  std::optional<double> swap_cost(std::size_t a, std::size_t b, bool to_test) const;
  // Brings class c to the side `to_test` says by one swap; false when none can.
  bool bring(std::size_t c, bool to_test, const std::vector<std::vector<std::size_t>>& holders,
             std::size_t bucket_count);

  const std::vector<Unit>& units_;
  const CountShares& counts_;
  UnitClasses classes_;
  std::vector<bool>& in_test_;
  const std::size_t target_;
  const bool grouped_;
  std::vector<std::size_t> units_with_[2];
  std::vector<long long> test_of_;
  long long test_images_ = 0;
  std::vector<double> share_;
  long long far_ = 0;
  std::vector<std::size_t> order_;
};

void Swaps::move(std::size_t u, bool to_test) {
  for (std::size_t c : classes_.of_unit[u]) {
    --units_with_[in_test_[u] ? 1 : 0][c];
    ++units_with_[to_test ? 1 : 0][c];
  }
  const long long sign = to_test ? 1 : -1;
  for (auto [count, images] : counts_.unit_counts[u]) {
    test_of_[count] += sign * static_cast<long long>(images);
  }
  test_images_ += sign * static_cast<long long>(units_[u].images.size());
  in_test_[u] = to_test;
}

// Moving unit u away from its side must not empty that side of a class it holds, where the class
// is in other units too; nor swapping u with v, unless v brings the class.
bool Swaps::can_leave(std::size_t u) const {
  for (std::size_t c : classes_.of_unit[u]) {
    if (classes_.units_holding[c] >= 2 && count_in(in_test_[u], c) == 1) return false;
  }
  return true;
}

bool Swaps::can_swap(std::size_t u, std::size_t v) const {
  for (auto [leaving, coming] : {std::pair{u, v}, std::pair{v, u}}) {
    for (std::size_t c : classes_.of_unit[leaving]) {
      if (classes_.units_holding[c] >= 2 && count_in(in_test_[leaving], c) == 1 &&
          !holds(coming, c)) {
        return false;
      }
    }
  }
  return true;
}

// Swapping a (into test when to_test) with b (out): the change in the counts' distance from
// their shares, or nothing when the swap would carry a count more than one image from its share
// (single images) or the test split's size further from the target than half the largest group
// and than it was before the swaps (groups).
std::optional<double> Swaps::swap_cost(std::size_t a, std::size_t b, bool to_test) const {
  const long long sign = to_test ? 1 : -1;
  const long long size_after =
      test_images_ + sign * (static_cast<long long>(units_[a].images.size()) -
                             static_cast<long long>(units_[b].images.size()));
  if (2 * std::llabs(size_after - static_cast<long long>(target_)) > far_) return std::nullopt;
  // The size's distance from the target counts as one more count's.
  double cost = double(std::llabs(size_after - static_cast<long long>(target_)) -
                       std::llabs(test_images_ - static_cast<long long>(target_)));
  // The counts a and b hold (both lists in count order), with the change to each.
  const auto& in = counts_.unit_counts[a];
  const auto& out = counts_.unit_counts[b];
  std::size_t i = 0, j = 0;
  while (i < in.size() || j < out.size()) {
    std::size_t count;
    long long delta = 0;
    if (j == out.size() || (i < in.size() && in[i].first < out[j].first)) {
      count = in[i].first;
      delta = static_cast<long long>(in[i++].second);
    } else if (i == in.size() || out[j].first < in[i].first) {
      count = out[j].first;
      delta = -static_cast<long long>(out[j++].second);
    } else {
      count = in[i].first;
      delta = static_cast<long long>(in[i++].second) - static_cast<long long>(out[j++].second);
    }
    delta *= sign;
    if (delta == 0) continue;
    const double after = std::fabs(double(test_of_[count] + delta) - share_[count]);
    if (!grouped_ && after > 1.0) return std::nullopt;
    const double before = std::fabs(double(test_of_[count]) - share_[count]);
    cost += after;
    cost -= before;
  }
  return cost;
}

// Candidates looked at for one swap, at most (groups): enough for any real set of groups, and a
// bound on the work when a regex leaves every image a group of its own.
constexpr std::size_t kCandidates = 256;

// Brings class c to the side `to_test` says by one swap: the first unit in `order` that holds c
// and may leave the other side, for the unit of this side (without c, free to leave) whose swap
// keeps the counts nearest their shares.
bool Swaps::bring(std::size_t c, bool to_test, const std::vector<std::vector<std::size_t>>& holders,
                  std::size_t bucket_count) {
  std::vector<std::size_t> from, back;
  for (std::size_t u : holders[c]) {
    if (from.size() == kCandidates) break;
    if (in_test_[u] != to_test && can_leave(u)) from.push_back(u);
  }
  if (from.empty()) return false;
  std::set<std::size_t> back_counts;  // single images: one candidate of each count will do
  for (std::size_t u : order_) {
    if (back.size() == kCandidates || back_counts.size() == bucket_count) break;
    if (in_test_[u] != to_test || holds(u, c)) continue;
    if (!grouped_ && back_counts.count(units_[u].bucket)) continue;
    if (!can_leave(u)) continue;
    back.push_back(u);
    if (!grouped_) back_counts.insert(units_[u].bucket);
  }
  // Single images: the first unit that can go, with its best partner. Groups: the best pair
  // (few groups hold a class that one side lacks).
  std::optional<std::pair<std::size_t, std::size_t>> best;
  double best_cost = 0;
  for (std::size_t a : from) {
    for (std::size_t b : back) {
      const std::optional<double> cost = swap_cost(a, b, to_test);
      if (cost && (!best || *cost < best_cost)) {
        best = std::pair{a, b};
        best_cost = *cost;
      }
    }
    if (best && !grouped_) break;
  }
  if (!best) return false;
  move(best->first, to_test);
  move(best->second, !to_test);
  return true;
}

void Swaps::bring_classes() {
  // The units holding each class, in `order`.
  std::vector<std::vector<std::size_t>> holders(classes_.images_with.size());
  for (std::size_t u : order_) {
    for (std::size_t c : classes_.of_unit[u]) holders[c].push_back(u);
  }
  std::set<std::size_t> all_buckets;
  for (const Unit& u : units_) all_buckets.insert(u.bucket);
  // Each swap brings a class to a side that lacked it and takes none from a side, so this ends;
  // the bound is a guard.
  const std::size_t classes = classes_.images_with.size();
  for (std::size_t round = 0; round <= classes * 2; ++round) {
    bool changed = false;
    for (std::size_t c = 0; c < classes; ++c) {
      if (classes_.images_with[c] < 2) continue;
      for (bool to_test : {true, false}) {
        if (count_in(to_test, c) == 0 && bring(c, to_test, holders, all_buckets.size())) {
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
}

// Groups: swaps of a test group for a train group that bring the counts (and the size) nearer
// their targets and take no class from a side, in `order`, until none does; at most 4 million
// candidate swaps, so that a dataset of many groups still splits in about a second.
void Swaps::improve_groups() {
  std::size_t budget = 4'000'000;
  for (bool improved = true; improved && budget > 0;) {
    improved = false;
    std::vector<std::size_t> train_units;
    for (std::size_t u : order_) {
      if (!in_test_[u]) train_units.push_back(u);
    }
    for (std::size_t a : order_) {
      if (!in_test_[a]) continue;
      for (std::size_t b : train_units) {
        if (budget == 0) break;
        if (in_test_[b]) continue;
        --budget;
        const std::optional<double> cost = swap_cost(b, a, true);
        if (cost && *cost < -1e-9 && can_swap(a, b)) {
          move(a, false);
          move(b, true);
          improved = true;
          break;
        }
      }
    }
  }
}

// The ids of the units on each side, sorted.
SplitResult collect_split(const Dataset& ds, const std::vector<Unit>& units,
                          const std::vector<bool>& in_test) {
  SplitResult r;
  for (std::size_t u = 0; u < units.size(); ++u) {
    for (std::size_t k : units[u].images) (in_test[u] ? r.test : r.train).push_back(ds.ids[k]);
  }
  std::sort(r.train.begin(), r.train.end());
  std::sort(r.test.begin(), r.test.end());
  return r;
}

}  // namespace

SplitResult make_split(const Dataset& ds, const SplitOptions& options) {
  const std::size_t target = checked_target(ds, options);
  const std::size_t n = ds.ids.size();
  std::mt19937_64 rng(options.seed);
  const std::vector<Unit> units = make_units(ds, options);
  const bool grouped = !options.group.empty();
  const CountShares counts = count_shares(ds, units, options.test_ratio, target);

  const bool grouped_stratified = grouped && options.stratify != Stratify::none;
  std::vector<bool> in_test = grouped_stratified ? assign_groups(units, counts, target, n, rng)
                                                 : assign_buckets(units, options, target, rng);
  if (grouped) fill_empty_side(units, in_test);

  const bool classes = options.stratify == Stratify::classes;
  if (classes || grouped_stratified) {
    Swaps swaps(units, counts, classes ? unit_classes(ds, units) : UnitClasses{}, in_test,
                options.test_ratio, target, grouped);
    swaps.shuffle_order(rng);
    if (classes) swaps.bring_classes();
    if (grouped) swaps.improve_groups();
  }
  return collect_split(ds, units, in_test);
}

SplitSide describe_split(const Dataset& ds, const std::vector<std::string>& ids) {
  std::map<std::string, std::size_t> position;
  for (std::size_t k = 0; k < ds.ids.size(); ++k) position.emplace(ds.ids[k], k);
  SplitSide side;
  for (const std::string& id : ids) {
    const Annotation& a = ds.annotations.at(position.at(id));
    ++side.objects_per_image[a.objects.size()];
    std::set<std::string> here;
    for (const Object& o : a.objects) here.insert(class_key(o.name));
    for (const std::string& c : here) ++side.images_per_class[c];
  }
  return side;
}

namespace {

// "  5.0%": the share of `total` that the images with `k` objects in `m` are (0 when total is 0).
std::string share_text(const std::map<std::size_t, std::size_t>& m, std::size_t k,
                       std::size_t total) {
  auto it = m.find(k);
  const std::size_t c = it == m.end() ? 0 : it->second;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%5.1f%%", total ? 100.0 * double(c) / double(total) : 0.0);
  return std::string(buf);
}

}  // namespace

std::string format_split_summary(const Dataset& ds, const SplitResult& r,
                                 const std::string& first_name, const std::string& second_name) {
  const SplitSide train = describe_split(ds, r.train);
  const SplitSide test = describe_split(ds, r.test);
  const double n = static_cast<double>(ds.ids.size());
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-10s %6zu images (%.1f%%)\n%-10s %6zu images (%.1f%%)\n",
                first_name.c_str(), r.train.size(), 100.0 * double(r.train.size()) / n,
                second_name.c_str(), r.test.size(), 100.0 * double(r.test.size()) / n);
  out << line << "\nobjects per image  " << std::setw(10) << first_name << std::setw(10)
      << second_name << "\n";
  std::set<std::size_t> counts;
  for (auto [k, v] : train.objects_per_image) counts.insert(k);
  for (auto [k, v] : test.objects_per_image) counts.insert(k);
  for (std::size_t k : counts) {
    out << "  " << std::setw(3) << k << "              " << std::setw(10)
        << share_text(train.objects_per_image, k, r.train.size()) << std::setw(10)
        << share_text(test.objects_per_image, k, r.test.size()) << "\n";
  }
  std::size_t both = 0, eligible = 0;
  std::map<std::string, std::size_t> all;
  for (auto& [c, v] : train.images_per_class) all[c] += v;
  for (auto& [c, v] : test.images_per_class) all[c] += v;
  std::string missing;
  for (auto& [c, v] : all) {
    if (v < 2) continue;
    ++eligible;
    if (train.images_per_class.count(c) && test.images_per_class.count(c)) {
      ++both;
    } else {
      missing += (missing.empty() ? "" : ", ") + c;
    }
  }
  out << "\nclasses in both splits: " << both << " of " << eligible
      << " (classes in at least 2 images)" << (missing.empty() ? "" : "; not in both: " + missing)
      << "\n";
  return out.str();
}

}  // namespace vmrd

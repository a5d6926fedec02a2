#include "vmrd/split.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <random>
#include <regex>
#include <set>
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

SplitResult make_split(const Dataset& ds, const SplitOptions& options) {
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
  std::mt19937_64 rng(options.seed);

  // Units.
  std::vector<Unit> units;
  if (options.group.empty()) {
    for (std::size_t k = 0; k < n; ++k) units.push_back({{k}, ds.annotations[k].objects.size()});
  } else {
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
      const std::string key = std::regex_search(ds.ids[k], m, re) && m[1].matched
                                  ? "g:" + m[1].str()
                                  : "i:" + ds.ids[k];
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
  }
  const bool grouped = !options.group.empty();
  std::size_t largest = 0;  // images in the largest unit
  for (const Unit& u : units) largest = std::max(largest, u.images.size());

  // Objects per image: the counts that occur (numbered in order), the images with each and the
  // test split's share of them (largest remainder, adding up to `target`).
  std::vector<std::size_t> images_with_count, count_target;
  std::map<std::size_t, std::size_t> count_number;  // objects per image -> its number
  {
    std::map<std::size_t, std::size_t> images_of;
    for (const Annotation& a : ds.annotations) ++images_of[a.objects.size()];
    std::map<std::size_t, double> wanted;
    for (auto [count, images] : images_of) {
      count_number.emplace(count, images_with_count.size());
      images_with_count.push_back(images);
      wanted[count] = options.test_ratio * double(images);
    }
    for (auto [count, images] : apportion(wanted, target)) count_target.push_back(images);
  }
  // Per unit: its images of each count, by count number.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> unit_counts(units.size());
  for (std::size_t u = 0; u < units.size(); ++u) {
    std::map<std::size_t, std::size_t> here;
    for (std::size_t k : units[u].images) {
      ++here[count_number.at(ds.annotations[k].objects.size())];
    }
    unit_counts[u].assign(here.begin(), here.end());
  }

  std::vector<bool> in_test(units.size(), false);
  if (grouped && options.stratify != Stratify::none) {
    // Groups, stratified: groups in a shuffled order, the largest first (the small ones then
    // even out what the large ones leave), each to the side that keeps every count (and then
    // the total) nearest its share of the images assigned so far. A side whose total
    // the group would carry further from its target than it is does not take it, so the test
    // split ends within half the largest group of `target`.
    std::vector<std::size_t> order(units.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    shuffle(order, rng);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return units[a].images.size() > units[b].images.size();
    });
    std::vector<std::size_t> test_of(count_target.size()), assigned_of(count_target.size());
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
        for (auto [count, images] : unit_counts[u]) {
          const std::size_t t = test_of[count], a = assigned_of[count];
          const std::size_t want = count_target[count], all = images_with_count[count];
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
      for (auto [count, images] : unit_counts[u]) {
        assigned_of[count] += images;
        if (to_test) test_of[count] += images;
      }
      assigned += m;
      if (to_test) test_images += m;
    }
  } else {
    // Buckets: everything in one (none), or by objects per image.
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
  }
  if (grouped) {
    // Neither split empty: a target nearer none than the smallest group gets the smallest group.
    for (bool side : {true, false}) {
      if (std::find(in_test.begin(), in_test.end(), side) != in_test.end()) continue;
      std::size_t smallest = 0;
      for (std::size_t u = 1; u < units.size(); ++u) {
        if (units[u].images.size() < units[smallest].images.size()) smallest = u;
      }
      in_test[smallest] = side;
    }
  }

  if (options.stratify == Stratify::classes || (grouped && options.stratify != Stratify::none)) {
    // Swaps: for classes, to bring every class to both splits; for groups, to bring the counts
    // nearer their shares. State kept up to date by move(): the units holding each class on
    // each side (index 1: test), the test images of each count, the test split's size.
    const bool classes = options.stratify == Stratify::classes;
    // Classes by number, in class key order.
    std::vector<std::vector<std::size_t>> unit_classes(units.size());
    std::vector<std::size_t> images_with, units_holding;
    if (classes) {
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
        number.emplace(c, images_with.size());
        images_with.push_back(images);
      }
      units_holding.assign(images_with.size(), 0);
      for (std::size_t u = 0; u < units.size(); ++u) {
        for (const std::string& c : keys[u]) {
          unit_classes[u].push_back(number.at(c));
          ++units_holding[number.at(c)];
        }
      }
    }
    auto holds = [&](std::size_t u, std::size_t c) {
      return std::binary_search(unit_classes[u].begin(), unit_classes[u].end(), c);
    };
    std::vector<std::size_t> units_with[2] = {std::vector<std::size_t>(images_with.size()),
                                              std::vector<std::size_t>(images_with.size())};
    std::vector<long long> test_of(count_target.size());
    long long test_images = 0;
    for (std::size_t u = 0; u < units.size(); ++u) {
      for (std::size_t c : unit_classes[u]) ++units_with[in_test[u] ? 1 : 0][c];
      if (!in_test[u]) continue;
      for (auto [count, images] : unit_counts[u]) test_of[count] += static_cast<long long>(images);
      test_images += static_cast<long long>(units[u].images.size());
    }
    // The share of each count the test split should hold: ratio x its images.
    std::vector<double> share;
    for (std::size_t images : images_with_count)
      share.push_back(options.test_ratio * double(images));
    auto count_in = [&](bool test, std::size_t c) { return units_with[test ? 1 : 0][c]; };
    auto move = [&](std::size_t u, bool to_test) {
      for (std::size_t c : unit_classes[u]) {
        --units_with[in_test[u] ? 1 : 0][c];
        ++units_with[to_test ? 1 : 0][c];
      }
      const long long sign = to_test ? 1 : -1;
      for (auto [count, images] : unit_counts[u]) {
        test_of[count] += sign * static_cast<long long>(images);
      }
      test_images += sign * static_cast<long long>(units[u].images.size());
      in_test[u] = to_test;
    };
    // Moving unit u away from its side must not empty that side of a class it holds, where the
    // class is in other units too; nor swapping u with v, unless v brings the class.
    auto can_leave = [&](std::size_t u) {
      for (std::size_t c : unit_classes[u]) {
        if (units_holding[c] >= 2 && count_in(in_test[u], c) == 1) return false;
      }
      return true;
    };
    auto can_swap = [&](std::size_t u, std::size_t v) {
      for (auto [leaving, coming] : {std::pair{u, v}, std::pair{v, u}}) {
        for (std::size_t c : unit_classes[leaving]) {
          if (units_holding[c] >= 2 && count_in(in_test[leaving], c) == 1 && !holds(coming, c)) {
            return false;
          }
        }
      }
      return true;
    };
    // Swapping a (into test when to_test) with b (out): the change in the counts' distance from
    // their shares, or nothing when the swap would carry a count more than one image from its
    // share (single images) or the test split's size further from the target than half the
    // largest group and than it was before the swaps (groups).
    const long long far =
        std::max<long long>(2 * std::llabs(test_images - static_cast<long long>(target)),
                            static_cast<long long>(largest));
    auto swap_cost = [&](std::size_t a, std::size_t b, bool to_test) -> std::optional<double> {
      const long long sign = to_test ? 1 : -1;
      const long long size_after =
          test_images + sign * (static_cast<long long>(units[a].images.size()) -
                                static_cast<long long>(units[b].images.size()));
      if (2 * std::llabs(size_after - static_cast<long long>(target)) > far) return std::nullopt;
      // The size's distance from the target counts as one more count's.
      double cost = double(std::llabs(size_after - static_cast<long long>(target)) -
                           std::llabs(test_images - static_cast<long long>(target)));
      // The counts a and b hold (both lists in count order), with the change to each.
      const auto& in = unit_counts[a];
      const auto& out = unit_counts[b];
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
        const double after = std::fabs(double(test_of[count] + delta) - share[count]);
        if (!grouped && after > 1.0) return std::nullopt;
        const double before = std::fabs(double(test_of[count]) - share[count]);
        cost += after;
        cost -= before;
      }
      return cost;
    };
    // The units in a shuffled order, for the swaps' candidates.
    std::vector<std::size_t> order(units.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    shuffle(order, rng);

    if (classes) {
      // Brings class c to the side `to_test` says by one swap: the first unit in `order` that
      // holds c and may leave the other side, for the unit of this side (without c, free to
      // leave) whose swap keeps the counts nearest their shares.
      // The units holding each class, in `order`.
      std::vector<std::vector<std::size_t>> holders(images_with.size());
      for (std::size_t u : order) {
        for (std::size_t c : unit_classes[u]) holders[c].push_back(u);
      }
      std::set<std::size_t> all_buckets;
      for (const Unit& u : units) all_buckets.insert(u.bucket);
      // Candidates looked at for one swap, at most (groups): enough for any real set of groups,
      // and a bound on the work when a regex leaves every image a group of its own.
      constexpr std::size_t kCandidates = 256;
      auto bring = [&](std::size_t c, bool to_test) {
        std::vector<std::size_t> from, back;
        for (std::size_t u : holders[c]) {
          if (from.size() == kCandidates) break;
          if (in_test[u] != to_test && can_leave(u)) from.push_back(u);
        }
        if (from.empty()) return false;
        std::set<std::size_t> back_counts;  // single images: one candidate of each count will do
        for (std::size_t u : order) {
          if (back.size() == kCandidates || back_counts.size() == all_buckets.size()) break;
          if (in_test[u] != to_test || holds(u, c)) continue;
          if (!grouped && back_counts.count(units[u].bucket)) continue;
          if (!can_leave(u)) continue;
          back.push_back(u);
          if (!grouped) back_counts.insert(units[u].bucket);
        }
        // Single images: the first unit that can go, with its best partner. Groups: the best
        // pair (few groups hold a class that one side lacks).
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
          if (best && !grouped) break;
        }
        if (!best) return false;
        move(best->first, to_test);
        move(best->second, !to_test);
        return true;
      };
      // Each swap brings a class to a side that lacked it and takes none from a side, so this
      // ends; the bound is a guard.
      for (std::size_t round = 0; round <= images_with.size() * 2; ++round) {
        bool changed = false;
        for (std::size_t c = 0; c < images_with.size(); ++c) {
          if (images_with[c] < 2) continue;
          for (bool to_test : {true, false}) {
            if (count_in(to_test, c) == 0 && bring(c, to_test)) changed = true;
          }
        }
        if (!changed) break;
      }
    }

    if (grouped) {
      // Groups: swaps of a test group for a train group that bring the counts (and the size)
      // nearer their targets and take no class from a side, in `order`, until none does; at
      // most 4 million candidate swaps, so that a dataset of many groups still splits in about
      // a second.
      std::size_t budget = 4'000'000;
      for (bool improved = true; improved && budget > 0;) {
        improved = false;
        std::vector<std::size_t> train_units;
        for (std::size_t u : order) {
          if (!in_test[u]) train_units.push_back(u);
        }
        for (std::size_t a : order) {
          if (!in_test[a]) continue;
          for (std::size_t b : train_units) {
            if (budget == 0) break;
            if (in_test[b]) continue;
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
  }

  SplitResult r;
  for (std::size_t u = 0; u < units.size(); ++u) {
    for (std::size_t k : units[u].images) (in_test[u] ? r.test : r.train).push_back(ds.ids[k]);
  }
  std::sort(r.train.begin(), r.train.end());
  std::sort(r.test.begin(), r.test.end());
  return r;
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

}  // namespace vmrd

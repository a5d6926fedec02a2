#include "vmrd/validators/split.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <regex>
#include <set>
#include <stdexcept>

#include "vmrd/classes.hpp"

namespace vmrd::validators {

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

SplitResult make_split(const Dataset& ds, const SplitOptions& options) {
  if (!(options.test_ratio > 0 && options.test_ratio < 1)) {
    throw std::invalid_argument("the test ratio must be between 0 and 1 (exclusive)");
  }
  const std::size_t n = ds.ids.size();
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
    for (Unit& u : units) {
      std::size_t objects = 0;
      for (std::size_t k : u.images) objects += ds.annotations[k].objects.size();
      u.bucket = static_cast<std::size_t>(std::llround(double(objects) / double(u.images.size())));
    }
  }

  const std::size_t target = static_cast<std::size_t>(std::llround(options.test_ratio * double(n)));
  std::vector<bool> in_test(units.size(), false);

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

  if (options.stratify == Stratify::classes) {
    // Classes per unit, and in how many images each class appears.
    std::vector<std::set<std::string>> unit_classes(units.size());
    std::map<std::string, std::size_t> images_with;
    for (std::size_t u = 0; u < units.size(); ++u) {
      for (std::size_t k : units[u].images) {
        std::set<std::string> here;
        for (const Object& o : ds.annotations[k].objects) here.insert(class_key(o.name));
        for (const std::string& c : here) ++images_with[c];
        unit_classes[u].insert(here.begin(), here.end());
      }
    }
    // Units holding each class on each side (index 1: test), kept up to date by move().
    std::map<std::string, std::size_t> units_with[2];
    for (std::size_t u = 0; u < units.size(); ++u) {
      for (const std::string& c : unit_classes[u]) ++units_with[in_test[u] ? 1 : 0][c];
    }
    auto count_in = [&](bool test, const std::string& c) { return units_with[test ? 1 : 0][c]; };
    auto move = [&](std::size_t u, bool to_test) {
      for (const std::string& c : unit_classes[u]) {
        --units_with[in_test[u] ? 1 : 0][c];
        ++units_with[to_test ? 1 : 0][c];
      }
      in_test[u] = to_test;
    };
    // Moving unit u away from its side must not empty that side of a class it holds.
    auto can_leave = [&](std::size_t u) {
      for (const std::string& c : unit_classes[u]) {
        if (images_with[c] >= 2 && count_in(in_test[u], c) == 1) return false;
      }
      return true;
    };
    for (int round = 0; round < 4; ++round) {
      bool changed = false;
      for (const auto& [c, images] : images_with) {
        if (images < 2) continue;
        for (bool test_side : {true, false}) {
          if (count_in(test_side, c) > 0) continue;
          // Bring one unit holding c to test_side, and send back one of the same size that can go.
          std::vector<std::size_t> from, back;
          for (std::size_t u = 0; u < units.size(); ++u) {
            if (in_test[u] != test_side && unit_classes[u].count(c) && can_leave(u))
              from.push_back(u);
            if (in_test[u] == test_side && !unit_classes[u].count(c) && can_leave(u))
              back.push_back(u);
          }
          bool done = false;
          for (std::size_t a : from) {
            for (std::size_t b : back) {
              if (units[a].images.size() != units[b].images.size()) continue;
              move(a, test_side);
              move(b, !test_side);
              done = changed = true;
              break;
            }
            if (done) break;
          }
        }
      }
      if (!changed) break;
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

}  // namespace vmrd::validators

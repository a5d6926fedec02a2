// The random draws of the scene engine, in one place: every draw of an image comes from its own
// generator (vmrd/scene/synth.hpp), so these take it as an argument.
#pragma once

#include <cstddef>
#include <random>

namespace vmrd::scene_random {

// A uniform draw in [lo, hi); lo itself, without a draw, when the range is empty.
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo == hi ? lo : std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A uniform draw of a position in [0, n), n >= 1.
inline std::size_t pick(std::mt19937_64& rng, std::size_t n) {
  return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
}

}  // namespace vmrd::scene_random

// Procedural variants of object models, so that a class is not one mesh (docs/synthetic-data.md,
// "Variants"): a model scaled within its class's range of sizes and proportions, its main colour
// drawn from a palette that suits the class, and for some classes a printed band or side label.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "vmrd/scene/object_model.hpp"

namespace vmrd {

// A variant of `base`, drawn from `rng`:
// - scaled by s (all axes) and h (z only), each uniform in the class's range; part positions and
//   box sizes and cylinder lengths follow diag(s, s, s h) along their axes; a cylinder's radius
//   follows its vertical extent when it stands (s) or lies (s h), so that faces that touched
//   still touch, else the geometric mean across its axis; a sphere's radius follows its height
//   (s h). The mass follows the parts' summed volume (the density kept) and the centre of mass
//   moves with the geometry, by diag(s, s, s h);
// - the main colour (of the largest part; for notebooks, of the largest part not of the pages'
//   colour: the covers) replaced by a palette colour of the class, at 85% to 110%
//   brightness; other colours within 5%;
// - for bottles, cans and cups, a printed band (half the time) around the main upright cylinder,
//   0.6 mm proud of it; for boxes, notebooks and toothpaste, a label (half the time) on a side
//   face of the main box, 0.4 mm proud of it and 0.1 mm into it: neither shares a face with the
//   model nor raises its top. A band or label is a part of link "label_variant", not graspable,
//   of 700 kg/m3.
// The frame is normalised again (object_model.hpp). Classes outside VMRD's 31 get s in [0.9,
// 1.1], h = 1, and their colours within 10%. `base.source` gains nothing: with_variants names
// variants.
ObjectModel vary_model(const ObjectModel& base, std::mt19937_64& rng);

// The seed of the variants `vmrd synth` uses: fixed, so that a model's variants are the same in
// every dataset.
inline constexpr std::uint64_t kVariantSeed = 0x766d72642d766172ULL;

// `library` with `count` variants after each builtin model (source "builtin:..."), named
// "<source>#1" to "<source>#count". Variant k of a model is drawn from a generator seeded by
// (seed, the model's source, k), so it does not depend on the rest of the library. Other models
// (a user's) are kept as they are, with no variants.
std::vector<ObjectModel> with_variants(const std::vector<ObjectModel>& library, int count,
                                       std::uint64_t seed = kVariantSeed);

}  // namespace vmrd

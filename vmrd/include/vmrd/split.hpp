// `vmrd split`: two split lists, deterministic for a seed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "vmrd/types.hpp"

namespace vmrd {

enum class Stratify { none, objects, classes };

struct SplitOptions {
  double test_ratio = 0.1;  // share of images in the second split, in (0, 1)
  std::uint64_t seed = 0;
  Stratify stratify = Stratify::objects;
  // Ids sharing this regex's first capture group stay in one split (empty: no grouping). An id
  // that does not match is a group of its own.
  std::string group;
};

struct SplitResult {
  std::vector<std::string> train, test;  // ids, sorted
  bool operator==(const SplitResult&) const = default;
};

// Splits the dataset's loaded ids. The same dataset, options and seed give the same result on
// every machine (the random numbers come from std::mt19937_64 through our own shuffling, not
// from the standard library's implementation-defined distributions, and the arithmetic that
// decides is exact or one correctly rounded operation).
//  - none: a shuffle; the test split gets test_split_size(ratio, images) images.
//  - objects: the same within each objects-per-image count, the counts' shares made to add up
//    by largest remainder, so both splits keep the distribution as far as counts allow: each
//    count's test images are within one of ratio x its images.
//  - classes: objects, then swaps (one image for one) until every class that appears in at least
//    two images appears in both splits, where that is possible; a swap never carries a count
//    more than one image from ratio x its images, nor changes the split's size.
// With `group`, whole groups move together and the test split gets test_split_size(...) images
// give or take half the largest group (more only where a split would be empty otherwise; neither
// is). With none: the groups in a shuffled order, each taken when that brings the size nearer the
// target. Stratified: the groups in a shuffled order, largest first, each to the side that keeps
// every objects-per-image count nearest its share of the images placed so far; then (after the
// class swaps, for classes, which may swap groups of other sizes within the size bound) swaps of
// a test group for a train group while one brings the counts and the size nearer their targets
// and takes no class from a side.
// Throws std::invalid_argument for a ratio outside (0, 1), fewer than 2 images, a ratio that
// leaves a split empty, a bad regex, or a regex that puts every image in one group.
SplitResult make_split(const Dataset& dataset, const SplitOptions& options);

// The images the test split gets without `group`: round(ratio x images). A split of `images`
// images is possible when this is in [1, images - 1].
std::size_t test_split_size(double ratio, std::size_t images);

// Objects-per-image histogram and per-class image counts of one side, for reporting.
struct SplitSide {
  std::map<std::size_t, std::size_t> objects_per_image;
  std::map<std::string, std::size_t> images_per_class;  // class key -> images
};
SplitSide describe_split(const Dataset& dataset, const std::vector<std::string>& ids);

// What `vmrd split` prints about a split before writing its lists: each side's images and share,
// the share of each side's images with each objects-per-image count, and the classes in at least
// two images that are in both sides (naming those that are not). `first_name` names r.train,
// `second_name` r.test. Every line ends with a line break.
std::string format_split_summary(const Dataset& dataset, const SplitResult& r,
                                 const std::string& first_name, const std::string& second_name);

}  // namespace vmrd

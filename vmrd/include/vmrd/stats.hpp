// Dataset statistics (`vmrd stats`).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "vmrd/types.hpp"

namespace vmrd {

struct DatasetStats {
  std::size_t images = 0;
  std::size_t objects = 0;
  std::size_t difficult = 0;
  // Distinct (parent, child) pairs named by either object's lists (see support_edges).
  std::size_t relations = 0;
  // Images whose relations form a cycle (they have no pick order).
  std::size_t images_with_cycles = 0;
  // Objects per class, in the dataset's class-list order (every class, zeros included), then
  // names not in the list (as class_key gives them), sorted.
  std::vector<std::pair<std::string, std::size_t>> objects_per_class;
  std::map<std::size_t, std::size_t> objects_per_image;    // object count -> images
  std::map<std::size_t, std::size_t> relations_per_image;  // relations -> images
  std::map<std::size_t, std::size_t> pick_layers;          // number of layers -> images
  bool operator==(const DatasetStats&) const = default;
};

DatasetStats compute_stats(const Dataset& dataset);

// What `vmrd stats --json` prints (without the final line break): one JSON object with the root
// and split given (null when `split` is empty), the counts, objects per class, the histograms
// (count as a string key -> images) and the images of each of the dataset's splits, laid out as
// vmrd/json_text.hpp writes JSON (written by hand: vmrd::core depends on no JSON library).
std::string format_stats_json(const Dataset& dataset, const DatasetStats& stats,
                              const std::string& root, const std::string& split);

}  // namespace vmrd

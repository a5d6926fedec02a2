#include "vmrd/stats.hpp"

#include "vmrd/classes.hpp"
#include "vmrd/json_text.hpp"
#include "vmrd/relation_graph.hpp"

namespace vmrd {

DatasetStats compute_stats(const Dataset& ds) {
  DatasetStats s;
  s.images = ds.annotations.size();
  std::map<std::string, std::size_t> position;  // class key -> position in objects_per_class
  for (const std::string& name : ds.classes) {
    position.emplace(class_key(name), s.objects_per_class.size());
    s.objects_per_class.emplace_back(name, 0);
  }
  std::map<std::string, std::size_t> unknown;
  for (const Annotation& ann : ds.annotations) {
    s.objects += ann.objects.size();
    ++s.objects_per_image[ann.objects.size()];
    for (const Object& o : ann.objects) {
      if (o.difficult) ++s.difficult;
      std::string key = class_key(o.name);
      auto it = position.find(key);
      if (it != position.end()) {
        ++s.objects_per_class[it->second].second;
      } else {
        ++unknown[key];
      }
    }
    const std::size_t relations = support_edges(ann).size();
    s.relations += relations;
    ++s.relations_per_image[relations];
    try {
      ++s.pick_layers[pick_layers(ann).size()];
    } catch (const CycleError&) {
      ++s.images_with_cycles;
    }
  }
  for (auto& [name, count] : unknown) s.objects_per_class.emplace_back(name, count);
  return s;
}

namespace {

// A histogram as a JSON object: count (as a string key) -> images.
std::string histogram_json(const std::map<std::size_t, std::size_t>& h) {
  JsonObject o;
  for (auto [count, images] : h) o.set(std::to_string(count), std::to_string(images));
  return o.text();
}

}  // namespace

std::string format_stats_json(const Dataset& dataset, const DatasetStats& s,
                              const std::string& root, const std::string& split) {
  JsonObject j;
  j.set("root", json_string(root));
  j.set("split", split.empty() ? "null" : json_string(split));
  j.set("images", std::to_string(s.images));
  j.set("objects", std::to_string(s.objects));
  j.set("difficult", std::to_string(s.difficult));
  j.set("relations", std::to_string(s.relations));
  j.set("images_with_cycles", std::to_string(s.images_with_cycles));
  JsonObject per_class;
  for (const auto& [name, count] : s.objects_per_class) per_class.set(name, std::to_string(count));
  j.set("objects_per_class", per_class.text());
  j.set("objects_per_image", histogram_json(s.objects_per_image));
  j.set("relations_per_image", histogram_json(s.relations_per_image));
  j.set("pick_layers_per_image", histogram_json(s.pick_layers));
  JsonObject splits;
  for (const auto& [name, ids] : dataset.splits) splits.set(name, std::to_string(ids.size()));
  j.set("splits", splits.text());
  return j.text();
}

}  // namespace vmrd

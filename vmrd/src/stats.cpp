#include "vmrd/stats.hpp"

#include "vmrd/classes.hpp"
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

}  // namespace vmrd

// Visual Genome style scene graphs of VMRD annotations.
#include "vmrd/conversions/scene_graph.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>

#include "json_text.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {

namespace {

using json = nlohmann::json;

}  // namespace

std::string format_scene_graphs(const Dataset& ds, ConversionReport& report) {
  json out = json::array();
  std::int64_t next_object = 1, next_relationship = 1;
  std::size_t dangling = 0, flagged = 0;
  const std::size_t n = std::min(ds.ids.size(), ds.annotations.size());
  for (std::size_t k = 0; k < n; ++k) {
    const Annotation& ann = ds.annotations[k];
    const std::int64_t first = next_object;
    json objects = json::array();
    for (const Object& o : ann.objects) {
      const int pos = class_position(ds.classes, o.name);
      const std::string name =
          pos >= 0 ? ds.classes[static_cast<std::size_t>(pos)] : class_key(o.name);
      objects.push_back({{"object_id", next_object++},
                         {"names", {name}},
                         {"x", json_number(o.box.xmin - 1)},
                         {"y", json_number(o.box.ymin - 1)},
                         {"w", json_number(o.box.xmax - o.box.xmin + 1)},
                         {"h", json_number(o.box.ymax - o.box.ymin + 1)},
                         {"vmrd_index", o.index}});
      if (o.difficult || o.truncated != 0 || o.pose != "Unspecified") ++flagged;
    }
    json relationships = json::array();
    for (const auto& [parent, child] : relation_pairs(ann, &dangling)) {
      relationships.push_back({{"relationship_id", next_relationship++},
                               {"predicate", "on"},
                               {"subject_id", first + static_cast<std::int64_t>(child)},
                               {"object_id", first + static_cast<std::int64_t>(parent)}});
    }
    out.push_back({{"image_id", k + 1},
                   {"vmrd_id", ds.ids[k]},
                   {"file_name",
                    ann.has_filename && !ann.filename.empty() ? ann.filename : ds.ids[k] + ".jpg"},
                   {"width", ann.size.width},
                   {"height", ann.size.height},
                   {"objects", std::move(objects)},
                   {"relationships", std::move(relationships)}});
  }
  if (const std::size_t grasps = count_grasps(ds); grasps > 0) {
    report.dropped.push_back(count_of(grasps, "grasp", "grasps") +
                             " (scene graphs have no grasp rectangles)");
  }
  std::size_t extras = 0;
  const std::string names = describe_extras(ds, &extras);
  if (extras > 0) {
    report.dropped.push_back(count_of(extras, "unknown XML element", "unknown XML elements") +
                             " (" + names + ")");
  }
  if (flagged > 0) {
    report.dropped.push_back("the pose/truncated/difficult flags of " +
                             count_of(flagged, "object", "objects") +
                             " (scene graphs have no such fields)");
  }
  std::size_t attributes = 0;
  for (const Annotation& ann : ds.annotations) attributes += ann.attributes.size();
  if (attributes > 0) {
    report.dropped.push_back(count_of(attributes, "attribute", "attributes") +
                             " of <annotation> (such as verified=\"yes\"; scene graphs have no "
                             "such field)");
  }
  if (dangling > 0) {
    report.dropped.push_back(count_of(dangling, "relation", "relations") +
                             " naming an <index> that no object of the image has");
  }
  return out.dump(1, '\t', false, json::error_handler_t::replace) + "\n";
}

void write_scene_graphs(const Dataset& ds, const std::filesystem::path& path,
                        ConversionReport& report) {
  write_file_atomic(path, format_scene_graphs(ds, report));
}

}  // namespace vmrd

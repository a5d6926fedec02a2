#include "vmrd_json.hpp"

#include <filesystem>
#include <map>
#include <system_error>
#include <utility>

#include "json_text.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/grasp_io.hpp"

namespace vmrd {

ImageGrasps image_grasps(const Dataset& ds, const std::string& id, const Annotation& ann,
                         std::size_t& dangling_grasps) {
  using json = nlohmann::json;
  ImageGrasps out;
  if (ds.root.empty()) return out;
  std::error_code ec;
  const std::filesystem::path path = grasp_path(ds.root, id);
  if (!std::filesystem::is_regular_file(path, ec)) return out;
  std::map<int, std::size_t> position;
  for (std::size_t p = 0; p < ann.objects.size(); ++p) position.emplace(ann.objects[p].index, p);
  out.grasps.emplace(ann.objects.size(), json::array());
  out.lines.assign(ann.objects.size(), json::array());
  std::size_t line = 0, last_object = 0;
  for (const Grasp& g : read_grasps(path)) {
    ++line;
    const auto at = position.find(g.object_index);
    if (at == position.end()) {
      ++dangling_grasps;
      continue;
    }
    out.in_order = out.in_order && at->second >= last_object;
    last_object = at->second;
    json corners = json::array();
    for (const Point& c : g.corners) {
      corners.push_back(json_number(c.x));
      corners.push_back(json_number(c.y));
    }
    (*out.grasps)[at->second].push_back(std::move(corners));
    out.lines[at->second].push_back(line);
  }
  return out;
}

void read_kept_fields(const nlohmann::json& obj, const std::string& prefix, const std::string& at,
                      const JsonReader& r, Annotation& ann) {
  using json = nlohmann::json;
  if (const json* f = r.find(obj, "vmrd_folder")) {
    ann.folder = r.string(*f, prefix + "vmrd_folder", at);
    ann.has_folder = true;
  }
  if (const json* f = r.find(obj, "vmrd_filename")) {
    ann.filename = r.string(*f, prefix + "vmrd_filename", at);
    ann.has_filename = true;
  }
  if (const json* attributes = r.find(obj, "vmrd_attributes")) {
    const std::string what =
        "\"" + prefix + "vmrd_attributes\" must be an array of [name, value] strings";
    if (!attributes->is_array()) r.fail(at, what);
    for (const json& pair : *attributes) {
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string() ||
          pair[0].get<std::string>().empty()) {
        r.fail(at, what);
      }
      ann.attributes.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
    }
  }
}

void report_kept_losses(const Dataset& ds, std::size_t dangling, std::size_t dangling_grasps,
                        ConversionReport& report) {
  if (dangling_grasps > 0) {
    report.dropped.push_back(count_of(dangling_grasps, "grasp", "grasps") +
                             " naming an <index> that no object of the image has");
  }
  std::size_t extras = 0;
  const std::string names = describe_extras(ds, &extras);
  if (extras > 0) {
    report.dropped.push_back(count_of(extras, "unknown XML element", "unknown XML elements") +
                             " (" + names + ")");
  }
  if (dangling > 0) {
    report.dropped.push_back(count_of(dangling, "relation", "relations") +
                             " naming an <index> that no object of the image has");
  }
}

}  // namespace vmrd

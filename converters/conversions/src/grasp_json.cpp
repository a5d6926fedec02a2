#include "grasp_json.hpp"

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

}  // namespace vmrd

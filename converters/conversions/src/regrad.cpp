// REGRAD -> VMRD. The direction of mrt.json and the box convention are argued in regrad.hpp and
// docs/conversions.md; this file only applies them.
#include "vmrd/conversions/regrad.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_text.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_header.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // keeps mrt.json's key order, so children keep file order

// The k of "<model_name>-<k>", or nullopt.
std::optional<int> node_number(std::string_view name) {
  const std::size_t dash = name.rfind('-');
  if (dash == std::string_view::npos || dash + 1 == name.size()) return std::nullopt;
  const std::string_view digits = name.substr(dash + 1);
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  int k = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return k;
}

struct Edge {
  int support = 0;  // the object underneath (VMRD parent)
  int resting = 0;  // the object on it (VMRD child)
};

struct Scene {
  std::map<std::string, int> number;  // mrt.json name -> k
  std::vector<Edge> edges;            // in file order
};

Scene parse_mrt(std::string_view text, const std::string& source) {
  const Json root = parse_json_text<Json>(text, source);
  if (!root.is_object()) {
    throw ParseError(source, 0, 0,
                     "the top level must be an object mapping \"<name>-<k>\" to a list of names");
  }
  Scene scene;
  std::map<int, std::string> name_of;
  for (const auto& item : root.items()) {
    const std::string& name = item.key();
    const std::optional<int> k = node_number(name);
    if (!k) throw ParseError(source, 0, 0, in_quotes(name) + ": a name must end in -<number>");
    const auto [other, fresh] = name_of.emplace(*k, name);
    if (!fresh) {
      throw ParseError(source, 0, 0,
                       in_quotes(name) + ": number " + std::to_string(*k) + " is also " +
                           in_quotes(other->second));
    }
    scene.number.emplace(name, *k);
  }
  const char* listed = kRegradListNamesSupports ? "parent" : "child";
  for (const auto& item : root.items()) {
    const std::string& name = item.key();
    const Json& list = item.value();
    if (!list.is_array()) {
      throw ParseError(source, 0, 0, in_quotes(name) + ": the value must be a list of names");
    }
    for (const Json& entry : list) {
      if (!entry.is_string()) {
        throw ParseError(
            source, 0, 0,
            in_quotes(name) + ": the list must hold names (strings), not " + entry.dump());
      }
      const std::string& other = entry.get_ref<const std::string&>();
      const auto found = scene.number.find(other);
      if (found == scene.number.end()) {
        throw ParseError(source, 0, 0,
                         in_quotes(name) + ": " + listed + " " + in_quotes(other) +
                             " is not an object of the scene");
      }
      const int key_k = scene.number.at(name);
      if (kRegradListNamesSupports) {
        scene.edges.push_back({found->second, key_k});
      } else {
        scene.edges.push_back({key_k, found->second});
      }
    }
  }
  return scene;
}

bool present(const Json& entry, const char* key) {
  const auto it = entry.find(key);
  return it != entry.end() && !it->is_null();
}

}  // namespace

RegradView parse_regrad_view(std::string_view info_json, std::string_view mrt_json,
                             const std::string& info_source, const std::string& mrt_source) {
  const Scene scene = parse_mrt(mrt_json, mrt_source);
  const Json info = parse_json_text<Json>(info_json, info_source);
  if (!info.is_array()) {
    throw ParseError(info_source, 0, 0, "the top level must be a list of objects");
  }

  RegradView view;
  view.annotation.folder = "REGRAD";
  view.annotation.has_filename = false;
  view.annotation.has_size = false;
  std::set<int> visible;
  std::set<int> seen;
  for (std::size_t i = 0; i < info.size(); ++i) {
    const Json& entry = info[i];
    std::string at = "[" + std::to_string(i) + "]";
    if (!entry.is_object()) throw ParseError(info_source, 0, 0, at + ": must be an object");
    const auto obj_id = entry.find("obj_id");
    if (obj_id == entry.end() || !obj_id->is_number_integer() ||
        (obj_id->is_number_unsigned() && obj_id->get<std::uint64_t>() > 2147483647u) ||
        obj_id->get<std::int64_t>() < 0 || obj_id->get<std::int64_t>() > 2147483647) {
      throw ParseError(info_source, 0, 0,
                       at + ": \"obj_id\" must be a non-negative integer (10 k + 1)");
    }
    const int id = static_cast<int>(obj_id->get<std::int64_t>());
    at += " (obj_id " + std::to_string(id) + ")";
    const auto model = entry.find("model_name");
    if (model == entry.end() || !model->is_string()) {
      throw ParseError(info_source, 0, 0, at + ": \"model_name\" must be a string");
    }
    const std::string& name = model->get_ref<const std::string&>();
    const int k = id / 10;  // obj_id = 10 k + 1, as the VMRN loader reads it
    const std::string key = name + "-" + std::to_string(k);
    const auto number = scene.number.find(key);
    if (number == scene.number.end()) {
      throw ParseError(
          info_source, 0, 0,
          at + ": " + in_quotes(key) + " is not an object of the scene (" + mrt_source + ")");
    }
    if (!seen.insert(k).second) {
      throw ParseError(info_source, 0, 0, at + ": " + in_quotes(key) + " is listed twice");
    }
    if (present(entry, "6D_pose")) ++view.poses;
    if (present(entry, "segmentation")) ++view.segmentations;
    if (present(entry, "MinAreaRect") || present(entry, "minAreaRect")) ++view.min_area_rects;

    const auto bbox = entry.find("bbox");
    if (bbox == entry.end()) throw ParseError(info_source, 0, 0, at + ": has no \"bbox\"");
    if (bbox->is_null()) continue;  // not visible in this view
    const char* shape = ": \"bbox\" must be null or four numbers [x_min, y_min, x_max, y_max]";
    if (!bbox->is_array() || bbox->size() != 4) throw ParseError(info_source, 0, 0, at + shape);
    double v[4];
    for (std::size_t c = 0; c < 4; ++c) {
      const Json& x = (*bbox)[c];
      if (!x.is_number() || !std::isfinite(x.get<double>())) {
        throw ParseError(info_source, 0, 0, at + shape);
      }
      v[c] = x.get<double>();
    }
    if (v[0] > v[2] || v[1] > v[3]) {
      throw ParseError(info_source, 0, 0, at + ": \"bbox\" has x_min > x_max or y_min > y_max");
    }
    Object object;
    object.name = name;
    // REGRAD: 0-based first and last pixel (inclusive); VMRD: 1-based inclusive.
    object.box = {v[0] + 1, v[1] + 1, v[2] + 1, v[3] + 1};
    object.index = k;
    view.annotation.objects.push_back(std::move(object));
    visible.insert(k);
  }

  for (Object& object : view.annotation.objects) {
    for (const Edge& e : scene.edges) {
      if (e.resting == object.index && visible.count(e.support)) {
        object.parents.push_back(e.support);
      }
      if (e.support == object.index && visible.count(e.resting)) {
        object.children.push_back(e.resting);
      }
    }
  }
  view.hidden_objects = scene.number.size() - visible.size();
  for (const Edge& e : scene.edges) {
    if (!visible.count(e.support) || !visible.count(e.resting)) ++view.hidden_relations;
  }
  return view;
}

namespace {

std::vector<fs::path> sorted_folders(const fs::path& folder) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    if (e.is_directory()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void count(std::vector<std::string>& out, std::size_t n, const std::string& what) {
  if (n > 0) out.push_back(std::to_string(n) + " " + what);
}

}  // namespace

Dataset import_regrad(const fs::path& input, ConversionReport& report,
                      std::vector<fs::path>* images_out) {
  std::error_code ec;
  if (!fs::is_directory(input, ec)) {
    throw ParseError(input.string(), 0, 0, "not a folder (expected a REGRAD split folder)");
  }
  struct Entry {
    std::string id;
    Annotation annotation;
    fs::path image;  // the view's rgb.jpg, when there is one
  };
  std::vector<Entry> entries;
  std::set<std::string> classes;
  std::size_t hidden_objects = 0, hidden_relations = 0, poses = 0, segmentations = 0, rects = 0;
  std::size_t depth = 0, segment_images = 0, cameras = 0, states = 0, grasp_files = 0;
  std::size_t images = 0, scenes = 0, skipped_views = 0;
  for (const fs::path& scene : sorted_folders(input)) {
    const fs::path mrt_path = scene / "mrt.json";
    if (!fs::is_regular_file(mrt_path, ec)) continue;
    ++scenes;
    const std::string scene_name = scene.filename().string();
    const std::string mrt_source = (fs::path(scene_name) / "mrt.json").string();
    const std::string mrt_text = read_file(mrt_path);
    if (fs::is_regular_file(scene / "final_state.json", ec)) ++states;
    for (const fs::path& view_folder : sorted_folders(scene)) {
      const fs::path info_path = view_folder / "info.json";
      if (!fs::is_regular_file(info_path, ec)) {
        ++skipped_views;
        continue;
      }
      const std::string view_name = view_folder.filename().string();
      const std::string info_source = (fs::path(scene_name) / view_name / "info.json").string();
      RegradView view = parse_regrad_view(read_file(info_path), mrt_text, info_source, mrt_source);
      hidden_objects += view.hidden_objects;
      hidden_relations += view.hidden_relations;
      poses += view.poses;
      segmentations += view.segmentations;
      rects += view.min_area_rects;
      for (const fs::directory_entry& f : fs::directory_iterator(view_folder)) {
        const std::string file = f.path().filename().string();
        const std::string ext = f.path().extension().string();
        if (file == "depth.png") ++depth;
        if (file == "segment.jpg" || file == "segment.png") ++segment_images;
        if (file == "camera_info.json") ++cameras;
        if (ext == ".npy" || ext == ".npz" || ext == ".pkl") ++grasp_files;
      }
      Entry entry;
      entry.id = scene_name + "_" + view_name;
      entry.annotation = std::move(view.annotation);
      entry.annotation.filename = entry.id + ".jpg";
      entry.annotation.has_filename = true;
      const fs::path rgb = view_folder / "rgb.jpg";
      if (fs::is_regular_file(rgb, ec)) {
        ++images;
        entry.image = rgb;
        const ImageHeader header = read_image_header(rgb);
        entry.annotation.size = {header.width, header.height,
                                 header.channels > 0 ? header.channels : 3};
        entry.annotation.has_size = true;
      }
      for (const Object& o : entry.annotation.objects) classes.insert(o.name);
      entries.push_back(std::move(entry));
    }
  }
  if (scenes == 0) {
    throw ParseError(input.string(), 0, 0, "no <scene>/mrt.json in this folder");
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.id < b.id; });

  Dataset dataset;
  dataset.root = input;
  dataset.classes.assign(classes.begin(), classes.end());
  dataset.has_class_file = true;
  if (images_out) images_out->clear();
  for (Entry& e : entries) {
    dataset.ids.push_back(e.id);
    dataset.annotations.push_back(std::move(e.annotation));
    if (images_out) images_out->push_back(std::move(e.image));
  }
  dataset.splits["all"] = dataset.ids;

  std::vector<std::string>& d = report.dropped;
  count(d, hidden_objects,
        "objects of a scene not visible in a view (\"bbox\": null or not listed), left out of it");
  count(d, hidden_relations, "relations with an object not visible in the view");
  count(d, poses, "6D poses (\"6D_pose\")");
  count(d, segmentations, "segmentation pixel lists (\"segmentation\")");
  count(d, rects, "minimum-area rectangles (\"MinAreaRect\")");
  count(d, depth, "depth images (depth.png)");
  count(d, segment_images, "segmentation images (segment.jpg)");
  count(d, cameras, "camera parameter files (camera_info.json)");
  count(d, states, "scene state files (final_state.json)");
  count(d, grasp_files, "grasp files in REGRAD's own format (.npy, .npz, .pkl)");
  report.notes.push_back("images: looked for <scene>/<view>/rgb.jpg below " + input.string() +
                         ": found " + std::to_string(images) + " of " +
                         std::to_string(dataset.ids.size()));
  if (skipped_views > 0) {
    report.notes.push_back(std::to_string(skipped_views) +
                           " folders in scenes have no info.json and were skipped");
  }
  return dataset;
}

}  // namespace vmrd

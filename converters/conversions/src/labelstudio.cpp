// Label Studio JSON tasks and their labeling config, written. Label Studio rewrites an
// annotation's results when it is saved but keeps a task's data and the region ids: what VMRD
// holds beyond the boxes and relations rides in the data, by region id (the reader is
// labelstudio_read.cpp).
#include "vmrd/conversions/labelstudio.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "json_text.hpp"
#include "labelstudio_common.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/image_header.hpp"
#include "vmrd/json_text.hpp"
#include "vmrd_json.hpp"

namespace fs = std::filesystem;

namespace vmrd {

using namespace labelstudio_detail;

namespace {

using json = nlohmann::json;

// A value for an XML attribute in double quotes.
std::string xml_attribute(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\t':
        out += "&#9;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Strings on their way into the JSON, and those that had bytes that are not UTF-8 (reported).
class Texts {
 public:
  std::string operator()(const std::string& s) {
    bool replaced = false;
    std::string out = valid_utf8(s, &replaced);
    if (replaced) bad_.insert(s);
    return out;
  }
  std::size_t bad() const { return bad_.size(); }

 private:
  std::set<std::string> bad_;
};

// The labels: the class list in order, then any class an object names that the list lacks.
struct Categories {
  std::vector<std::string> list;
  std::vector<std::string> added;

  int of(const std::string& name) const { return class_position(list, name); }
};

Categories categories_of(const Dataset& ds) {
  Categories c{ds.classes, {}};
  const std::size_t n = std::min(ds.ids.size(), ds.annotations.size());
  for (std::size_t k = 0; k < n; ++k) {
    for (const Object& o : ds.annotations[k].objects) {
      if (c.of(o.name) >= 0) continue;
      c.list.push_back(class_key(o.name));
      c.added.push_back(class_key(o.name));
    }
  }
  return c;
}

// The size the percents of an image's boxes are of: its <size>, else its picture's.
std::pair<int, int> percent_size(const Dataset& ds, const std::string& id, const Annotation& ann) {
  if (ann.size.width > 0 && ann.size.height > 0) return {ann.size.width, ann.size.height};
  if (ann.objects.empty()) return {0, 0};
  std::error_code ec;
  if (!ds.root.empty() && fs::is_regular_file(image_path(ds.root, id), ec)) {
    try {
      const ImageHeader header = read_image_header(image_path(ds.root, id));
      if (header.width > 0 && header.height > 0) return {header.width, header.height};
    } catch (const ParseError&) {
      // said below
    }
  }
  const std::string where = ds.root.empty() ? id : annotation_path(ds.root, id).string();
  throw std::runtime_error(where +
                           ": no image size (<size> is missing or zero and there is no picture to "
                           "read it from), and Label Studio's boxes are percents of it");
}

std::string region_id(std::size_t position) {
  return "o" + std::to_string(position + 1);
}

// What one task is written from.
struct TaskInput {
  const Dataset& ds;
  const std::string& id;
  const Annotation& ann;
  const Categories& categories;
  std::string image;
};

// A rectanglelabels result and the object's record in the data.
void write_object(const Object& o, std::size_t p, int w, int h, const TaskInput& in,
                  ImageGrasps& grasps, Texts& text, json& result, json& records) {
  const std::string label =
      label_of(in.categories.list[static_cast<std::size_t>(in.categories.of(o.name))]);
  const Percent pc = to_percent(o.box, w, h);
  result.push_back({{"id", region_id(p)},
                    {"type", "rectanglelabels"},
                    {"from_name", "label"},
                    {"to_name", "image"},
                    {"original_width", w},
                    {"original_height", h},
                    {"image_rotation", 0},
                    {"value",
                     {{"x", json_number(pc.x)},
                      {"y", json_number(pc.y)},
                      {"width", json_number(pc.width)},
                      {"height", json_number(pc.height)},
                      {"rotation", 0},
                      {"rectanglelabels", json::array({label})}}}});
  json record = {
      {"region", region_id(p)},   {"index", o.index},     {"difficult", o.difficult ? 1 : 0},
      {"truncated", o.truncated}, {"pose", text(o.pose)}, {"parents", o.parents},
      {"children", o.children}};
  if (text(o.name) != label) record["name"] = text(o.name);
  if (!(from_percent(pc, w, h) == o.box)) {
    record["box"] = {o.box.xmin, o.box.ymin, o.box.xmax, o.box.ymax};
  }
  if (grasps.grasps) {
    record["grasps"] = std::move((*grasps.grasps)[p]);
    if (!grasps.in_order) record["grasp_lines"] = std::move(grasps.lines[p]);
  }
  records.push_back(std::move(record));
}

// The task of one image.
json write_task(std::size_t k, const TaskInput& in, Texts& text, std::size_t& dangling,
                std::size_t& dangling_grasps) {
  const Annotation& ann = in.ann;
  json data = {{"image", text(in.image)}, {"vmrd_id", text(in.id)}};
  if (ann.has_size) data["vmrd_size"] = {ann.size.width, ann.size.height, ann.size.depth};
  if (ann.has_folder) data["vmrd_folder"] = text(ann.folder);
  if (ann.has_filename) data["vmrd_filename"] = text(ann.filename);
  if (!ann.attributes.empty()) {
    json attributes = json::array();
    for (const auto& [name, value] : ann.attributes)
      attributes.push_back({text(name), text(value)});
    data["vmrd_attributes"] = std::move(attributes);
  }
  const auto [w, h] = percent_size(in.ds, in.id, ann);
  ImageGrasps grasps = image_grasps(in.ds, in.id, ann, dangling_grasps);
  json result = json::array();
  json records = json::array();
  for (std::size_t p = 0; p < ann.objects.size(); ++p) {
    write_object(ann.objects[p], p, w, h, in, grasps, text, result, records);
  }
  // from_id rests on to_id: the child first.
  for (const auto& [parent, child] : relation_pairs(ann, &dangling)) {
    result.push_back({{"type", "relation"},
                      {"from_id", region_id(child)},
                      {"to_id", region_id(parent)},
                      {"direction", "right"},
                      {"labels", json::array({kRestsOn})}});
  }
  data["vmrd_objects"] = std::move(records);
  return {{"id", k + 1},
          {"data", std::move(data)},
          {"annotations", json::array({json{{"result", std::move(result)}}})}};
}

// The dataset's own (first task): the class list, whether it is a classes.txt, the splits of the
// first `n` ids (a split export keeps only its own ids; a list that loses every id is left out).
json dataset_record(const Dataset& ds, std::size_t n, Texts& text) {
  json classes = json::array();
  for (const std::string& c : ds.classes) classes.push_back(text(c));
  const std::set<std::string> written(ds.ids.begin(), ds.ids.begin() + static_cast<long>(n));
  json splits = json::object();
  for (const auto& [name, ids] : ds.splits) {
    json kept = json::array();
    for (const std::string& id : ids) {
      if (written.count(id)) kept.push_back(text(id));
    }
    if (kept.empty() && !ids.empty()) continue;
    splits[text(name)] = std::move(kept);
  }
  return {{"classes", std::move(classes)},
          {"class_file", ds.has_class_file},
          {"splits", std::move(splits)}};
}

void report_format_losses(const Dataset& ds, std::size_t dangling, std::size_t dangling_grasps,
                          const Texts& text, const std::vector<std::string>& added,
                          ConversionReport& report) {
  report_kept_losses(ds, dangling, dangling_grasps, report);
  if (text.bad() > 0) {
    report.dropped.push_back("the bytes that are not UTF-8 of " +
                             count_of(text.bad(), "name", "names") +
                             " (JSON holds text only: each is written as U+FFFD)");
  }
  if (!added.empty()) {
    std::string list;
    for (const std::string& c : added) list += (list.empty() ? "" : ", ") + json_string(c);
    report.notes.push_back("added " + count_of(added.size(), "label", "labels") +
                           " for classes not in the class list: " + list);
  }
}

}  // namespace

std::string format_labelstudio(const Dataset& ds, ConversionReport& report,
                               const fs::path& json_folder) {
  const Categories categories = categories_of(ds);
  Texts text;
  json tasks = json::array();
  std::size_t dangling = 0, dangling_grasps = 0;
  const std::size_t n = std::min(ds.ids.size(), ds.annotations.size());
  // data.image: where the image is, relative to the JSON file's folder (as COCO's file_name).
  const bool located = !ds.root.empty() && !json_folder.empty();
  const fs::path image_folder =
      located ? relative_to(ds.root / "JPEGImages", json_folder) : fs::path();
  for (std::size_t k = 0; k < n; ++k) {
    const std::string& id = ds.ids[k];
    const Annotation& ann = ds.annotations[k];
    TaskInput in{ds, id, ann, categories,
                 located
                     ? (image_folder / (id + ".jpg")).generic_string()
                     : (ann.has_filename && !ann.filename.empty() ? ann.filename : id + ".jpg")};
    json task = write_task(k, in, text, dangling, dangling_grasps);
    if (k == 0) task["data"]["vmrd_dataset"] = dataset_record(ds, n, text);
    tasks.push_back(std::move(task));
  }
  report_format_losses(ds, dangling, dangling_grasps, text, categories.added, report);
  return tasks.dump(1, '\t', false, json::error_handler_t::replace) + "\n";
}

std::string format_labelstudio_config(const Dataset& ds) {
  std::string out =
      "<View>\n"
      "  <Image name=\"image\" value=\"$image\"/>\n"
      "  <RectangleLabels name=\"label\" toName=\"image\">\n";
  std::set<std::string> seen;
  for (const std::string& c : categories_of(ds).list) {
    const std::string label = label_of(c);
    if (seen.insert(label).second) out += "    <Label value=\"" + xml_attribute(label) + "\"/>\n";
  }
  out +=
      "  </RectangleLabels>\n"
      "  <Relations>\n"
      "    <Relation value=\"rests on\"/>\n"
      "  </Relations>\n"
      "</View>\n";
  return out;
}

fs::path labelstudio_config_path(const fs::path& tasks_path) {
  fs::path config = tasks_path;
  config.replace_filename(tasks_path.stem().string() + ".labeling.xml");
  return config;
}

void write_labelstudio(const Dataset& ds, const fs::path& path, ConversionReport& report) {
  write_file_atomic(
      path, format_labelstudio(ds, report, path.has_parent_path() ? path.parent_path() : "."));
  write_file_atomic(labelstudio_config_path(path), format_labelstudio_config(ds));
}

}  // namespace vmrd

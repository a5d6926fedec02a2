// Label Studio JSON tasks, read: as format_labelstudio writes them or as Label Studio exports
// them. The reader works on nlohmann's JSON tree, as COCO's does, checks every key and type it
// uses and names the entry at fault (tasks[3].annotations[0].result[2]); syntax errors carry
// line:column from the parser's byte position. What a task's data says of a region gives back
// what Label Studio cannot hold, and a box edited there wins over what the data says of it.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <utility>

#include "json_reader.hpp"
#include "json_text.hpp"
#include "labelstudio_common.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/conversions/labelstudio.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/json_text.hpp"
#include "vmrd_json.hpp"

namespace fs = std::filesystem;

namespace vmrd {

using namespace labelstudio_detail;

namespace {

using json = nlohmann::json;

// The upright box around a box rotated by `degrees` (clockwise, about its top-left corner, as
// Label Studio turns it).
Box around_rotated(const Percent& p, double w, double h, double degrees) {
  const double a = degrees * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
  const double x0 = p.x * w / 100, y0 = p.y * h / 100;
  const double bw = p.width * w / 100, bh = p.height * h / 100;
  const double xs[4] = {x0, x0 + bw * c, x0 + bw * c - bh * s, x0 - bh * s};
  const double ys[4] = {y0, y0 + bw * s, y0 + bw * s + bh * c, y0 + bh * c};
  return {pixel_edge(*std::min_element(xs, xs + 4)) + 1,
          pixel_edge(*std::min_element(ys, ys + 4)) + 1, pixel_edge(*std::max_element(xs, xs + 4)),
          pixel_edge(*std::max_element(ys, ys + 4))};
}

// --- Image paths and URLs ----------------------------------------------------------------------

std::string percent_decoded(std::string_view s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k] == '%' && k + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[k + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[k + 2]))) {
      out += static_cast<char>(std::stoi(std::string(s.substr(k + 1, 2)), nullptr, 16));
      k += 2;
    } else {
      out += s[k];
    }
  }
  return out;
}

// Where a task's image is: a file (`path`: a plain path, or the path of a local-files URL) and
// its file name (of a URL: its last part, less the prefix Label Studio adds to uploads).
struct ImageRef {
  std::string path;
  std::string file_name;
};

ImageRef image_ref(const std::string& image) {
  const bool url = image.find("://") != std::string::npos || image.rfind("/data/", 0) == 0;
  if (!url) {
    const std::size_t slash = image.find_last_of("/\\");
    return {image, slash == std::string::npos ? image : image.substr(slash + 1)};
  }
  ImageRef ref;
  std::string path = image;
  const std::size_t d = image.find("?d=");
  if (image.rfind("/data/local-files/", 0) == 0 && d != std::string::npos) {
    path = percent_decoded(image.substr(d + 3));  // relative to Label Studio's document root
    ref.path = path;
  } else {
    path = path.substr(0, path.find_first_of("?#"));
  }
  const std::size_t slash = path.find_last_of('/');
  ref.file_name = percent_decoded(slash == std::string::npos ? path : path.substr(slash + 1));
  if (image.rfind("/data/upload/", 0) == 0 && ref.file_name.size() > 9 && ref.file_name[8] == '-' &&
      std::all_of(ref.file_name.begin(), ref.file_name.begin() + 8,
                  [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; })) {
    ref.file_name.erase(0, 9);  // "1a2b3c4d-00001.jpg": the uploaded 00001.jpg
  }
  return ref;
}

std::string file_stem(const std::string& file_name) {
  const std::size_t dot = file_name.find_last_of('.');
  return dot != std::string::npos && dot > 0 ? file_name.substr(0, dot) : file_name;
}

// --- What a task holds -----------------------------------------------------------------------

// An object as vmrd_objects carries it.
struct Record {
  int index = 0;
  bool difficult = false;
  int truncated = 0;
  std::string pose = "Unspecified";
  std::optional<std::vector<int>> parents, children;
  std::optional<std::string> name;
  std::optional<Box> box;
  // Its grasps, each with its line in the grasp file (INT64_MAX: none given).
  std::optional<std::vector<std::pair<std::int64_t, Grasp>>> grasps;
};

// A rectanglelabels result.
struct Region {
  std::string id;
  std::size_t category = 0;  // position in the class list
  Percent percent;
  int width = 0, height = 0;  // original_width, original_height
  double rotation = 0;
};

// A relation result: `from` rests on `to` (direction right).
struct Link {
  std::string from, to, direction;
  bool rests_on = true;
  std::string at;
};

// What parse_labelstudio has read so far, shared by its steps.
struct LsRead {
  Dataset ds;
  DatasetFiles found;
  std::map<std::string, std::size_t> id_of;
  std::map<std::string, std::size_t> class_of_label;  // label -> position in classes
  bool has_dataset = false;
  std::vector<std::string> added;
  std::size_t predictions = 0, other_annotations = 0, other_labels = 0, both_ways = 0;
  std::size_t not_boxes = 0, rotated = 0, lost_grasps = 0, split_entries_left = 0;
  std::map<std::string, std::size_t> other_types;
};

// The class of a label: the class whose label it is, else the class it names, else a new one.
std::size_t category_of(const std::string& label, const std::string& at, const JsonReader& r,
                        LsRead& s) {
  if (const auto it = s.class_of_label.find(label); it != s.class_of_label.end()) return it->second;
  const int pos = class_position(s.ds.classes, label);
  if (pos >= 0) return static_cast<std::size_t>(pos);
  if (!usable_class(label)) r.fail(at, "label " + json_string(label) + " is not a class name");
  s.ds.classes.push_back(label);
  s.added.push_back(label);
  s.class_of_label[label] = s.ds.classes.size() - 1;
  return s.ds.classes.size() - 1;
}

// The dataset's own record (vmrd_dataset, on the first task that has one): the class list.
void read_dataset_record(const json& tasks, const JsonReader& r, LsRead& s) {
  s.ds.classes = vmrd_classes();
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const json* data = tasks[k].is_object() ? r.find(tasks[k], "data") : nullptr;
    const json* rec = data && data->is_object() ? r.find(*data, "vmrd_dataset") : nullptr;
    if (!rec) continue;
    const std::string at = indexed("tasks", k) + ".data.vmrd_dataset";
    r.object(*rec, "data.vmrd_dataset", indexed("tasks", k));
    const json& classes = r.array(r.require(*rec, "classes", at), "classes", at);
    s.ds.classes.clear();
    std::set<std::string> keys;
    for (const json& c : classes) {
      const std::string name = r.string(c, "classes", at);
      if (!usable_class(name)) r.fail(at, json_string(name) + " is not a class name");
      if (!keys.insert(class_key(name)).second) {
        r.fail(at, "class " + json_string(name) + " is given twice");
      }
      s.ds.classes.push_back(name);
    }
    const json& class_file = r.require(*rec, "class_file", at);
    if (!class_file.is_boolean()) r.fail(at, "\"class_file\" must be true or false");
    s.ds.has_class_file = class_file.get<bool>();
    s.has_dataset = true;
    break;
  }
  for (std::size_t c = 0; c < s.ds.classes.size(); ++c) {
    s.class_of_label.emplace(label_of(s.ds.classes[c]), c);
  }
}

// The annotation of a task that is read: the latest that is not cancelled; the others counted.
const json* chosen_annotation(const json& task, const std::string& at, const JsonReader& r,
                              LsRead& s, std::string& list_at) {
  if (const json* p = r.find(task, "predictions"))
    s.predictions += r.array(*p, "predictions", at).size();
  const char* key = r.find(task, "annotations") ? "annotations" : "completions";
  const json* list = r.find(task, key);
  if (!list) return nullptr;
  r.array(*list, key, at);
  const json* best = nullptr;
  std::string best_time;
  for (std::size_t j = 0; j < list->size(); ++j) {
    const json& a = (*list)[j];
    const std::string a_at = at + "." + indexed(key, j);
    if (!a.is_object()) r.fail(a_at, "must be an object");
    r.array(r.require(a, "result", a_at), "result", a_at);
    if (const json* c = r.find(a, "was_cancelled")) {
      if (!c->is_boolean()) r.fail(a_at, "\"was_cancelled\" must be true or false");
      if (c->get<bool>()) continue;
    }
    std::string time;
    for (const char* t : {"updated_at", "created_at"}) {
      if (const json* v = r.find(a, t); v && time.empty()) time = r.string(*v, t, a_at);
    }
    if (!best || time >= best_time) {
      best = &a;
      best_time = time;
      list_at = a_at;
    }
  }
  s.other_annotations += list->size() - (best ? 1 : 0);
  return best;
}

// A rectanglelabels result.
Region read_region(const json& res, const std::string& at, const JsonReader& r, LsRead& s) {
  Region g;
  g.id = r.string(r.require(res, "id", at), "id", at);
  for (const char* key : {"original_width", "original_height"}) {
    const int v = r.small_integer(r.require(res, key, at), key, at);
    if (v <= 0) r.fail(at, "\"" + std::string(key) + "\" must be positive");
    (std::string(key) == "original_width" ? g.width : g.height) = v;
  }
  if (const json* ir = r.find(res, "image_rotation");
      ir && r.real(*ir, "image_rotation", at) != 0) {
    r.fail(at, "\"image_rotation\" must be 0 (the boxes of a rotated image are not read)");
  }
  const json& value = r.object(r.require(res, "value", at), "value", at);
  double* fields[4] = {&g.percent.x, &g.percent.y, &g.percent.width, &g.percent.height};
  const char* names[4] = {"x", "y", "width", "height"};
  for (int c = 0; c < 4; ++c) {
    *fields[c] =
        r.real(r.require(value, names[c], at, "value"), std::string("value.") + names[c], at);
  }
  if (!(g.percent.width > 0) || !(g.percent.height > 0)) {
    r.fail(at, "\"value.width\" and \"value.height\" must be positive");
  }
  if (const json* rot = r.find(value, "rotation")) {
    g.rotation = std::fmod(r.real(*rot, "value.rotation", at), 360.0);
  }
  const json& labels = r.require(value, "rectanglelabels", at, "value");
  if (!labels.is_array() || labels.size() != 1 || !labels[0].is_string()) {
    r.fail(at, "\"value.rectanglelabels\" must be one label");
  }
  g.category = category_of(labels[0].get<std::string>(), at, r, s);
  return g;
}

// A relation result.
Link read_link(const json& res, const std::string& at, const JsonReader& r) {
  Link l;
  l.at = at;
  l.from = r.string(r.require(res, "from_id", at), "from_id", at);
  l.to = r.string(r.require(res, "to_id", at), "to_id", at);
  l.direction = "right";
  if (const json* d = r.find(res, "direction")) l.direction = r.string(*d, "direction", at);
  if (l.direction != "right" && l.direction != "left" && l.direction != "bi") {
    r.fail(at, "\"direction\" must be \"right\", \"left\" or \"bi\"");
  }
  if (const json* labels = r.find(res, "labels")) {
    if (!labels->is_array()) r.fail(at, "\"labels\" must be an array of strings");
    bool rests_on = labels->empty();
    for (const json& v : *labels) rests_on = r.string(v, "labels", at) == kRestsOn || rests_on;
    l.rests_on = rests_on;
  }
  return l;
}

// The results of an annotation: its boxes (in order) and relations.
void read_results(const json& annotation, const std::string& at, const JsonReader& r, LsRead& s,
                  std::vector<Region>& regions, std::vector<Link>& links,
                  std::set<std::string>& other_ids) {
  const json& results = annotation.at("result");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const std::string r_at = at + "." + indexed("result", i);
    const json& res = results[i];
    if (!res.is_object()) r.fail(r_at, "must be an object");
    const std::string type = r.string(r.require(res, "type", r_at), "type", r_at);
    if (type == "rectanglelabels") {
      regions.push_back(read_region(res, r_at, r, s));
      if (!ids.insert(regions.back().id).second) {
        r.fail(r_at, "region id " + json_string(regions.back().id) + " is given twice");
      }
    } else if (type == "relation") {
      links.push_back(read_link(res, r_at, r));
    } else {
      ++s.other_types[type];
      if (const json* id = r.find(res, "id"); id && id->is_string()) {
        other_ids.insert(id->get<std::string>());
      }
    }
  }
}

// An entry of vmrd_objects.
Record read_record(const json& o, const std::string& at, const JsonReader& r) {
  if (!o.is_object()) r.fail(at, "must be an object");
  Record rec;
  rec.index = r.small_integer(r.require(o, "index", at), "index", at);
  if (const json* v = r.find(o, "difficult")) rec.difficult = r.flag(*v, "difficult", at);
  if (const json* v = r.find(o, "truncated")) rec.truncated = r.small_integer(*v, "truncated", at);
  if (const json* v = r.find(o, "pose")) rec.pose = r.string(*v, "pose", at);
  const json* parents = r.find(o, "parents");
  const json* children = r.find(o, "children");
  if (parents && children) {
    rec.parents = r.int_list(*parents, "parents", at);
    rec.children = r.int_list(*children, "children", at);
  }
  if (const json* v = r.find(o, "name")) rec.name = r.string(*v, "name", at);
  if (const json* v = r.find(o, "box")) {
    if (!v->is_array() || v->size() != 4) r.fail(at, "\"box\" must be four numbers");
    double b[4];
    for (std::size_t c = 0; c < 4; ++c) b[c] = r.real((*v)[c], "box", at);
    rec.box = Box{b[0], b[1], b[2], b[3]};
  }
  if (const json* g = r.find(o, "grasps")) {
    const std::string what =
        "\"grasps\" must be an array of grasps, each eight numbers x1, y1, ..., x4, y4";
    if (!g->is_array()) r.fail(at, what);
    const json* lines = r.find(o, "grasp_lines");
    if (lines && (!lines->is_array() || lines->size() != g->size())) {
      r.fail(at, "\"grasp_lines\" must give the line of each of \"grasps\"");
    }
    rec.grasps.emplace();
    for (std::size_t n = 0; n < g->size(); ++n) {
      const json& corners = (*g)[n];
      if (!corners.is_array() || corners.size() != 8) r.fail(at, what);
      Grasp grasp;
      grasp.object_index = rec.index;
      for (std::size_t c = 0; c < 4; ++c) {
        if (!corners[2 * c].is_number() || !corners[2 * c + 1].is_number()) r.fail(at, what);
        grasp.corners[c] = {r.real(corners[2 * c], "grasps", at),
                            r.real(corners[2 * c + 1], "grasps", at)};
      }
      const std::int64_t line = lines ? r.integer((*lines)[n], "grasp_lines", at) : INT64_MAX;
      rec.grasps->emplace_back(line, grasp);
    }
  }
  return rec;
}

// The objects a task's data carries, by region id, in their order.
std::vector<std::pair<std::string, Record>> read_records(const json& data, const std::string& at,
                                                         const JsonReader& r) {
  std::vector<std::pair<std::string, Record>> out;
  const json* list = r.find(data, "vmrd_objects");
  if (!list) return out;
  r.array(*list, "data.vmrd_objects", at);
  std::set<std::string> regions;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const std::string o_at = at + ".data." + indexed("vmrd_objects", k);
    const json& o = (*list)[k];
    if (!o.is_object()) r.fail(o_at, "must be an object");
    const std::string region = r.string(r.require(o, "region", o_at), "region", o_at);
    if (!regions.insert(region).second) {
      r.fail(o_at, "region " + json_string(region) + " is given twice");
    }
    out.emplace_back(region, read_record(o, o_at, r));
  }
  return out;
}

// The box of a region: from its percents, each edge the exact copy's where the copy's edge
// converts to the region's (a box moved or resized in Label Studio wins over its stale copy; an
// edge it left where it was stays exact).
Box region_box(const Region& g, const Record* rec, LsRead& s) {
  if (g.rotation != 0) {
    ++s.rotated;
    return around_rotated(g.percent, g.width, g.height, g.rotation);
  }
  Box box = from_percent(g.percent, g.width, g.height);
  if (rec && rec->box) {
    const Percent p = to_percent(*rec->box, g.width, g.height);
    const Percent& q = g.percent;
    if (near(p.x, q.x)) box.xmin = rec->box->xmin;
    if (near(p.y, q.y)) box.ymin = rec->box->ymin;
    if (near(p.x + p.width, q.x + q.width)) box.xmax = rec->box->xmax;
    if (near(p.y + p.height, q.y + q.height)) box.ymax = rec->box->ymax;
  }
  return box;
}

// The object of a region, with what its record says.
Object region_object(const Region& g, const Record* rec, LsRead& s) {
  Object o;
  o.name = s.ds.classes[g.category];
  o.box = region_box(g, rec, s);
  if (!rec) return o;
  if (rec->name && class_key(*rec->name) == class_key(o.name)) o.name = *rec->name;
  o.index = rec->index;
  o.difficult = rec->difficult;
  o.truncated = rec->truncated;
  o.pose = rec->pose;
  if (rec->parents) o.parents = *rec->parents;
  if (rec->children) o.children = *rec->children;
  return o;
}

// The relations of the links, as (parent, child) positions of `regions`' objects; those that
// VMRD cannot hold counted.
std::vector<std::pair<std::size_t, std::size_t>> link_pairs(
    const std::vector<Link>& links, const std::map<std::string, std::size_t>& position,
    const std::set<std::string>& other_ids, const JsonReader& r, LsRead& s) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const Link& l : links) {
    std::size_t ends[2] = {0, 0};
    bool boxes = true;
    const std::string* ids[2] = {&l.from, &l.to};
    const char* keys[2] = {"from_id", "to_id"};
    for (int e = 0; e < 2; ++e) {
      const auto it = position.find(*ids[e]);
      if (it != position.end()) {
        ends[e] = it->second;
      } else if (other_ids.count(*ids[e])) {
        boxes = false;
      } else {
        r.fail(l.at, "\"" + std::string(keys[e]) + "\" " + json_string(*ids[e]) +
                         " is not a region of the annotation");
      }
    }
    if (!boxes) {
      ++s.not_boxes;
    } else if (!l.rests_on) {
      ++s.other_labels;
    } else if (l.direction == "bi") {
      ++s.both_ways;
    } else if (l.direction == "right") {
      pairs.emplace_back(ends[1], ends[0]);  // from_id rests on to_id
    } else {
      pairs.emplace_back(ends[0], ends[1]);
    }
  }
  return pairs;
}

// Each object's parent and child lists: its record's where they hold exactly the relations,
// else rebuilt from the relations in their order.
void apply_relations(Annotation& ann, const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                     bool has_lists) {
  std::set<std::pair<int, int>> want;
  for (const auto& [p, c] : pairs) want.insert({ann.objects[p].index, ann.objects[c].index});
  if (has_lists) {
    std::set<std::pair<int, int>> listed;
    for (const Object& o : ann.objects) {
      for (int p : o.parents) listed.insert({p, o.index});
      for (int c : o.children) listed.insert({o.index, c});
    }
    if (listed == want) return;
  }
  for (Object& o : ann.objects) {
    o.parents.clear();
    o.children.clear();
  }
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (const auto& [p, c] : pairs) {
    if (!seen.insert({p, c}).second) continue;
    ann.objects[p].children.push_back(ann.objects[c].index);
    ann.objects[c].parents.push_back(ann.objects[p].index);
  }
}

// The objects of a task: those of its records whose region is there, in the records' order,
// then the new regions (indices after the largest), with their relations and grasps.
void read_objects(const std::vector<Region>& regions, const std::vector<Link>& links,
                  const std::set<std::string>& other_ids,
                  const std::vector<std::pair<std::string, Record>>& records, std::size_t k,
                  const JsonReader& r, LsRead& s) {
  Annotation& ann = s.ds.annotations[k];
  std::map<std::string, std::size_t> region_of;
  for (std::size_t g = 0; g < regions.size(); ++g) region_of.emplace(regions[g].id, g);
  std::map<std::string, std::size_t> position;  // region id -> object position
  std::vector<std::pair<std::int64_t, Grasp>> grasps;
  bool has_grasps = false, has_lists = true;
  int largest = 0;
  for (const auto& [region, rec] : records) {
    const auto g = region_of.find(region);
    if (g == region_of.end()) {
      if (rec.grasps) s.lost_grasps += rec.grasps->size();
      continue;
    }
    position[region] = ann.objects.size();
    ann.objects.push_back(region_object(regions[g->second], &rec, s));
    largest = std::max(largest, rec.index);
    has_lists = has_lists && rec.parents.has_value();
    if (rec.grasps) {
      has_grasps = true;
      grasps.insert(grasps.end(), rec.grasps->begin(), rec.grasps->end());
    }
  }
  for (const Region& g : regions) {
    if (position.count(g.id)) continue;
    position[g.id] = ann.objects.size();
    ann.objects.push_back(region_object(g, nullptr, s));
    ann.objects.back().index = ++largest;
    has_lists = false;
  }
  apply_relations(ann, link_pairs(links, position, other_ids, r, s), has_lists);
  if (has_grasps) {
    std::stable_sort(grasps.begin(), grasps.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    s.found.grasps[k].emplace();
    for (const auto& [line, grasp] : grasps) s.found.grasps[k]->push_back(grasp);
  }
}

// The fields format_labelstudio writes in the data of a task with a "vmrd_id".
void read_vmrd_fields(const json& data, const std::string& at, const JsonReader& r,
                      Annotation& ann) {
  ann.has_folder = ann.has_filename = ann.has_size = false;
  ann.folder.clear();
  if (const json* f = r.find(data, "vmrd_size")) {
    if (!f->is_array() || f->size() != 3) {
      r.fail(at, "\"data.vmrd_size\" must be [width, height, depth]");
    }
    ann.size = {r.small_integer((*f)[0], "data.vmrd_size", at),
                r.small_integer((*f)[1], "data.vmrd_size", at),
                r.small_integer((*f)[2], "data.vmrd_size", at)};
    ann.has_size = true;
  }
  read_kept_fields(data, "data.", at, r, ann);
}

// Task `k`: its image, its annotation's objects and relations.
void read_task(const json& task, std::size_t k, const JsonReader& r, LsRead& s) {
  const std::string at = indexed("tasks", k);
  if (!task.is_object()) r.fail(at, "must be an object");
  const json& data = r.object(r.require(task, "data", at), "data", at);
  const std::string image = r.string(r.require(data, "image", at, "data"), "data.image", at);
  const ImageRef ref = image_ref(image);
  s.found.images.push_back(ref.path);
  s.found.grasps.emplace_back();
  Annotation ann;
  std::string id;
  const bool ours = r.find(data, "vmrd_id") != nullptr;
  if (ours) {
    id = r.string(*r.find(data, "vmrd_id"), "data.vmrd_id", at);
    if (!usable_id(id)) r.fail(at, "\"data.vmrd_id\" " + json_string(id) + " cannot name a file");
    read_vmrd_fields(data, at, r, ann);
  } else {
    id = file_stem(ref.file_name);
    if (!usable_id(id)) {
      const json* task_id = r.find(task, "id");
      id = std::to_string(task_id ? r.integer(*task_id, "id", at)
                                  : static_cast<std::int64_t>(k + 1));
    }
    ann.filename = ref.file_name.empty() ? id + ".jpg" : ref.file_name;
    ann.has_size = false;
  }
  const auto [it, fresh] = s.id_of.emplace(id, k);
  if (!fresh) r.fail(at, "image " + json_string(id) + " is also " + indexed("tasks", it->second));
  s.ds.ids.push_back(id);

  std::vector<Region> regions;
  std::vector<Link> links;
  std::set<std::string> other_ids;
  std::string annotation_at;
  if (const json* a = chosen_annotation(task, at, r, s, annotation_at)) {
    read_results(*a, annotation_at, r, s, regions, links, other_ids);
  }
  if (!ours && !regions.empty()) {
    ann.size = {regions[0].width, regions[0].height, 3};
    ann.has_size = true;
  }
  s.ds.annotations.push_back(std::move(ann));
  read_objects(regions, links, other_ids, read_records(data, at, r), k, r, s);
}

// Splits: vmrd_dataset's (entries naming no task left out), or one split "all" of every image.
void read_splits(const json& tasks, const JsonReader& r, LsRead& s) {
  const json* splits = nullptr;
  std::string at;
  for (std::size_t k = 0; k < tasks.size() && !splits; ++k) {
    const json* rec = r.find(tasks[k].at("data"), "vmrd_dataset");
    if (rec) {
      at = indexed("tasks", k) + ".data.vmrd_dataset";
      splits = &r.object(r.require(*rec, "splits", at), "splits", at);
    }
  }
  if (!splits) {
    s.ds.splits["all"] = s.ds.ids;
    return;
  }
  for (const auto& [name, list] : splits->items()) {
    const std::string s_at = at + ".splits." + name;
    if (!usable_id(name)) r.fail(s_at, "split name " + json_string(name) + " cannot name a file");
    if (!list.is_array()) r.fail(s_at, "must be an array of image ids");
    std::vector<std::string> ids;
    for (const json& v : list) {
      const std::string id = r.string(v, "splits", s_at);
      if (s.id_of.count(id)) {
        ids.push_back(id);
      } else {
        ++s.split_entries_left;
      }
    }
    s.ds.splits[name] = std::move(ids);
  }
}

void report_read_losses(LsRead& s, ConversionReport& report) {
  auto drop = [&](std::size_t n, const char* one, const char* many, const std::string& why) {
    if (n > 0) report.dropped.push_back(count_of(n, one, many) + why);
  };
  drop(s.predictions, "prediction", "predictions", " (a model's predictions, not labels)");
  drop(s.other_annotations, "annotation", "annotations",
       " cancelled or older than another of their task (VMRD holds one an image: the latest that "
       "is not cancelled is read)");
  std::size_t others = 0;
  std::string types;
  for (const auto& [type, n] : s.other_types) {
    others += n;
    types += (types.empty() ? "" : ", ") + json_string(type);
  }
  drop(others, "result", "results",
       " of other types (" + types + ") (VMRD holds labelled boxes and their relations)");
  drop(s.other_labels, "relation", "relations",
       " labelled other than \"rests on\" (VMRD holds only which object rests on which)");
  drop(s.both_ways, "relation", "relations",
       " with direction \"bi\" (a VMRD relation says which object rests on which)");
  drop(s.not_boxes, "relation", "relations", " with a region that is not a box");
  drop(s.rotated, "box rotation", "box rotations",
       " (VMRD boxes are upright: each is the box around the rotated one)");
  drop(s.lost_grasps, "grasp", "grasps", " of boxes deleted in Label Studio");
  if (!s.added.empty()) {
    std::string list;
    for (const std::string& c : s.added) list += (list.empty() ? "" : ", ") + json_string(c);
    report.notes.push_back((s.has_dataset
                                ? "added " + count_of(s.added.size(), "class", "classes") +
                                      " for labels not in the class list: "
                                : "classes.txt: the 31 VMRD classes and " +
                                      count_of(s.added.size(), "class", "classes") + " found: ") +
                           list);
    s.ds.has_class_file = true;
  }
  if (s.split_entries_left > 0) {
    report.notes.push_back("left out " +
                           count_of(s.split_entries_left, "split entry", "split entries") +
                           " naming images that are not among the tasks");
  }
}

}  // namespace

Dataset parse_labelstudio(std::string_view text, const std::string& source,
                          ConversionReport& report, DatasetFiles* files) {
  const json doc = parse_json_text<json>(text, source);
  const JsonReader r(source);
  if (!doc.is_array()) r.fail("", "the top level must be an array of tasks");
  LsRead s;
  read_dataset_record(doc, r, s);
  for (std::size_t k = 0; k < doc.size(); ++k) read_task(doc[k], k, r, s);
  read_splits(doc, r, s);
  report_read_losses(s, report);
  if (files) *files = std::move(s.found);
  return std::move(s.ds);
}

Dataset read_labelstudio(const fs::path& path, ConversionReport& report, DatasetFiles* files) {
  Dataset ds = parse_labelstudio(read_file(path), path.string(), report, files);
  if (files) {
    // Image paths are relative to the JSON file's folder (a local-files path: to Label Studio's
    // document root, which docs/conversions.md has be that folder).
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    for (fs::path& image : files->images) {
      if (!image.empty() && image.is_relative()) image = folder / image;
    }
  }
  return ds;
}

}  // namespace vmrd

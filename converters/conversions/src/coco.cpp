// COCO detection JSON. The reader works on nlohmann's JSON tree (COCO files of VMRD's size are a
// few MB) and checks every key and type it uses, naming the entry at fault; syntax errors carry
// line:column from the parser's byte position.
#include "vmrd/conversions/coco.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

#include "json_reader.hpp"
#include "json_text.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/json_text.hpp"
#include "vmrd_json.hpp"

namespace fs = std::filesystem;

namespace vmrd {

namespace {

using json = nlohmann::json;

// COCO boxes from VMRD boxes and back (see coco.hpp).
std::array<double, 4> to_bbox(const Box& b) {
  return {b.xmin - 1, b.ymin - 1, b.xmax - b.xmin + 1, b.ymax - b.ymin + 1};
}
Box from_bbox(const std::array<double, 4>& bb) {
  return {bb[0] + 1, bb[1] + 1, bb[0] + bb[2], bb[1] + bb[3]};
}

// An image id that can name Annotations/<id>.xml and a line of a split list.
bool usable_id(std::string_view id) {
  if (id.empty() || id == "." || id == "..") return false;
  for (char c : id) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '/' || c == '\\' || u <= ' ' || u == 0x7f) return false;
  }
  return true;
}

// A class name that classes.txt can hold.
bool usable_class(std::string_view name) {
  if (class_key(name).empty()) return false;
  for (char c : name) {
    if (c == '\n' || c == '\r' || c == '\0') return false;
  }
  return true;
}

std::string file_stem(const std::string& file_name) {
  std::string base = file_name;
  const std::size_t slash = base.find_last_of("/\\");
  if (slash != std::string::npos) base = base.substr(slash + 1);
  const std::size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base = base.substr(0, dot);
  return base;
}

std::string base_name(const std::string& file_name) {
  const std::size_t slash = file_name.find_last_of("/\\");
  return slash == std::string::npos ? file_name : file_name.substr(slash + 1);
}

// The box as a COCO polygon: its four corners in pixel-edge coordinates, clockwise from the
// top-left, [[x, y, x + w, y, x + w, y + h, x, y + h]] of the bbox written. pycocotools'
// annToMask fills exactly the box's pixels from it (for integer boxes).
json box_polygon(const std::array<double, 4>& bb) {
  const json x1 = json_number(bb[0]), y1 = json_number(bb[1]);
  const json x2 = json_number(bb[0] + bb[2]), y2 = json_number(bb[1] + bb[3]);
  return json::array({json::array({x1, y1, x2, y1, x2, y2, x1, y2})});
}

bool near(double a, double b) {
  return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b));
}

// Whether a segmentation holds nothing beyond the box: none ([] or [[]]), or one polygon that is
// the bbox's rectangle (its four corners, from any corner, either way round).
bool adds_nothing(const json& s, const std::array<double, 4>& bb) {
  if (!s.is_array()) return false;
  bool empty = true;
  for (const json& p : s) empty = empty && p.is_array() && p.empty();
  if (empty) return true;
  if (s.size() != 1 || !s[0].is_array() || s[0].size() != 8) return false;
  const json& p = s[0];
  for (const json& v : p) {
    if (!v.is_number()) return false;
  }
  const double xs[2] = {bb[0], bb[0] + bb[2]}, ys[2] = {bb[1], bb[1] + bb[3]};
  int seen = 0;  // bit 2 * xi + yi for each corner met
  for (std::size_t c = 0; c < 4; ++c) {
    const double x = p[2 * c].get<double>(), y = p[2 * c + 1].get<double>();
    int bit = -1;
    for (int xi = 0; xi < 2; ++xi) {
      for (int yi = 0; yi < 2; ++yi) {
        if (near(x, xs[xi]) && near(y, ys[yi])) bit = 2 * xi + yi;
      }
    }
    if (bit < 0 || (seen & (1 << bit))) return false;
    seen |= 1 << bit;
    // Going round, consecutive corners share an x or a y (no diagonal: not a bow tie).
    const double nx = p[(2 * c + 2) % 8].get<double>(), ny = p[(2 * c + 3) % 8].get<double>();
    if (!near(x, nx) && !near(y, ny)) return false;
  }
  return true;
}

}  // namespace

namespace {

// Categories: the class list in order (ids 1..K), then any class an object names that the list
// lacks.
struct Categories {
  std::vector<std::string> list;
  std::vector<std::string> added;

  // The position of the class `name`, added at the end when the list lacks it.
  int of(const std::string& name) {
    int pos = class_position(list, name);
    if (pos < 0) {
      list.push_back(class_key(name));
      added.push_back(class_key(name));
      pos = static_cast<int>(list.size()) - 1;
    }
    return pos;
  }
};

// The "images" entry of one image.
json image_entry(const std::string& id, const Annotation& ann, std::int64_t image_id,
                 const std::string& file_name) {
  json image = {{"id", image_id},          {"file_name", file_name},
                {"width", ann.size.width}, {"height", ann.size.height},
                {"depth", ann.size.depth}, {"vmrd_id", id}};
  if (ann.has_folder) image["vmrd_folder"] = ann.folder;
  if (ann.has_filename) image["vmrd_filename"] = ann.filename;
  // The attributes of <annotation> (LabelImg's verified="yes"), in order, as [name, value].
  if (!ann.attributes.empty()) {
    json attributes = json::array();
    for (const auto& [name, value] : ann.attributes) attributes.push_back({name, value});
    image["vmrd_attributes"] = std::move(attributes);
  }
  return image;
}

// The "annotations" entry of object `p` of an image.
json object_annotation(const Object& o, std::size_t p, std::int64_t id, std::int64_t image_id,
                       Categories& categories, ImageGrasps& grasps) {
  const int category = categories.of(o.name);
  const std::array<double, 4> bb = to_bbox(o.box);
  json a = {
      {"id", id},
      {"image_id", image_id},
      {"category_id", category + 1},
      {"bbox", {json_number(bb[0]), json_number(bb[1]), json_number(bb[2]), json_number(bb[3])}},
      {"area", json_number(bb[2] * bb[3])},
      {"iscrowd", 0},
      {"segmentation", box_polygon(bb)},
      {"vmrd_index", o.index},
      {"difficult", o.difficult ? 1 : 0},
      {"truncated", o.truncated},
      {"pose", o.pose},
      {"vmrd_parents", o.parents},
      {"vmrd_children", o.children}};
  if (o.name != categories.list[static_cast<std::size_t>(category)]) a["vmrd_name"] = o.name;
  if (!(from_bbox(bb) == o.box)) {
    a["vmrd_box"] = {o.box.xmin, o.box.ymin, o.box.xmax, o.box.ymax};
  }
  if (grasps.grasps) {
    a["vmrd_grasps"] = std::move((*grasps.grasps)[p]);
    if (!grasps.in_order) a["vmrd_grasp_lines"] = std::move(grasps.lines[p]);
  }
  return a;
}

// Splits: the lists of the first `n` ids, those written (a split export keeps only its own ids;
// a list that loses every id is left out).
json coco_splits(const Dataset& ds, std::size_t n) {
  const std::set<std::string> written(ds.ids.begin(), ds.ids.begin() + static_cast<long>(n));
  json splits = json::object();
  for (const auto& [name, ids] : ds.splits) {
    json kept = json::array();
    for (const std::string& id : ids) {
      if (written.count(id)) kept.push_back(id);
    }
    if (kept.empty() && !ids.empty()) continue;
    splits[name] = std::move(kept);
  }
  return splits;
}

// What the COCO file leaves out, and the categories it adds, into the report.
void report_format_losses(const Dataset& ds, std::size_t dangling, std::size_t dangling_grasps,
                          const std::vector<std::string>& added, ConversionReport& report) {
  report_kept_losses(ds, dangling, dangling_grasps, report);
  if (!added.empty()) {
    std::string list;
    for (const std::string& c : added) list += (list.empty() ? "" : ", ") + json_string(c);
    report.notes.push_back("added " + count_of(added.size(), "category", "categories") +
                           " for classes not in the class list: " + list);
  }
}

}  // namespace

std::string format_coco(const Dataset& ds, ConversionReport& report,
                        const std::filesystem::path& json_folder) {
  Categories categories{ds.classes, {}};
  json images = json::array();
  json annotations = json::array();
  json relationships = json::array();
  std::int64_t next_annotation = 1;
  std::size_t dangling = 0, dangling_grasps = 0;
  const std::size_t n = std::min(ds.ids.size(), ds.annotations.size());
  // file_name: where the image is, relative to the JSON file's folder (ROOT/JPEGImages/<id>.jpg,
  // the picture every vmrd command reads); without a root or a folder, the XML's <filename>.
  const bool located = !ds.root.empty() && !json_folder.empty();
  const fs::path image_folder =
      located ? relative_to(ds.root / "JPEGImages", json_folder) : fs::path();
  std::error_code ec;
  const bool has_grasps = !ds.root.empty() && fs::is_directory(ds.root / "Grasps", ec);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string& id = ds.ids[k];
    const Annotation& ann = ds.annotations[k];
    const auto image_id = static_cast<std::int64_t>(k + 1);
    const std::string file_name =
        located ? (image_folder / (id + ".jpg")).generic_string()
                : (ann.has_filename && !ann.filename.empty() ? ann.filename : id + ".jpg");
    images.push_back(image_entry(id, ann, image_id, file_name));
    ImageGrasps grasps = has_grasps ? image_grasps(ds, id, ann, dangling_grasps) : ImageGrasps{};
    const std::int64_t first = next_annotation;
    for (std::size_t p = 0; p < ann.objects.size(); ++p) {
      annotations.push_back(
          object_annotation(ann.objects[p], p, next_annotation++, image_id, categories, grasps));
    }
    for (const auto& [parent, child] : relation_pairs(ann, &dangling)) {
      relationships.push_back({{"image_id", image_id},
                               {"subject_id", first + static_cast<std::int64_t>(parent)},
                               {"object_id", first + static_cast<std::int64_t>(child)},
                               {"predicate", "parent"}});
    }
  }

  json cats = json::array();
  for (std::size_t k = 0; k < categories.list.size(); ++k) {
    cats.push_back({{"id", k + 1}, {"name", categories.list[k]}, {"supercategory", "object"}});
  }
  json doc = {{"info",
               {{"description", "VMRD dataset converted by vmrd convert"},
                {"vmrd_class_file", ds.has_class_file}}},
              {"images", std::move(images)},
              {"annotations", std::move(annotations)},
              {"categories", std::move(cats)},
              {"relationships", std::move(relationships)},
              {"vmrd_splits", coco_splits(ds, n)}};
  report_format_losses(ds, dangling, dangling_grasps, categories.added, report);
  return doc.dump(1, '\t', false, json::error_handler_t::replace) + "\n";
}

void write_coco(const Dataset& ds, const std::filesystem::path& path, ConversionReport& report) {
  write_file_atomic(path,
                    format_coco(ds, report, path.has_parent_path() ? path.parent_path() : "."));
}

namespace {

// Where an annotation's object is.
struct Where {
  std::size_t image, object;
};

// What parse_coco has read so far, shared by its steps.
struct CocoRead {
  Dataset ds;
  std::unordered_map<std::int64_t, std::size_t> class_of;  // category id -> position in classes
  std::unordered_map<std::int64_t, std::size_t> image_of;  // image id -> position
  std::map<std::string, std::size_t> id_of;
  DatasetFiles found;
  std::unordered_map<std::int64_t, Where> where;  // annotation id -> its object
  std::vector<bool> has_lists;                    // per image: vmrd lists complete?
  std::size_t segmentations = 0;
  // Per image: its annotations' grasps with their line in the grasp file (vmrd_grasp_lines).
  std::vector<std::vector<std::pair<std::int64_t, Grasp>>> grasps;
  std::vector<bool> has_grasps;
  // Per image: the pairs its relations must be (by object position).
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> pairs;
  std::size_t other_predicates = 0;
};

// Categories, in id order, become the class list.
void read_categories(const json& doc, const JsonReader& r, CocoRead& s) {
  std::map<std::int64_t, std::size_t> category_entry;  // id -> position in "categories"
  const json& cats = r.array_of(doc, "categories", "");
  for (std::size_t k = 0; k < cats.size(); ++k) {
    const std::string at = indexed("categories", k);
    if (!cats[k].is_object()) r.fail(at, "must be an object");
    const std::int64_t id = r.integer(r.require(cats[k], "id", at), "id", at);
    if (!category_entry.emplace(id, k).second)
      r.fail(at, "category id " + std::to_string(id) + " is given twice");
  }
  std::map<std::string, std::size_t> keys;
  for (const auto& [id, k] : category_entry) {
    const std::string at = indexed("categories", k);
    const std::string name = r.string(r.require(cats[k], "name", at), "name", at);
    if (!usable_class(name))
      r.fail(at, "category name " + json_string(name) + " is not a class name");
    const auto [it, fresh] = keys.emplace(class_key(name), k);
    if (!fresh) {
      r.fail(at, "category " + json_string(name) + " is the same class as " +
                     indexed("categories", it->second));
    }
    s.class_of[id] = s.ds.classes.size();
    s.ds.classes.push_back(name);
  }
  const json* info = r.find(doc, "info");
  const json* class_file = info && info->is_object() ? r.find(*info, "vmrd_class_file") : nullptr;
  s.ds.has_class_file = class_file && class_file->is_boolean() ? class_file->get<bool>()
                                                               : s.ds.classes != vmrd_classes();
}

// The fields format_coco writes on an image with a "vmrd_id": the optional elements are there
// when their fields are.
void read_vmrd_image_fields(const json& im, const std::string& at, const JsonReader& r,
                            Annotation& ann) {
  ann.has_folder = ann.has_filename = false;
  ann.folder.clear();
  read_kept_fields(im, "", at, r, ann);
}

// Image `k` of "images": its id, size and file name.
void read_image(const json& im, std::size_t k, const JsonReader& r, CocoRead& s) {
  const std::string at = indexed("images", k);
  if (!im.is_object()) r.fail(at, "must be an object");
  const std::int64_t image_id = r.integer(r.require(im, "id", at), "id", at);
  if (!s.image_of.emplace(image_id, k).second) {
    r.fail(at, "image id " + std::to_string(image_id) + " is given twice");
  }
  Annotation ann;
  const int width = r.small_integer(r.require(im, "width", at), "width", at);
  const int height = r.small_integer(r.require(im, "height", at), "height", at);
  if (width < 0 || height < 0) r.fail(at, "\"width\" and \"height\" must not be negative");
  ann.size = {width, height, 3};
  if (const json* d = r.find(im, "depth")) ann.size.depth = r.small_integer(*d, "depth", at);
  std::string file_name;
  if (const json* f = r.find(im, "file_name")) file_name = r.string(*f, "file_name", at);
  s.found.images[k] = file_name;
  std::string id;
  if (const json* v = r.find(im, "vmrd_id")) {
    id = r.string(*v, "vmrd_id", at);
    if (!usable_id(id)) r.fail(at, "\"vmrd_id\" " + json_string(id) + " cannot name a file");
    read_vmrd_image_fields(im, at, r, ann);
  } else {
    id = file_stem(file_name);
    if (!usable_id(id)) id = std::to_string(image_id);
    ann.filename = file_name.empty() ? id + ".jpg" : base_name(file_name);
  }
  const auto [it, fresh] = s.id_of.emplace(id, k);
  if (!fresh) {
    r.fail(at, "image " + json_string(id) + " is also " + indexed("images", it->second));
  }
  s.ds.ids.push_back(id);
  s.ds.annotations.push_back(std::move(ann));
}

// The object's box: from "bbox", or the exact VMRD box where "vmrd_box" agrees with "bbox" (a
// tool that edited the box left it behind).
Box read_box(const json& a, const std::array<double, 4>& bb, const std::string& at,
             const JsonReader& r) {
  Box box = from_bbox(bb);
  if (const json* v = r.find(a, "vmrd_box")) {
    const std::array<double, 4> exact = r.four(*v, "vmrd_box", at);
    const Box b{exact[0], exact[1], exact[2], exact[3]};
    const std::array<double, 4> back = to_bbox(b);
    bool agrees = true;
    for (std::size_t c = 0; c < 4; ++c) {
      agrees = agrees && std::fabs(back[c] - bb[c]) <= 1e-6 * std::max(1.0, std::fabs(bb[c]));
    }
    if (agrees) box = b;
  }
  return box;
}

// An annotation's "vmrd_grasps" (with their "vmrd_grasp_lines"), added to its image's list.
void read_annotation_grasps(const json& a, const json& g, int object_index, const std::string& at,
                            const JsonReader& r,
                            std::vector<std::pair<std::int64_t, Grasp>>& list) {
  const std::string what =
      "\"vmrd_grasps\" must be an array of grasps, each eight numbers x1, y1, ..., x4, y4";
  if (!g.is_array()) r.fail(at, what);
  const json* lines = r.find(a, "vmrd_grasp_lines");
  if (lines && (!lines->is_array() || lines->size() != g.size())) {
    r.fail(at, "\"vmrd_grasp_lines\" must give the line of each of \"vmrd_grasps\"");
  }
  for (std::size_t n = 0; n < g.size(); ++n) {
    const json& corners = g[n];
    if (!corners.is_array() || corners.size() != 8) r.fail(at, what);
    Grasp grasp;
    grasp.object_index = object_index;
    for (std::size_t c = 0; c < 4; ++c) {
      if (!corners[2 * c].is_number() || !corners[2 * c + 1].is_number()) r.fail(at, what);
      grasp.corners[c] = {r.real(corners[2 * c], "vmrd_grasps", at),
                          r.real(corners[2 * c + 1], "vmrd_grasps", at)};
    }
    // Without lines, the grasps go in annotation order (a line past every other).
    const std::int64_t line = lines ? r.integer((*lines)[n], "vmrd_grasp_lines", at) : INT64_MAX;
    list.emplace_back(line, grasp);
  }
}

// Annotation `k` of "annotations": an object of its image, in file order within the image.
void read_annotation(const json& a, std::size_t k, const JsonReader& r, CocoRead& s) {
  const std::string at = indexed("annotations", k);
  if (!a.is_object()) r.fail(at, "must be an object");
  const std::int64_t id = r.integer(r.require(a, "id", at), "id", at);
  const std::int64_t image_id = r.integer(r.require(a, "image_id", at), "image_id", at);
  const auto image = s.image_of.find(image_id);
  if (image == s.image_of.end())
    r.fail(at, "image_id " + std::to_string(image_id) + " is not an image");
  const std::int64_t category_id = r.integer(r.require(a, "category_id", at), "category_id", at);
  const auto category = s.class_of.find(category_id);
  if (category == s.class_of.end()) {
    r.fail(at, "category_id " + std::to_string(category_id) + " is not a category");
  }
  const std::array<double, 4> bb = r.four(r.require(a, "bbox", at), "bbox", at);
  if (!(bb[2] > 0) || !(bb[3] > 0)) r.fail(at, "\"bbox\" width and height must be positive");

  Annotation& ann = s.ds.annotations[image->second];
  Object o;
  o.name = s.ds.classes[category->second];
  if (const json* v = r.find(a, "vmrd_name")) {
    const std::string name = r.string(*v, "vmrd_name", at);
    if (class_key(name) != class_key(o.name)) {
      r.fail(at, "\"vmrd_name\" " + json_string(name) + " is not category " +
                     std::to_string(category_id) + " (" + json_string(o.name) + ")");
    }
    o.name = name;
  }
  o.box = read_box(a, bb, at, r);
  o.index = static_cast<int>(ann.objects.size()) + 1;
  if (const json* v = r.find(a, "vmrd_index")) o.index = r.small_integer(*v, "vmrd_index", at);
  if (const json* v = r.find(a, "difficult")) o.difficult = r.flag(*v, "difficult", at);
  if (const json* v = r.find(a, "truncated")) o.truncated = r.small_integer(*v, "truncated", at);
  if (const json* v = r.find(a, "pose")) o.pose = r.string(*v, "pose", at);
  const json* parents = r.find(a, "vmrd_parents");
  const json* children = r.find(a, "vmrd_children");
  if (parents && children) {
    o.parents = r.int_list(*parents, "vmrd_parents", at);
    o.children = r.int_list(*children, "vmrd_children", at);
  } else {
    s.has_lists[image->second] = false;
  }
  if (const json* sg = r.find(a, "segmentation"); sg && !adds_nothing(*sg, bb)) ++s.segmentations;
  if (const json* g = r.find(a, "vmrd_grasps")) {
    s.has_grasps[image->second] = true;
    read_annotation_grasps(a, *g, o.index, at, r, s.grasps[image->second]);
  }
  if (!s.where.emplace(id, Where{image->second, ann.objects.size()}).second) {
    r.fail(at, "annotation id " + std::to_string(id) + " is given twice");
  }
  ann.objects.push_back(std::move(o));
}

// Relationships: the pairs each image's relations must be (by node index).
void read_relationships(const json& doc, const JsonReader& r, CocoRead& s) {
  const json* rels = r.find(doc, "relationships");
  if (!rels) return;
  if (!rels->is_array()) r.fail("", "\"relationships\" must be an array");
  for (std::size_t k = 0; k < rels->size(); ++k) {
    const std::string at = indexed("relationships", k);
    const json& rel = (*rels)[k];
    if (!rel.is_object()) r.fail(at, "must be an object");
    const std::int64_t image_id = r.integer(r.require(rel, "image_id", at), "image_id", at);
    const auto image = s.image_of.find(image_id);
    if (image == s.image_of.end()) {
      r.fail(at, "image_id " + std::to_string(image_id) + " is not an image");
    }
    std::size_t ends[2] = {0, 0};
    const char* keys_[2] = {"subject_id", "object_id"};
    for (int e = 0; e < 2; ++e) {
      const std::int64_t id = r.integer(r.require(rel, keys_[e], at), keys_[e], at);
      const auto w = s.where.find(id);
      if (w == s.where.end() || w->second.image != image->second) {
        r.fail(at, std::string(keys_[e]) + " " + std::to_string(id) +
                       " is not an annotation of image " + std::to_string(image_id));
      }
      ends[e] = w->second.object;
    }
    const std::string predicate = r.string(r.require(rel, "predicate", at), "predicate", at);
    if (predicate != "parent") {
      ++s.other_predicates;
      continue;
    }
    s.pairs[image->second].emplace_back(ends[0], ends[1]);
  }
}

// Each image's parent and child lists: VMRD's own where they hold exactly the relationships,
// else rebuilt from the relationships in their order.
void apply_relationships(CocoRead& s) {
  for (std::size_t k = 0; k < s.ds.annotations.size(); ++k) {
    Annotation& ann = s.ds.annotations[k];
    std::set<std::pair<int, int>> want;
    for (const auto& [p, c] : s.pairs[k]) {
      want.insert({ann.objects[p].index, ann.objects[c].index});
    }
    if (s.has_lists[k]) {
      std::set<std::pair<int, int>> listed;
      for (const Object& o : ann.objects) {
        for (int p : o.parents) listed.insert({p, o.index});
        for (int c : o.children) listed.insert({o.index, c});
      }
      if (listed == want) continue;  // VMRD's own lists, in their order
    }
    for (Object& o : ann.objects) {
      o.parents.clear();
      o.children.clear();
    }
    std::set<std::pair<std::size_t, std::size_t>> seen;
    for (const auto& [p, c] : s.pairs[k]) {
      if (!seen.insert({p, c}).second) continue;
      ann.objects[p].children.push_back(ann.objects[c].index);
      ann.objects[c].parents.push_back(ann.objects[p].index);
    }
  }
}

// Splits: "vmrd_splits", or one split "all" of every image.
void read_splits(const json& doc, const JsonReader& r, CocoRead& s) {
  const json* splits = r.find(doc, "vmrd_splits");
  if (!splits) {
    s.ds.splits["all"] = s.ds.ids;
    return;
  }
  if (!splits->is_object()) r.fail("", "\"vmrd_splits\" must be an object");
  for (const auto& [name, list] : splits->items()) {
    const std::string at = "vmrd_splits." + name;
    if (!usable_id(name)) r.fail(at, "split name " + json_string(name) + " cannot name a file");
    if (!list.is_array()) r.fail(at, "must be an array of image ids");
    std::vector<std::string> ids;
    for (const json& v : list) {
      const std::string id = r.string(v, "vmrd_splits", at);
      if (!s.id_of.count(id)) r.fail(at, json_string(id) + " is not an image");
      ids.push_back(id);
    }
    s.ds.splits[name] = std::move(ids);
  }
}

// What the reading dropped, into the report; each image's grasps in file order.
void finish_coco_read(CocoRead& s, ConversionReport& report) {
  if (s.segmentations > 0) {
    report.dropped.push_back(count_of(s.segmentations, "segmentation", "segmentations") +
                             " (VMRD has boxes only)");
  }
  if (s.other_predicates > 0) {
    report.dropped.push_back(
        count_of(s.other_predicates, "relationship", "relationships") +
        " with a predicate other than \"parent\" (VMRD holds only which object rests on which)");
  }
  for (std::size_t k = 0; k < s.grasps.size(); ++k) {
    if (!s.has_grasps[k]) continue;
    std::stable_sort(s.grasps[k].begin(), s.grasps[k].end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    s.found.grasps[k].emplace();
    for (const auto& [line, grasp] : s.grasps[k]) s.found.grasps[k]->push_back(grasp);
  }
}

}  // namespace

Dataset parse_coco(std::string_view text, const std::string& source, ConversionReport& report,
                   DatasetFiles* files) {
  const json doc = parse_json_text<json>(text, source);
  const JsonReader r(source);
  if (!doc.is_object()) r.fail("", "the top level must be an object");

  CocoRead s;
  read_categories(doc, r, s);
  const json& images = r.array_of(doc, "images", "");
  s.found.images.resize(images.size());
  s.found.grasps.resize(images.size());
  for (std::size_t k = 0; k < images.size(); ++k) read_image(images[k], k, r, s);

  s.has_lists.assign(images.size(), true);
  s.grasps.resize(images.size());
  s.has_grasps.assign(images.size(), false);
  const json& anns = r.array_of(doc, "annotations", "");
  for (std::size_t k = 0; k < anns.size(); ++k) read_annotation(anns[k], k, r, s);

  s.pairs.resize(images.size());
  read_relationships(doc, r, s);
  apply_relationships(s);
  read_splits(doc, r, s);
  finish_coco_read(s, report);
  if (files) *files = std::move(s.found);
  return std::move(s.ds);
}

Dataset read_coco(const std::filesystem::path& path, ConversionReport& report,
                  DatasetFiles* files) {
  Dataset ds = parse_coco(read_file(path), path.string(), report, files);
  if (files) {
    // file_name is relative to the JSON file's folder.
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    for (fs::path& image : files->images) {
      if (!image.empty() && image.is_relative()) image = folder / image;
    }
  }
  return ds;
}

}  // namespace vmrd

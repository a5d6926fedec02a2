#include "vmrd/validators/validate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <string_view>
#include <unordered_map>

#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/geometry.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/number.hpp"
#include "vmrd/parallel.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/utf8.hpp"
#include "vmrd/xml_io.hpp"

namespace fs = std::filesystem;

namespace vmrd::validators {

namespace {

const char* problem_code(ProblemKind kind) {
  switch (kind) {
    case ProblemKind::malformed:
      return "xml-malformed";
    case ProblemKind::missing_element:
      return "missing-element";
    case ProblemKind::bad_number:
      return "bad-number";
    case ProblemKind::duplicate_element:
      return "duplicate-element";
    case ProblemKind::unexpected_element:
      return "unexpected-element";
  }
  return "xml-malformed";
}

bool finite(const Box& b) {
  return std::isfinite(b.xmin) && std::isfinite(b.ymin) && std::isfinite(b.xmax) &&
         std::isfinite(b.ymax);
}

std::string box_text(const Box& b) {
  return "(" + format_number(b.xmin) + ", " + format_number(b.ymin) + ", " + format_number(b.xmax) +
         ", " + format_number(b.ymax) + ")";
}

// One invalid-utf8 finding per line of `text` that holds bytes that are not UTF-8, at the first
// of them (the column counts bytes).
void check_utf8(std::string_view text, const std::string& file, std::vector<Finding>& out) {
  std::size_t pos = find_invalid_utf8(text);
  int line = 1;
  std::size_t line_start = 0, counted = 0;
  while (pos != std::string_view::npos) {
    for (; counted < pos; ++counted) {
      if (text[counted] == '\n') {
        ++line;
        line_start = counted + 1;
      }
    }
    const std::string run = invalid_utf8_run(text, pos);
    const bool one = run.size() == 4;  // "\xFF"
    out.push_back(make_finding("invalid-utf8", file, line, static_cast<int>(pos - line_start) + 1,
                               std::nullopt,
                               std::string(one ? "byte " : "bytes ") + run +
                                   (one ? " is" : " are") + " not UTF-8 (the file must be UTF-8)"));
    const std::size_t end_of_line = text.find('\n', pos);
    if (end_of_line == std::string_view::npos) break;
    pos = find_invalid_utf8(text, end_of_line + 1);
  }
}

// A file name (an id, a split's name) that is not UTF-8.
void check_utf8_name(std::string_view name, const std::string& file, std::vector<Finding>& out) {
  if (!is_valid_utf8(name)) {
    out.push_back(make_finding("invalid-utf8", file, std::nullopt, std::nullopt, std::nullopt,
                               "the file name is not UTF-8"));
  }
}

// Collects the findings of one annotation.
class AnnotationChecker {
 public:
  AnnotationChecker(const AnnotationContext& ctx, std::vector<Finding>& out)
      : ctx_(ctx), out_(out) {}

  void add(std::string_view code, ElementPosition where, std::optional<int> object,
           std::string message) {
    std::optional<int> line, column;
    if (where.line > 0) {
      line = where.line;
      column = where.column;
    }
    out_.push_back(make_finding(code, ctx_.file, line, column, object, std::move(message)));
  }

  void run(std::string_view xml) {
    AnnotationDetails details;
    const Annotation a = parse_annotation_detailed(xml, ctx_.file, details);
    ann_ = &a;
    det_ = &details;
    for (const ParseProblem& p : details.problems) {
      std::optional<int> object;
      if (p.object_position >= 0) object = object_of(static_cast<std::size_t>(p.object_position));
      add(problem_code(p.kind), {p.line, p.column}, object, p.message);
    }
    if (!details.problems.empty() && details.problems.front().kind == ProblemKind::malformed) {
      return;
    }
    check_utf8(xml, ctx_.file, out_);  // the parser reads UTF-8 only (xml_io.hpp)
    all_indexed_ = true;
    for (const ObjectPositions& w : details.objects) all_indexed_ = all_indexed_ && w.index_read;
    check_filename();
    check_objects();
    check_relations();
    check_image_size();
    check_grasps();
  }

 private:
  const ObjectPositions& where(std::size_t k) const { return det_->objects[k]; }
  // Whether the object's <index> was read: an object without one is left out of the checks that
  // name objects by index (relations, grasps, duplicates), and findings about it name none.
  bool indexed(std::size_t k) const { return where(k).index_read; }
  std::optional<int> object_of(std::size_t k) const {
    return indexed(k) ? std::optional<int>(ann_->objects[k].index) : std::nullopt;
  }
  std::string label(const Object& o) const {
    return std::to_string(o.index) + " (" + class_key(o.name) + ")";
  }

  void check_filename() {
    if (!ann_->has_filename) return;
    const std::string& name = ann_->filename;
    const fs::path inside = (fs::path("JPEGImages") / name).lexically_normal();
    if (fs::path(name).is_absolute() || inside.empty() || *inside.begin() == "..") {
      add("filename-outside-dataset", det_->filename, std::nullopt,
          "<filename> '" + name + "' points outside the dataset folder");
    } else if (name != ctx_.id + ".jpg") {
      add("filename-mismatch", det_->filename, std::nullopt,
          "<filename> is '" + name + "', but the image of this annotation is '" + ctx_.id +
              ".jpg'");
    }
  }

  // The image's width and height: the real ones when known, else <size>.
  std::optional<std::pair<int, int>> image_size() const {
    if (ctx_.image) return std::pair{ctx_.image->width, ctx_.image->height};
    if (ann_->has_size && det_->size_read && ann_->size.width > 0 && ann_->size.height > 0) {
      return std::pair{ann_->size.width, ann_->size.height};
    }
    return std::nullopt;
  }

  void check_objects() {
    const auto& objs = ann_->objects;
    if (objs.empty()) add("no-objects", {1, 1}, std::nullopt, "the image has no objects");
    const auto size = image_size();
    for (std::size_t k = 0; k < objs.size(); ++k) {
      const Object& o = objs[k];
      if (where(k).name.line > 0 && class_position(*ctx_.classes, o.name) < 0) {
        add("unknown-class", where(k).name, object_of(k),
            "class '" + o.name + "' is not in the class list");
      }
      if (!finite(o.box)) continue;
      if (o.box.xmin > o.box.xmax || o.box.ymin > o.box.ymax) {
        add("box-inverted", where(k).bndbox, object_of(k),
            "box " + box_text(o.box) + " has " +
                (o.box.xmin > o.box.xmax ? "xmin > xmax" : "ymin > ymax"));
      }
      if (size && (o.box.xmin < 1 || o.box.ymin < 1 || o.box.xmax > size->first ||
                   o.box.ymax > size->second)) {
        add("box-outside-image", where(k).bndbox, object_of(k),
            "box " + box_text(o.box) + " reaches beyond the " + std::to_string(size->first) + "x" +
                std::to_string(size->second) + " image (1-based: 1.." +
                std::to_string(size->first) + ", 1.." + std::to_string(size->second) + ")");
      }
    }
    check_duplicates();
  }

  // duplicate-object: each object whose box nearly repeats that of an earlier object of its
  // class, once, against the first such object in file order (near-linear: see
  // vmrd::first_near_duplicates).
  void check_duplicates() {
    const auto& objs = ann_->objects;
    std::vector<Box> boxes;
    std::vector<int> groups;
    boxes.reserve(objs.size());
    groups.reserve(objs.size());
    std::map<std::string, int> class_group;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < objs.size(); ++k) {
      const Object& o = objs[k];
      // An object without a readable index is left out: the finding would name no object.
      boxes.push_back(indexed(k) ? o.box : Box{nan, nan, nan, nan});
      groups.push_back(class_group.emplace(class_key(o.name), static_cast<int>(class_group.size()))
                           .first->second);
    }
    const std::vector<std::size_t> first = first_near_duplicates(boxes, groups, 0.95);
    for (std::size_t j = 0; j < objs.size(); ++j) {
      if (first[j] == kNoBox) continue;
      const Object& earlier = objs[first[j]];
      const double v = box_iou(earlier.box, objs[j].box);
      add("duplicate-object", where(j).object, objs[j].index,
          "object " + label(objs[j]) + " has nearly the same box as object " + label(earlier) +
              " (IoU " + format_number(std::round(v * 1000) / 1000) + ")");
    }
  }

  void check_relations() {
    const auto& objs = ann_->objects;
    std::map<int, std::size_t> first;  // index -> first position, of the objects indexed
    for (std::size_t k = 0; k < objs.size(); ++k) {
      if (!indexed(k)) continue;
      auto [it, inserted] = first.emplace(objs[k].index, k);
      if (!inserted) {
        add("duplicate-index", where(k).index, objs[k].index,
            "index " + std::to_string(objs[k].index) + " is also the index of the object at line " +
                std::to_string(where(it->second).object.line));
      }
    }
    // Who lists whom, sorted, for the one-sided check in O(log n) each (an object may hold
    // 100,000 others).
    std::vector<std::pair<std::size_t, int>> parent_links, child_links;  // (position, index)
    for (std::size_t k = 0; k < objs.size(); ++k) {
      for (int p : objs[k].parents) parent_links.emplace_back(k, p);
      for (int c : objs[k].children) child_links.emplace_back(k, c);
    }
    std::sort(parent_links.begin(), parent_links.end());
    std::sort(child_links.begin(), child_links.end());
    auto lists = [&](std::size_t position, int index) {
      const std::pair<std::size_t, int> link{position, index};
      return std::pair{std::binary_search(parent_links.begin(), parent_links.end(), link),
                       std::binary_search(child_links.begin(), child_links.end(), link)};
    };
    for (std::size_t k = 0; k < objs.size(); ++k) {
      if (!indexed(k)) continue;  // what its lists say cannot be tied to it
      const Object& o = objs[k];
      for (int pass = 0; pass < 2; ++pass) {
        const bool fathers = pass == 0;
        const std::vector<int>& list = fathers ? o.parents : o.children;
        const ElementPosition at = fathers ? where(k).father : where(k).children;
        const char* tag = fathers ? "<father>" : "<children>";
        std::set<int> reported;
        for (int n : list) {
          if (!reported.insert(n).second) continue;
          if (n == o.index) {
            add("self-relation", at, o.index, "object " + label(o) + " names itself in " + tag);
            continue;
          }
          auto it = first.find(n);
          if (it == first.end()) {
            // With an object whose <index> cannot be read, `n` may be that object's.
            if (!all_indexed_) continue;
            add("missing-relation-target", at, o.index,
                std::string(tag) + " of object " + label(o) + " names index " + std::to_string(n) +
                    ", which no object has");
            continue;
          }
          const Object& other = objs[it->second];
          auto [other_parents, other_children] = lists(it->second, o.index);
          // The other side is known only when the other's list was read whole.
          if (fathers && !other_children && where(it->second).children_read) {
            add("relation-one-sided", at, o.index,
                "object " + label(o) + " rests on " + label(other) + ", but " +
                    std::to_string(other.index) + " does not list " + std::to_string(o.index) +
                    " in <children>");
          } else if (!fathers && !other_parents && where(it->second).father_read) {
            add("relation-one-sided", at, o.index,
                "object " + label(other) + " rests on " + label(o) + " (its <children>), but " +
                    std::to_string(other.index) + " does not list " + std::to_string(o.index) +
                    " in <father>");
          }
        }
      }
    }
    // The cycles among the objects indexed (an object without an index has no place in them).
    Annotation indexed_only;
    const Annotation* graph = ann_;
    if (!all_indexed_) {
      for (std::size_t k = 0; k < objs.size(); ++k) {
        if (indexed(k)) indexed_only.objects.push_back(objs[k]);
      }
      graph = &indexed_only;
    }
    const std::vector<int> cycle = find_cycle(*graph);
    if (!cycle.empty()) {
      std::unordered_map<int, std::size_t> position;  // index -> first indexed object with it
      for (std::size_t k = 0; k < objs.size(); ++k) {
        if (indexed(k)) position.emplace(objs[k].index, k);
      }
      const std::string text =
          format_cycle(cycle, [&](int idx) { return label(objs[position.at(idx)]); });
      const std::size_t pos = position.at(cycle.front());
      add("relation-cycle", where(pos).object, cycle.front(),
          "the relations form a cycle, each resting on the next: " + text);
    }
  }

  void check_image_size() {
    if (!ctx_.image || !ann_->has_size || !det_->size_read) return;
    if (ctx_.image->width != ann_->size.width || ctx_.image->height != ann_->size.height) {
      add("image-size-mismatch", det_->size, std::nullopt,
          "<size> says " + std::to_string(ann_->size.width) + "x" +
              std::to_string(ann_->size.height) + ", but the image is " +
              std::to_string(ctx_.image->width) + "x" + std::to_string(ctx_.image->height));
    }
  }

  void check_grasps() {
    if (!ctx_.dataset_has_grasps) return;
    if (!ctx_.grasp_unreadable.empty()) {
      out_.push_back(make_finding("grasp-unreadable", ctx_.grasp_file, std::nullopt, std::nullopt,
                                  std::nullopt, ctx_.grasp_unreadable));
      return;
    }
    if (!ctx_.grasp_text) {
      out_.push_back(make_finding("grasp-file-missing", ctx_.grasp_file, std::nullopt, std::nullopt,
                                  std::nullopt, "the dataset has grasp files, but not this one"));
      return;
    }
    check_utf8(*ctx_.grasp_text, ctx_.grasp_file, out_);
    GraspDetails details;
    const std::vector<Grasp> grasps =
        parse_grasps_detailed(*ctx_.grasp_text, ctx_.grasp_file, details);
    // Whose grasps the file holds: every good line's index, and those of bad lines that say.
    std::set<int> with_grasp;
    bool all_named = true;
    for (const GraspProblem& p : details.problems) {
      out_.push_back(make_finding("grasp-malformed", ctx_.grasp_file, p.line, p.column,
                                  std::nullopt, p.message));
      if (p.object_index) {
        with_grasp.insert(*p.object_index);
      } else {
        all_named = false;
      }
    }
    std::set<int> indices;  // of the objects indexed
    for (std::size_t k = 0; k < ann_->objects.size(); ++k) {
      if (indexed(k)) indices.insert(ann_->objects[k].index);
    }
    for (std::size_t k = 0; k < grasps.size(); ++k) {
      const int idx = grasps[k].object_index;
      // With an object whose <index> cannot be read, the grasp may be that object's.
      if (all_indexed_ && !indices.count(idx)) {
        out_.push_back(make_finding(
            "grasp-unknown-object", ctx_.grasp_file, details.lines[k], 1, std::nullopt,
            "grasp names object index " + std::to_string(idx) + ", which no object has"));
      }
      with_grasp.insert(idx);
    }
    // A bad line that names no object may be any object's grasp.
    if (!all_named) return;
    for (std::size_t k = 0; k < ann_->objects.size(); ++k) {
      const Object& o = ann_->objects[k];
      if (indexed(k) && !with_grasp.count(o.index)) {
        add("object-without-grasp", where(k).object, o.index,
            "object " + label(o) + " has no grasp in " + ctx_.grasp_file);
      }
    }
  }

  const AnnotationContext& ctx_;
  std::vector<Finding>& out_;
  const Annotation* ann_ = nullptr;
  const AnnotationDetails* det_ = nullptr;
  bool all_indexed_ = true;  // every object's <index> was read
};

std::string relative_to(const fs::path& p, const fs::path& root) {
  return p.lexically_relative(root).generic_string();
}

// Keeps the first `max` findings of each code and file (0: all), in their order, and counts the
// others: `suppressed` gets one entry per code and file with findings left out, `after` the
// position (in the findings kept) of its last finding kept, in that order.
void cap_findings(std::vector<Finding>& findings, std::size_t max,
                  std::vector<SuppressedFindings>& suppressed) {
  if (max == 0) return;
  struct Group {
    std::size_t kept = 0, left_out = 0, last = 0;  // last: its last finding kept, new position
    Severity severity = Severity::error;
  };
  // Keys view the findings, which stay in place until the groups are done.
  std::map<std::pair<std::string_view, std::string_view>, Group> groups;
  std::vector<bool> keep(findings.size(), false);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < findings.size(); ++k) {
    Group& g = groups[{findings[k].file, findings[k].code}];
    if (g.kept == max) {
      ++g.left_out;
      continue;
    }
    ++g.kept;
    g.last = kept++;
    g.severity = findings[k].severity;
    keep[k] = true;
  }
  const std::size_t first = suppressed.size();
  for (const auto& [key, g] : groups) {
    if (g.left_out == 0) continue;
    suppressed.push_back(
        {std::string(key.second), g.severity, std::string(key.first), g.left_out, g.last});
  }
  groups.clear();
  std::size_t out = 0;
  for (std::size_t k = 0; k < findings.size(); ++k) {
    if (!keep[k]) continue;
    if (out != k) findings[out] = std::move(findings[k]);
    ++out;
  }
  findings.resize(out);
  std::sort(
      suppressed.begin() + static_cast<std::ptrdiff_t>(first), suppressed.end(),
      [](const SuppressedFindings& a, const SuppressedFindings& b) { return a.after < b.after; });
}

}  // namespace

std::vector<Finding> validate_annotation_text(std::string_view xml, const AnnotationContext& ctx) {
  std::vector<Finding> out;
  AnnotationChecker(ctx, out).run(xml);
  sort_in_file_order(out, {ctx.file, ctx.grasp_file});
  return out;
}

std::size_t ValidationReport::errors() const {
  std::size_t n = static_cast<std::size_t>(
      std::count_if(findings.begin(), findings.end(),
                    [](const Finding& f) { return f.severity == Severity::error; }));
  for (const SuppressedFindings& s : suppressed) {
    if (s.severity == Severity::error) n += s.count;
  }
  return n;
}

std::size_t ValidationReport::warnings() const {
  std::size_t n = static_cast<std::size_t>(
      std::count_if(findings.begin(), findings.end(),
                    [](const Finding& f) { return f.severity == Severity::warning; }));
  for (const SuppressedFindings& s : suppressed) {
    if (s.severity == Severity::warning) n += s.count;
  }
  return n;
}

std::map<std::string, std::size_t> ValidationReport::by_code() const {
  std::map<std::string, std::size_t> counts;
  for (const Finding& f : findings) ++counts[f.code];
  for (const SuppressedFindings& s : suppressed) counts[s.code] += s.count;
  return counts;
}

std::string format_suppressed(const SuppressedFindings& s) {
  return s.file + ": " + to_string(s.severity) + ": [" + s.code + "] ... and " +
         std::to_string(s.count) + " more";
}

namespace {

// The class list: the one given, else classes.txt (its findings into `out`), else the 31 VMRD
// classes.
std::vector<std::string> load_class_list(const fs::path& root, const ValidateOptions& options,
                                         std::vector<Finding>& out) {
  std::vector<std::string> classes = options.classes;
  if (classes.empty()) {
    const fs::path class_file = root / "classes.txt";
    std::error_code ec;
    if (fs::exists(class_file, ec)) {
      try {
        check_utf8(read_file(class_file), "classes.txt", out);
        classes = read_class_file(class_file);
      } catch (const ParseError& e) {
        out.push_back(make_finding("class-list-malformed", "classes.txt",
                                   e.line() > 0 ? std::optional<int>(e.line()) : std::nullopt,
                                   e.line() > 0 ? std::optional<int>(e.column()) : std::nullopt,
                                   std::nullopt, e.reason() + "; using the 31 VMRD classes"));
      }
    }
    if (classes.empty()) classes = vmrd_classes();
  }
  return classes;
}

// The split files of ImageSets/Main (regular *.txt files), as (name, path), sorted.
std::vector<std::pair<std::string, fs::path>> list_split_files(const fs::path& root) {
  const fs::path split_dir = root / "ImageSets" / "Main";
  std::vector<std::pair<std::string, fs::path>> split_files;
  std::error_code ec;
  if (fs::is_directory(split_dir, ec)) {
    for (const auto& e : fs::directory_iterator(split_dir, ec)) {
      if (e.path().extension() == ".txt" && e.is_regular_file()) {
        split_files.emplace_back(e.path().stem().string(), e.path());
      }
    }
  }
  std::sort(split_files.begin(), split_files.end());
  return split_files;
}

// What the split files hold: the ids of each readable one, why the others cannot be read, and
// the ids in any split.
struct SplitLists {
  std::map<std::string, std::vector<std::string>> splits;
  std::map<std::string, ParseError> unreadable;
  std::set<std::string> in_any_split;
};

// Reads each split file, with lines, and checks it against the annotations (findings into
// `out`).
SplitLists read_split_lists(const fs::path& root,
                            const std::vector<std::pair<std::string, fs::path>>& split_files,
                            const std::vector<std::string>& all_ids, std::vector<Finding>& out) {
  SplitLists lists;
  std::map<std::string, std::pair<std::string, int>> seen_in;  // id -> (split file, line)
  for (const auto& [name, path] : split_files) {
    const std::string file = relative_to(path, root);
    check_utf8_name(name, file, out);
    std::string text;
    std::vector<ImageSetEntry> entries;
    try {
      text = read_file(path);
      check_utf8(text, file, out);
      entries = parse_image_set_entries(text, file);
    } catch (const ParseError& e) {
      lists.unreadable.emplace(name, e);
      out.push_back(make_finding(
          "split-malformed", file, e.line() > 0 ? std::optional<int>(e.line()) : std::nullopt,
          e.line() > 0 ? std::optional<int>(e.column()) : std::nullopt, std::nullopt, e.reason()));
      continue;
    }
    std::vector<std::string>& ids = lists.splits[name];
    for (const ImageSetEntry& e : entries) {
      ids.push_back(e.id);
      if (!std::binary_search(all_ids.begin(), all_ids.end(), e.id)) {
        out.push_back(
            make_finding("split-unknown-id", file, e.line, e.column, std::nullopt,
                         "id '" + e.id + "' has no annotation (Annotations/" + e.id + ".xml)"));
      }
      if (e.first_line != 0) {
        out.push_back(make_finding("split-duplicate-id", file, e.line, e.column, std::nullopt,
                                   repeated_id_message(e)));
        continue;
      }
      auto [other, first_time] = seen_in.emplace(e.id, std::pair{file, e.line});
      if (!first_time) {
        out.push_back(make_finding("split-overlap", file, e.line, e.column, std::nullopt,
                                   "id '" + e.id + "' is also in " + other->second.first + ":" +
                                       std::to_string(other->second.second)));
      }
      lists.in_any_split.insert(e.id);
    }
  }
  return lists;
}

// The ids to check: every annotation (a no-splits finding into `out` when there are no split
// files), or those of the split asked for that have an annotation, once each. Throws
// ParseError when that split cannot be read or does not exist.
std::vector<std::string> ids_to_check(const fs::path& root, const ValidateOptions& options,
                                      const std::vector<std::string>& all_ids, bool no_split_files,
                                      const SplitLists& lists, std::vector<Finding>& out) {
  std::vector<std::string> ids;
  if (options.split.empty()) {
    ids = all_ids;
    if (no_split_files) {
      out.push_back(make_finding("no-splits", "ImageSets/Main", std::nullopt, std::nullopt,
                                 std::nullopt,
                                 "no split files; trainval.txt and test.txt expected"));
    }
    return ids;
  }
  auto it = lists.splits.find(options.split);
  if (auto bad = lists.unreadable.find(options.split); bad != lists.unreadable.end()) {
    throw bad->second;  // the split asked for cannot be read: say where and why
  }
  if (it == lists.splits.end()) {
    throw ParseError(image_set_path(root, options.split).string(), 0, 0,
                     "no split named '" + options.split + "'");
  }
  for (const std::string& id : it->second) {
    if (std::binary_search(all_ids.begin(), all_ids.end(), id) &&
        std::find(ids.begin(), ids.end(), id) == ids.end()) {
      ids.push_back(id);
    }
  }
  return ids;
}

// What checking one annotation needs besides its id.
struct CheckSetting {
  const fs::path* root;
  const std::vector<std::string>* classes;
  bool check_images = true;
  bool has_grasps = false;
  // Whether an annotation in no split is a finding (every annotation checked, splits there).
  bool want_in_split = false;
  const std::set<std::string>* in_any_split;
};

// Every finding about annotation `id`, its image and its grasps, in file order (the
// annotation's, then its image's, then its grasps').
std::vector<Finding> check_annotation(const std::string& id, const CheckSetting& s) {
  const fs::path& root = *s.root;
  std::vector<Finding> f;
  AnnotationContext ctx;
  ctx.id = id;
  ctx.file = "Annotations/" + id + ".xml";
  ctx.classes = s.classes;
  ctx.dataset_has_grasps = s.has_grasps;
  ctx.grasp_file = "Grasps/" + id + ".txt";
  const std::string image_file = "JPEGImages/" + id + ".jpg";
  std::string xml;
  try {
    xml = read_file(annotation_path(root, id));
  } catch (const ParseError& e) {
    std::error_code dir;
    f.push_back(make_finding(
        "annotation-unreadable", ctx.file, std::nullopt, std::nullopt, std::nullopt,
        fs::is_directory(annotation_path(root, id), dir) ? "is a directory, not an annotation file"
                                                         : e.reason()));
    return f;
  }
  if (s.check_images) {
    const fs::path image = image_path(root, id);
    try {
      ctx.image = read_image_header(image);
    } catch (const ParseError& e) {
      std::error_code missing;
      if (!fs::exists(image, missing)) {
        f.push_back(make_finding("image-missing", image_file, std::nullopt, std::nullopt,
                                 std::nullopt, "no image for annotation " + ctx.file));
      } else {
        f.push_back(make_finding("image-unreadable", image_file, std::nullopt, std::nullopt,
                                 std::nullopt, e.reason()));
      }
    }
  }
  if (s.has_grasps) {
    const fs::path grasps = grasp_path(root, id);
    try {
      ctx.grasp_text = read_file(grasps);
    } catch (const ParseError& e) {
      // No grasp file is grasp-file-missing (the checks say so); one that is there but cannot
      // be read is not missing.
      std::error_code there;
      if (fs::is_directory(grasps, there)) {
        ctx.grasp_unreadable = "is a directory, not a grasp file";
      } else if (fs::exists(fs::symlink_status(grasps, there))) {
        ctx.grasp_unreadable = e.reason();
      }
    }
  }
  std::vector<Finding> own = validate_annotation_text(xml, ctx);
  f.insert(f.end(), std::make_move_iterator(own.begin()), std::make_move_iterator(own.end()));
  check_utf8_name(id, ctx.file, f);
  if (s.want_in_split && !s.in_any_split->count(id)) {
    f.push_back(make_finding("not-in-split", ctx.file, std::nullopt, std::nullopt, std::nullopt,
                             "annotation '" + id + "' is in no split"));
  }
  // File order: the annotation's findings, then its image's, then its grasps'.
  sort_in_file_order(f, {ctx.file, image_file, ctx.grasp_file});
  return f;
}

// Appends each annotation's findings, and what was left out of them, to the report, the
// positions of what was left out shifted by the findings before them.
void merge_findings(std::vector<std::vector<Finding>>& per_id,
                    std::vector<std::vector<SuppressedFindings>>& per_id_suppressed,
                    ValidationReport& report) {
  std::vector<Finding>& out = report.findings;
  for (std::size_t k = 0; k < per_id.size(); ++k) {
    const std::size_t offset = out.size();
    for (SuppressedFindings& s : per_id_suppressed[k]) {
      s.after += offset;
      report.suppressed.push_back(std::move(s));
    }
    out.insert(out.end(), std::make_move_iterator(per_id[k].begin()),
               std::make_move_iterator(per_id[k].end()));
    std::vector<Finding>().swap(per_id[k]);
  }
}

}  // namespace

ValidationReport validate_dataset(const fs::path& root, const ValidateOptions& options) {
  ValidationReport report;
  const std::vector<std::string> all_ids = list_annotation_ids(root);  // throws: not a dataset
  std::vector<Finding>& out = report.findings;

  const std::vector<std::string> classes = load_class_list(root, options, out);
  const std::vector<std::pair<std::string, fs::path>> split_files = list_split_files(root);
  const SplitLists lists = read_split_lists(root, split_files, all_ids, out);
  const std::vector<std::string> ids =
      ids_to_check(root, options, all_ids, split_files.empty(), lists, out);

  std::error_code ec;
  CheckSetting setting;
  setting.root = &root;
  setting.classes = &classes;
  setting.check_images = options.check_images;
  setting.has_grasps = fs::is_directory(root / "Grasps", ec);
  setting.want_in_split = options.split.empty() && !split_files.empty();
  setting.in_any_split = &lists.in_any_split;
  const std::size_t total = ids.size();
  std::vector<std::vector<Finding>> per_id(total);

  // The class list's and the split lists' findings, each file in order, before the images'.
  sort_in_file_order(out);

  // Each file's findings are capped as soon as they are made, so memory stays bounded by the
  // cap; the files' findings are then merged, the positions of what was left out shifted.
  std::vector<std::vector<SuppressedFindings>> per_id_suppressed(total);
  parallel_for(
      total, options.threads,
      [&](std::size_t k) {
        per_id[k] = check_annotation(ids[k], setting);
        cap_findings(per_id[k], options.max_per_code, per_id_suppressed[k]);
      },
      options.progress);

  cap_findings(out, options.max_per_code, report.suppressed);
  merge_findings(per_id, per_id_suppressed, report);
  report.annotations = total;
  return report;
}

}  // namespace vmrd::validators

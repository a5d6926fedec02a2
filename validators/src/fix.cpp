#include "vmrd/validators/fix.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "vmrd/classes.hpp"
#include "vmrd/copy.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_header.hpp"
#include "vmrd/number.hpp"
#include "vmrd/staged_folder.hpp"
#include "vmrd/xml_io.hpp"

namespace fs = std::filesystem;

namespace vmrd::validators {

namespace {}  // namespace

Annotation fix_annotation(const Annotation& input, const FixContext& ctx,
                          std::vector<Repair>& repairs) {
  Annotation a = input;
  auto note = [&](const char* code, const Object& o, std::string message) {
    repairs.push_back({code, ctx.file, o.index, std::move(message)});
  };

  // Class names written as the list writes them.
  for (Object& o : a.objects) {
    const int pos = class_position(*ctx.classes, o.name);
    if (pos >= 0 && o.name != (*ctx.classes)[static_cast<std::size_t>(pos)]) {
      const std::string& canonical = (*ctx.classes)[static_cast<std::size_t>(pos)];
      note("class-name", o, "class '" + o.name + "' written as '" + canonical + "'");
      o.name = canonical;
    }
  }

  // Boxes clamped to the image, when that leaves a box.
  if (ctx.image_size) {
    const double w = ctx.image_size->first, h = ctx.image_size->second;
    for (Object& o : a.objects) {
      Box b = o.box;
      if (!std::isfinite(b.xmin + b.ymin + b.xmax + b.ymax)) continue;
      Box c{std::max(b.xmin, 1.0), std::max(b.ymin, 1.0), std::min(b.xmax, w), std::min(b.ymax, h)};
      if (c == b || c.xmin > c.xmax || c.ymin > c.ymax) continue;
      note("box-outside-image", o,
           "box clamped to the " + format_number(w) + "x" + format_number(h) + " image: (" +
               format_number(b.xmin) + ", " + format_number(b.ymin) + ", " + format_number(b.xmax) +
               ", " + format_number(b.ymax) + ") -> (" + format_number(c.xmin) + ", " +
               format_number(c.ymin) + ", " + format_number(c.xmax) + ", " + format_number(c.ymax) +
               ")");
      o.box = c;
    }
  }

  // Relations: not when two objects share an index (which one is meant would be a guess).
  std::set<int> indices;
  for (const Object& o : a.objects) {
    if (!indices.insert(o.index).second) return a;
  }
  for (Object& o : a.objects) {
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<int>& list = pass == 0 ? o.parents : o.children;
      const char* tag = pass == 0 ? "<father>" : "<children>";
      std::vector<int> kept;
      for (int n : list) {
        if (n == o.index) {
          note("self-relation", o, "removed its own index " + std::to_string(n) + " from " + tag);
        } else if (!indices.count(n)) {
          note("missing-relation-target", o,
               "removed " + std::to_string(n) + " from " + tag + ": no object has that index");
        } else {
          kept.push_back(n);
        }
      }
      list = std::move(kept);
    }
  }
  // The missing side of one-sided relations (after the removals, so only real objects). Looked
  // up by index and by pair, not by scanning: an image may hold 100,000 objects, or one object
  // 100,000 others.
  std::unordered_map<int, std::size_t> position;
  position.reserve(a.objects.size());
  for (std::size_t k = 0; k < a.objects.size(); ++k) position.emplace(a.objects[k].index, k);
  std::set<std::pair<int, int>> child_links, parent_links;  // (object, index it lists)
  for (const Object& o : a.objects) {
    for (int c : o.children) child_links.emplace(o.index, c);
    for (int p : o.parents) parent_links.emplace(o.index, p);
  }
  for (std::size_t k = 0; k < a.objects.size(); ++k) {
    const int self = a.objects[k].index;
    const std::vector<int> parents = a.objects[k].parents, children = a.objects[k].children;
    for (int p : parents) {
      Object& support = a.objects[position.at(p)];
      if (child_links.emplace(p, self).second) {
        support.children.push_back(self);
        note("relation-one-sided", support,
             "added " + std::to_string(self) + " to <children>: " + std::to_string(self) +
                 " lists " + std::to_string(p) + " in <father>");
      }
    }
    for (int c : children) {
      Object& top = a.objects[position.at(c)];
      if (parent_links.emplace(c, self).second) {
        top.parents.push_back(self);
        note("relation-one-sided", top,
             "added " + std::to_string(self) + " to <father>: " + std::to_string(self) + " lists " +
                 std::to_string(c) + " in <children>");
      }
    }
  }
  return a;
}

FixReport fix_dataset(const fs::path& root, const FixOptions& options) {
  if (options.in_place == !options.out.empty()) {
    throw std::runtime_error("give exactly one of -o OUT and --in-place");
  }
  const std::vector<std::string> ids = list_annotation_ids(root);
  const std::vector<std::string> classes =
      options.classes.empty() ? load_class_list(root) : options.classes;
  const bool copy = !options.in_place;
  if (copy) check_output_folder(options.out, root, options.force);
  const bool write = !options.dry_run;
  // A fixed copy is whole or nothing: written into a temporary folder beside OUT and moved into
  // place at the end (staged_folder.hpp).
  std::optional<StagedFolder> staged;
  if (write && copy) {
    staged.emplace(options.out, root, options.force, "fix");
    fs::create_directories(staged->path() / "Annotations");
  }
  const fs::path out = staged ? staged->path() : fs::path();

  if (options.in_place) {
    // Before anything is written: an annotation that is a dangling symbolic link or a loop of
    // links is refused here, so that a refusal leaves the whole dataset as it was (a link that
    // leads to a file is written through, see write_file_atomic).
    for (const std::string& id : ids) (void)write_target(annotation_path(root, id));
  }

  FixReport report;
  for (const std::string& id : ids) {
    const fs::path path = annotation_path(root, id);
    const std::string file = "Annotations/" + id + ".xml";
    const std::string text = read_file(path);
    ++report.annotations;
    AnnotationDetails details;
    const Annotation a = parse_annotation_detailed(text, file, details);
    if (!details.problems.empty()) {
      const ParseProblem& p = details.problems.front();
      report.not_fixed.emplace_back(file, file + ":" + std::to_string(p.line) + ":" +
                                              std::to_string(p.column) + ": " + p.message);
      if (write && copy) write_file_atomic(annotation_path(out, id), text, false);
      continue;
    }
    FixContext ctx;
    ctx.classes = &classes;
    ctx.file = file;
    try {
      const ImageHeader header = read_image_header(image_path(root, id));
      ctx.image_size = std::pair{header.width, header.height};
    } catch (const ParseError&) {
      if (a.has_size && a.size.width > 0 && a.size.height > 0) {
        ctx.image_size = std::pair{a.size.width, a.size.height};
      }
    }
    const std::size_t before = report.repairs.size();
    const Annotation fixed = fix_annotation(a, ctx, report.repairs);
    const std::string canonical = format_annotation(fixed);
    const bool changed = canonical != text;
    if (changed) {
      // Listed in every mode: -o writes the canonical form as --in-place does, so both say so.
      ++report.files_changed;
      if (report.repairs.size() == before) {
        report.repairs.push_back(
            {"canonical-form", file, std::nullopt, "rewritten in canonical form"});
      }
    }
    if (!write) continue;
    if (copy) {
      write_file_atomic(annotation_path(out, id), canonical, false);
    } else if (changed) {
      write_file_atomic(path, canonical, true);
    }
  }
  if (write && copy) {
    // Everything else is copied as it is.
    auto copy_tree = [&](const char* sub) {
      std::error_code ec;
      if (!fs::is_directory(root / sub, ec)) return;
      for (const auto& e : fs::recursive_directory_iterator(root / sub)) {
        const fs::path rel = fs::relative(e.path(), root);
        if (e.is_directory()) {
          fs::create_directories(out / rel);
        } else if (e.is_regular_file()) {
          fs::create_directories((out / rel).parent_path());
          write_file_atomic(out / rel, read_file(e.path()), false);
        }
      }
    };
    for (const char* sub : {"JPEGImages", "Grasps", "ImageSets"}) copy_tree(sub);
    std::error_code ec;
    if (fs::exists(root / "classes.txt", ec)) {
      write_file_atomic(out / "classes.txt", read_file(root / "classes.txt"), false);
    }
    sync_folder(out);
    staged->commit();
    report.notes = staged->notes();
  }
  return report;
}

}  // namespace vmrd::validators

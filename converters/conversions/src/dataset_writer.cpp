// The writer of VMRD folders that the imports end with, and the helpers the exporters share.
#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string>

#include "vmrd/conversions/conversion.hpp"
#include "vmrd/copy.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/staged_folder.hpp"
#include "vmrd/xml_io.hpp"

namespace fs = std::filesystem;

namespace vmrd {

std::vector<std::pair<std::size_t, std::size_t>> relation_pairs(const Annotation& ann,
                                                                std::size_t* dangling) {
  std::map<int, std::size_t> position;
  for (std::size_t k = 0; k < ann.objects.size(); ++k) {
    position.emplace(ann.objects[k].index, k);  // the first object with an index stands for it
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::set<std::pair<std::size_t, std::size_t>> seen;
  std::size_t missing = 0;
  auto add = [&](int parent, int child) {
    const auto p = position.find(parent);
    const auto c = position.find(child);
    if (p == position.end() || c == position.end()) {
      ++missing;
      return;
    }
    if (seen.insert({p->second, c->second}).second) pairs.emplace_back(p->second, c->second);
  };
  for (const Object& o : ann.objects) {
    for (int child : o.children) add(o.index, child);
  }
  for (const Object& o : ann.objects) {
    for (int parent : o.parents) add(parent, o.index);
  }
  if (dangling) *dangling += missing;
  return pairs;
}

std::string describe_extras(const Dataset& dataset, std::size_t* count) {
  std::set<std::string> names;
  std::size_t n = 0;
  // Comments, processing instructions and text are kept as extras too: named by what they are.
  auto name_of = [](const XmlElement& e) {
    return e.kind == XmlKind::element   ? "<" + e.name + ">"
           : e.kind == XmlKind::comment ? std::string("comments")
           : e.kind == XmlKind::pi      ? std::string("processing instructions")
                                        : std::string("text");
  };
  for (const Annotation& a : dataset.annotations) {
    for (const ExtraElement& x : a.extra) names.insert(name_of(x.element));
    n += a.extra.size();
    for (const Object& o : a.objects) {
      for (const ExtraElement& x : o.extra) names.insert(name_of(x.element));
      n += o.extra.size();
    }
  }
  if (count) *count = n;
  std::string out;
  for (const std::string& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string count_of(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::size_t count_grasps(const Dataset& dataset) {
  if (dataset.root.empty()) return 0;
  std::error_code ec;
  if (!fs::is_directory(dataset.root / "Grasps", ec)) return 0;
  std::size_t n = 0;
  for (const std::string& id : dataset.ids) {
    const fs::path path = grasp_path(dataset.root, id);
    if (!fs::is_regular_file(path, ec)) continue;
    const std::string text = read_file(path);
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      const std::string_view line(text.data() + start, end - start);
      if (line.find_first_not_of(" \t\r") != std::string_view::npos) ++n;
      start = end + 1;
    }
  }
  return n;
}

namespace {

// A relative path that stays below its folder (no root, no "..").
bool safe_relative(const fs::path& p) {
  if (p.empty() || p.is_absolute() || p.has_root_name()) return false;
  for (const fs::path& part : p) {
    if (part == "..") return false;
  }
  return true;
}

}  // namespace

VmrdWriteResult write_vmrd_dataset(const Dataset& ds, const fs::path& out,
                                   const VmrdWriteOptions& options, ConversionReport* report) {
  StagedFolder staged(out, ds.root, options.force, "convert");
  const fs::path& dir = staged.path();
  for (const char* sub : {"Annotations", "JPEGImages", "ImageSets/Main"}) {
    fs::create_directories(dir / sub);
  }
  const DatasetFiles* files = options.files;
  VmrdWriteResult result;
  std::error_code ec;
  for (std::size_t k = 0; k < ds.ids.size() && k < ds.annotations.size(); ++k) {
    if (options.cancelled && options.cancelled()) {
      throw Cancelled("convert: cancelled; " + out.string() + " left as it was");
    }
    const std::string& id = ds.ids[k];
    const Annotation& ann = ds.annotations[k];
    write_annotation(annotation_path(dir, id), ann, /*durable=*/false);
    if (files && k < files->grasps.size() && files->grasps[k]) {
      if (result.grasp_files == 0) fs::create_directories(dir / "Grasps");
      write_grasps(grasp_path(dir, id), *files->grasps[k], /*durable=*/false);
      ++result.grasp_files;
    }
    std::vector<fs::path> candidates;
    if (files && k < files->images.size() && !files->images[k].empty()) {
      candidates.push_back(files->images[k]);
    }
    if (!options.images_from.empty()) {
      for (const char* sub : {"", "JPEGImages", "images"}) {
        if (!ann.filename.empty() && safe_relative(fs::path(ann.filename))) {
          candidates.push_back(options.images_from / sub / ann.filename);
        }
        candidates.push_back(options.images_from / sub / (id + ".jpg"));
      }
    }
    for (const fs::path& from : candidates) {
      if (!fs::is_regular_file(from, ec)) continue;
      // JPEGImages/<id>.jpg is the one name the toolkit reads (image_path); it reads pictures by
      // their bytes (JPEG or PNG), so a PNG keeps its bytes under that name.
      write_file_atomic(image_path(dir, id), read_file(from), /*durable=*/false);
      ++result.images;
      break;
    }
  }
  for (const auto& [name, ids] : ds.splits) {
    write_image_set(image_set_path(dir, name), ids, /*durable=*/false);
  }
  if (ds.has_class_file) {
    std::string text;
    for (const std::string& c : ds.classes) text += c + "\n";
    write_file_atomic(dir / "classes.txt", text, /*durable=*/false);
  }
  sync_folder(dir);
  staged.commit();
  if (report) {
    report->notes.insert(report->notes.end(), staged.notes().begin(), staged.notes().end());
    if (!options.images_from.empty()) {
      report->notes.push_back("copied " + std::to_string(result.images) + " of " +
                              std::to_string(ds.ids.size()) + " images");
    }
  }
  return result;
}

void write_vmrd_dataset(const Dataset& ds, const fs::path& out, bool force,
                        const fs::path& images_from, ConversionReport* report) {
  VmrdWriteOptions options;
  options.force = force;
  options.images_from = images_from;
  write_vmrd_dataset(ds, out, options, report);
}

}  // namespace vmrd

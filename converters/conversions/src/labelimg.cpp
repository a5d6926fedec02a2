// LabelImg VOC XML. Reading goes through vmrd's own XML reader (the same checks and positions),
// forgiving only what LabelImg never writes: <index>, <father> and <children>.
#include "vmrd/conversions/labelimg.hpp"

#include <algorithm>
#include <set>

#include "vmrd/classes.hpp"
#include "vmrd/copy.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/xml_io.hpp"

namespace fs = std::filesystem;

namespace vmrd {

namespace {

bool ends_with(std::string_view s, std::string_view end) {
  return s.size() >= end.size() && s.substr(s.size() - end.size()) == end;
}

// Whether a file's name is one LabelImg writes and a VMRD id can be made of.
bool usable_stem(const std::string& stem) {
  if (stem.empty()) return false;
  for (char c : stem) {
    if (static_cast<unsigned char>(c) <= ' ') return false;
  }
  return true;
}

std::size_t relations_in(const Annotation& ann) {
  std::size_t n = 0;
  for (const Object& o : ann.objects) n += o.parents.size() + o.children.size();
  return n;
}

}  // namespace

Annotation parse_labelimg(std::string_view xml, const std::string& path, ConversionReport& report) {
  AnnotationDetails details;
  Annotation ann = parse_annotation_detailed(xml, path, details);
  for (const ParseProblem& p : details.problems) {
    const bool relation_field =
        p.kind == ProblemKind::missing_element &&
        (ends_with(p.message, "<index>") || ends_with(p.message, "<father>") ||
         ends_with(p.message, "<children>"));
    if (!relation_field) throw ParseError(path, p.line, p.column, p.message);
  }
  const std::size_t relations = relations_in(ann);
  if (relations > 0) {
    report.dropped.push_back(path + ": " +
                             count_of(relations, "relation entry", "relation entries") +
                             " in <father>/<children> (LabelImg import numbers objects 1..n "
                             "and reads no relations)");
  }
  int index = 1;
  for (Object& o : ann.objects) {
    o.index = index++;
    o.parents.clear();
    o.children.clear();
  }
  return ann;
}

Dataset read_labelimg_folder(const fs::path& folder, ConversionReport& report) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw ParseError(folder.string(), 0, 0, "not a folder of LabelImg XML files");
  }
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    if (e.is_regular_file(ec) && e.path().extension() == ".xml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  Dataset ds;
  ds.classes = vmrd_classes();
  std::vector<std::string> added;
  for (const fs::path& file : files) {
    const std::string id = file.stem().string();
    if (!usable_stem(id)) {
      throw ParseError(file.string(), 0, 0, "the file name cannot be a VMRD image id");
    }
    Annotation ann = parse_labelimg(read_file(file), file.string(), report);
    for (const Object& o : ann.objects) {
      if (class_position(ds.classes, o.name) < 0 && !class_key(o.name).empty()) {
        ds.classes.push_back(class_key(o.name));
        added.push_back(class_key(o.name));
      }
    }
    ds.ids.push_back(id);
    ds.annotations.push_back(std::move(ann));
  }
  if (!added.empty()) {
    // Classes beyond VMRD's 31: the list is written as classes.txt.
    ds.has_class_file = true;
    std::string list;
    for (const std::string& c : added) list += (list.empty() ? "" : ", ") + c;
    report.notes.push_back("classes.txt: the 31 VMRD classes and " +
                           count_of(added.size(), "class", "classes") + " found: " + list);
  }
  ds.splits["all"] = ds.ids;
  return ds;
}

std::string format_labelimg(const Annotation& annotation) {
  // format_annotation writes each relation field on one line at depth 2 (inside <object>); an
  // unknown element cannot be named <index>, <father> or <children> there, since those are known.
  const std::string xml = format_annotation(annotation);
  std::string out;
  out.reserve(xml.size());
  std::size_t start = 0;
  while (start < xml.size()) {
    std::size_t end = xml.find('\n', start);
    end = end == std::string::npos ? xml.size() : end + 1;
    const std::string_view line(xml.data() + start, end - start);
    const bool relation = line.rfind("\t\t<index>", 0) == 0 || line.rfind("\t\t<father>", 0) == 0 ||
                          line.rfind("\t\t<children>", 0) == 0;
    if (!relation) out += line;
    start = end;
  }
  return out;
}

void write_labelimg_folder(const Dataset& ds, const fs::path& out, bool force,
                           ConversionReport& report) {
  check_output_folder(out, ds.root, force);
  fs::create_directories(out);
  std::size_t relations = 0, renumbered = 0, images = 0;
  std::error_code ec;
  for (std::size_t k = 0; k < ds.ids.size() && k < ds.annotations.size(); ++k) {
    const std::string& id = ds.ids[k];
    const Annotation& ann = ds.annotations[k];
    write_file_atomic(out / (id + ".xml"), format_labelimg(ann), /*durable=*/false);
    relations += relation_pairs(ann).size();
    for (std::size_t o = 0; o < ann.objects.size(); ++o) {
      if (ann.objects[o].index != static_cast<int>(o) + 1) {
        ++renumbered;
        break;
      }
    }
    if (!ds.root.empty()) {
      const fs::path from = image_path(ds.root, id);
      const std::string name = fs::path(ann.filename).filename().string();
      if (fs::path(name).extension() != ".xml" && fs::is_regular_file(from, ec)) {
        write_file_atomic(out / (name.empty() ? id + ".jpg" : name), read_file(from), false);
        ++images;
      }
    }
  }
  sync_folder(out);
  if (relations > 0) {
    report.dropped.push_back(count_of(relations, "relation", "relations") +
                             " (LabelImg VOC has no <father>/<children>)");
  }
  if (renumbered > 0) {
    report.dropped.push_back("the <index> of the objects of " +
                             count_of(renumbered, "annotation", "annotations") +
                             " (LabelImg has none; an import numbers objects 1..n in file order)");
  }
  if (const std::size_t grasps = count_grasps(ds); grasps > 0) {
    report.dropped.push_back(count_of(grasps, "grasp", "grasps") +
                             " (LabelImg has no grasp rectangles)");
  }
  if (!ds.root.empty()) report.notes.push_back("copied " + count_of(images, "image", "images"));
}

}  // namespace vmrd

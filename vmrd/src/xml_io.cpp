#include "vmrd/xml_io.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cstring>
#include <initializer_list>

#include "text.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {

namespace {

// Everything the parser needs to turn a node into `path:line:col`.
class Reader {
 public:
  Reader(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const {
    // offset_debug() is the offset of the element's name; report its '<'.
    std::ptrdiff_t offset = node.offset_debug();
    if (offset > 0) --offset;
    fail_at(offset < 0 ? 0 : static_cast<std::size_t>(offset), what);
  }

  [[noreturn]] void fail_at(std::size_t offset, const std::string& what) const {
    TextPosition pos = position_of(text_, offset);
    throw ParseError(path_, pos.line, pos.column, what);
  }

  pugi::xml_node require(const pugi::xml_node& parent, const char* name) const {
    pugi::xml_node child = parent.child(name);
    if (!child) fail(parent, "<" + std::string(parent.name()) + "> has no <" + name + ">");
    return child;
  }

  double number(const pugi::xml_node& node) const {
    double v = 0;
    const char* s = node.child_value();
    if (!detail::parse_double(s, v)) {
      fail(node, "<" + std::string(node.name()) + "> is not a finite number: '" +
                     std::string(detail::trim(s)) + "'");
    }
    return v;
  }

  int integer(const pugi::xml_node& node) const {
    int v = 0;
    const char* s = node.child_value();
    if (!detail::parse_int(s, v)) {
      fail(node, "<" + std::string(node.name()) + "> is not an integer: '" +
                     std::string(detail::trim(s)) + "'");
    }
    return v;
  }

  // The <num> list of <father> or <children>.
  std::vector<int> num_list(const pugi::xml_node& list) const {
    std::vector<int> out;
    for (pugi::xml_node child = list.first_child(); child; child = child.next_sibling()) {
      if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
        if (!detail::trim(child.value()).empty()) {
          fail(list, "<" + std::string(list.name()) + "> holds text; expected <num> elements");
        }
        continue;
      }
      if (child.type() != pugi::node_element) continue;
      if (std::strcmp(child.name(), "num") != 0) {
        fail(child, "unexpected <" + std::string(child.name()) + "> in <" + list.name() +
                        ">; expected <num>");
      }
      out.push_back(integer(child));
    }
    return out;
  }

 private:
  std::string_view text_;
  const std::string& path_;
};

XmlElement to_element(const pugi::xml_node& node) {
  XmlElement e;
  e.name = node.name();
  for (pugi::xml_attribute a : node.attributes()) e.attributes.emplace_back(a.name(), a.value());
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    switch (child.type()) {
      case pugi::node_pcdata:
      case pugi::node_cdata:
        e.text += child.value();
        break;
      case pugi::node_element:
        e.children.push_back(to_element(child));
        break;
      default:
        break;
    }
  }
  return e;
}

bool is(const pugi::xml_node& node, const char* name) {
  return std::strcmp(node.name(), name) == 0;
}

// Fails on a second occurrence of a known element: which one to believe would be a guess.
void once(const Reader& reader, const pugi::xml_node& node, bool& seen) {
  if (seen) {
    reader.fail(node,
                "<" + std::string(node.name()) + "> given twice in <" + node.parent().name() + ">");
  }
  seen = true;
}

Box read_box(const Reader& reader, const pugi::xml_node& node, std::vector<ExtraElement>& extra) {
  Box box;
  bool seen[4] = {false, false, false, false};
  double* fields[4] = {&box.xmin, &box.ymin, &box.xmax, &box.ymax};
  static const char* names[4] = {"xmin", "ymin", "xmax", "ymax"};
  std::string after;
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    int k = 0;
    while (k < 4 && !is(child, names[k])) ++k;
    if (k == 4) {
      extra.push_back({after, -1, to_element(child)});
      continue;
    }
    once(reader, child, seen[k]);
    *fields[k] = reader.number(child);
    after = names[k];
  }
  for (int k = 0; k < 4; ++k) {
    if (!seen[k]) reader.fail(node, "<bndbox> has no <" + std::string(names[k]) + ">");
  }
  return box;
}

ImageSize read_size(const Reader& reader, const pugi::xml_node& node,
                    std::vector<ExtraElement>& extra) {
  ImageSize size;
  bool seen[3] = {false, false, false};
  int* fields[3] = {&size.width, &size.height, &size.depth};
  static const char* names[3] = {"width", "height", "depth"};
  std::string after;
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    int k = 0;
    while (k < 3 && !is(child, names[k])) ++k;
    if (k == 3) {
      extra.push_back({after, -1, to_element(child)});
      continue;
    }
    once(reader, child, seen[k]);
    *fields[k] = reader.integer(child);
    after = names[k];
  }
  for (int k = 0; k < 2; ++k) {  // <depth> is optional: 3 when missing
    if (!seen[k]) reader.fail(node, "<size> has no <" + std::string(names[k]) + ">");
  }
  return size;
}

Object read_object(const Reader& reader, const pugi::xml_node& node,
                   std::vector<ExtraElement>& box_extra) {
  Object obj;
  bool seen_name = false, seen_pose = false, seen_truncated = false, seen_difficult = false,
       seen_box = false, seen_index = false, seen_father = false, seen_children = false;
  std::string after;
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    if (is(child, "name")) {
      once(reader, child, seen_name);
      obj.name = child.child_value();
    } else if (is(child, "pose")) {
      once(reader, child, seen_pose);
      obj.pose = child.child_value();
    } else if (is(child, "truncated")) {
      once(reader, child, seen_truncated);
      obj.truncated = reader.integer(child);
    } else if (is(child, "difficult")) {
      once(reader, child, seen_difficult);
      obj.difficult = reader.integer(child) != 0;
    } else if (is(child, "bndbox")) {
      once(reader, child, seen_box);
      obj.box = read_box(reader, child, box_extra);
    } else if (is(child, "index")) {
      once(reader, child, seen_index);
      obj.index = reader.integer(child);
    } else if (is(child, "father")) {
      once(reader, child, seen_father);
      obj.parents = reader.num_list(child);
    } else if (is(child, "children")) {
      once(reader, child, seen_children);
      obj.children = reader.num_list(child);
    } else {
      obj.extra.push_back({after, -1, to_element(child)});
      continue;
    }
    after = child.name();
  }
  if (!seen_name) reader.fail(node, "<object> has no <name>");
  if (!seen_box) reader.fail(node, "<object> has no <bndbox>");
  if (!seen_index) reader.fail(node, "<object> has no <index>");
  if (!seen_father) reader.fail(node, "<object> has no <father>");
  if (!seen_children) reader.fail(node, "<object> has no <children>");
  return obj;
}

// ---- writing ----

void append_escaped(std::string& out, std::string_view s, bool attribute) {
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
        if (attribute) {
          out += "&quot;";
        } else {
          out += c;
        }
        break;
      default:
        out += c;
    }
  }
}

void indent(std::string& out, int depth) {
  out.append(static_cast<std::size_t>(depth), '\t');
}

void write_element(std::string& out, const XmlElement& e, int depth) {
  indent(out, depth);
  out += '<';
  out += e.name;
  for (const auto& [name, value] : e.attributes) {
    out += ' ';
    out += name;
    out += "=\"";
    append_escaped(out, value, true);
    out += '"';
  }
  if (e.children.empty()) {
    if (e.text.empty()) {
      out += "/>\n";
      return;
    }
    out += '>';
    append_escaped(out, e.text, false);
  } else {
    out += ">\n";
    // Mixed content: the text goes first. Only white space between elements is usual here.
    if (!detail::trim(e.text).empty()) {
      indent(out, depth + 1);
      append_escaped(out, e.text, false);
      out += '\n';
    }
    for (const XmlElement& c : e.children) write_element(out, c, depth + 1);
    indent(out, depth);
  }
  out += "</";
  out += e.name;
  out += ">\n";
}

void write_leaf(std::string& out, int depth, const char* name, std::string_view value) {
  indent(out, depth);
  out += '<';
  out += name;
  out += '>';
  append_escaped(out, value, false);
  out += "</";
  out += name;
  out += ">\n";
}

// Writes the extras anchored after `after` (and, for "object", at `object_position`).
void write_extras(std::string& out, const std::vector<ExtraElement>& extra, int depth,
                  std::string_view after, int object_position = -1) {
  for (const ExtraElement& x : extra) {
    if (x.after == after && x.object_position == object_position) {
      write_element(out, x.element, depth);
    }
  }
}

void write_num_list(std::string& out, int depth, const char* name, const std::vector<int>& nums) {
  indent(out, depth);
  out += '<';
  out += name;
  out += '>';
  for (int n : nums) {
    out += "<num>";
    out += std::to_string(n);
    out += "</num>";
  }
  out += "</";
  out += name;
  out += ">\n";
}

// Objects of the Annotation with their <bndbox> extras carried separately, because a box has no
// place in the model for them; see the Object::extra anchors "bndbox/..." below.
constexpr const char* kBoxPrefix = "bndbox/";
constexpr const char* kSizePrefix = "size/";

void write_object(std::string& out, const Object& obj) {
  const int d = 2;
  indent(out, 1);
  out += "<object>\n";
  write_extras(out, obj.extra, d, "");
  write_leaf(out, d, "name", obj.name);
  write_extras(out, obj.extra, d, "name");
  write_leaf(out, d, "pose", obj.pose);
  write_extras(out, obj.extra, d, "pose");
  write_leaf(out, d, "truncated", std::to_string(obj.truncated));
  write_extras(out, obj.extra, d, "truncated");
  write_leaf(out, d, "difficult", obj.difficult ? "1" : "0");
  write_extras(out, obj.extra, d, "difficult");
  indent(out, d);
  out += "<bndbox>\n";
  const std::string box = kBoxPrefix;
  write_extras(out, obj.extra, d + 1, box);
  write_leaf(out, d + 1, "xmin", detail::format_number(obj.box.xmin));
  write_extras(out, obj.extra, d + 1, box + "xmin");
  write_leaf(out, d + 1, "ymin", detail::format_number(obj.box.ymin));
  write_extras(out, obj.extra, d + 1, box + "ymin");
  write_leaf(out, d + 1, "xmax", detail::format_number(obj.box.xmax));
  write_extras(out, obj.extra, d + 1, box + "xmax");
  write_leaf(out, d + 1, "ymax", detail::format_number(obj.box.ymax));
  write_extras(out, obj.extra, d + 1, box + "ymax");
  indent(out, d);
  out += "</bndbox>\n";
  write_extras(out, obj.extra, d, "bndbox");
  write_leaf(out, d, "index", std::to_string(obj.index));
  write_extras(out, obj.extra, d, "index");
  write_num_list(out, d, "father", obj.parents);
  write_extras(out, obj.extra, d, "father");
  write_num_list(out, d, "children", obj.children);
  write_extras(out, obj.extra, d, "children");
  // Extras whose anchor names nothing written above still must not be lost.
  static const char* const known[] = {
      "",       "name",     "pose",    "truncated",   "difficult",   "bndbox",      "index",
      "father", "children", "bndbox/", "bndbox/xmin", "bndbox/ymin", "bndbox/xmax", "bndbox/ymax"};
  for (const ExtraElement& x : obj.extra) {
    bool placed = x.object_position == -1 &&
                  std::find(std::begin(known), std::end(known), x.after) != std::end(known);
    if (!placed) write_element(out, x.element, d);
  }
  indent(out, 1);
  out += "</object>\n";
}

}  // namespace

Annotation parse_annotation(std::string_view xml, const std::string& path) {
  Reader reader(xml, path);
  pugi::xml_document doc;
  pugi::xml_parse_result result =
      doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_auto);
  if (!result) {
    reader.fail_at(static_cast<std::size_t>(result.offset < 0 ? 0 : result.offset),
                   std::string("XML is not well formed: ") + result.description());
  }
  pugi::xml_node root = doc.document_element();
  if (!root) reader.fail_at(0, "XML is not well formed: no root element");
  if (!is(root, "annotation")) {
    reader.fail(root, "root element is <" + std::string(root.name()) + ">, expected <annotation>");
  }

  Annotation ann;
  ann.has_folder = ann.has_filename = ann.has_size = false;
  ann.folder.clear();
  std::string after;
  int objects_seen = 0;
  for (pugi::xml_node child = root.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    if (is(child, "object")) {
      std::vector<ExtraElement> box_extra;
      Object obj = read_object(reader, child, box_extra);
      for (ExtraElement& x : box_extra) {
        x.after = kBoxPrefix + x.after;
        obj.extra.push_back(std::move(x));
      }
      ann.objects.push_back(std::move(obj));
      after = "object";
      ++objects_seen;
      continue;
    }
    if (is(child, "folder")) {
      once(reader, child, ann.has_folder);
      ann.folder = child.child_value();
    } else if (is(child, "filename")) {
      once(reader, child, ann.has_filename);
      ann.filename = child.child_value();
    } else if (is(child, "size")) {
      once(reader, child, ann.has_size);
      std::vector<ExtraElement> size_extra;
      ann.size = read_size(reader, child, size_extra);
      for (ExtraElement& x : size_extra) {
        x.after = kSizePrefix + x.after;
        ann.extra.push_back(std::move(x));
      }
    } else {
      ann.extra.push_back({after, after == "object" ? objects_seen - 1 : -1, to_element(child)});
      continue;
    }
    after = child.name();
  }
  return ann;
}

Annotation read_annotation(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return parse_annotation(text, path.string());
}

std::string format_annotation(const Annotation& ann) {
  std::string out;
  out.reserve(256 + ann.objects.size() * 400);
  out += "<annotation>\n";
  write_extras(out, ann.extra, 1, "");
  if (ann.has_folder) write_leaf(out, 1, "folder", ann.folder);
  write_extras(out, ann.extra, 1, "folder");
  if (ann.has_filename) write_leaf(out, 1, "filename", ann.filename);
  write_extras(out, ann.extra, 1, "filename");
  if (ann.has_size) {
    const std::string size = kSizePrefix;
    indent(out, 1);
    out += "<size>\n";
    write_extras(out, ann.extra, 2, size);
    write_leaf(out, 2, "width", std::to_string(ann.size.width));
    write_extras(out, ann.extra, 2, size + "width");
    write_leaf(out, 2, "height", std::to_string(ann.size.height));
    write_extras(out, ann.extra, 2, size + "height");
    write_leaf(out, 2, "depth", std::to_string(ann.size.depth));
    write_extras(out, ann.extra, 2, size + "depth");
    indent(out, 1);
    out += "</size>\n";
  }
  write_extras(out, ann.extra, 1, "size");
  for (std::size_t i = 0; i < ann.objects.size(); ++i) {
    write_object(out, ann.objects[i]);
    write_extras(out, ann.extra, 1, "object", static_cast<int>(i));
  }
  // Extras anchored to something no longer there (an object removed since, an unknown anchor, or
  // <size> extras when the size is gone) go at the end rather than being lost.
  for (const ExtraElement& x : ann.extra) {
    bool placed = false;
    if (x.after == "object") {
      placed = x.object_position >= 0 && x.object_position < static_cast<int>(ann.objects.size());
    } else if (x.object_position == -1) {
      placed = x.after == "" || x.after == "folder" || x.after == "filename" || x.after == "size" ||
               (ann.has_size && (x.after == "size/" || x.after == "size/width" ||
                                 x.after == "size/height" || x.after == "size/depth"));
    }
    if (!placed) write_element(out, x.element, 1);
  }
  out += "</annotation>\n";
  return out;
}

void write_annotation(const std::filesystem::path& path, const Annotation& annotation,
                      bool durable) {
  write_file_atomic(path, format_annotation(annotation), durable);
}

}  // namespace vmrd

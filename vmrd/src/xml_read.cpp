// Reading VMRD annotation XML: the Reader over pugixml's tree, the known elements, the
// encodings vmrd refuses, and parse (format in xml_write.cpp, kept nodes' order in xml_kept.cpp).
#include "vmrd/xml_io.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "text.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "xml_common.hpp"

namespace vmrd {

using namespace xml_detail;

namespace {

// The value of a known element such as <name> or <xmin>: all its character data (text and CDATA,
// in order; comments and other nodes in it are not part of it). The text before its first child
// node is the element's own value (pugixml's parse_embed_pcdata, see kParseOptions).
std::string value_of(const pugi::xml_node& node) {
  pugi::xml_node child = node.first_child();
  if (!child) return node.value();
  std::string v = node.value();
  for (; child; child = child.next_sibling()) {
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) v += child.value();
  }
  return v;
}

// The same without a copy in the common case (nothing but text in the element); `buffer` holds
// the value otherwise.
std::string_view value_of(const pugi::xml_node& node, std::string& buffer) {
  if (!node.first_child()) return node.value();
  buffer = value_of(node);
  return buffer;
}

// One past the '>' that ends the element whose '<' is at `start`, in text pugixml has read as
// well-formed; npos if it cannot be found. Comments, CDATA sections, processing instructions and
// quoted attribute values may hold '<' and '>'.
std::size_t element_end(std::string_view text, std::size_t start) {
  int depth = 0;
  std::size_t i = start;
  while (i < text.size() && text[i] == '<') {
    std::string_view rest = text.substr(i);
    std::size_t next = std::string_view::npos;
    if (rest.substr(0, 4) == "<!--") {
      next = text.find("-->", i + 4);
      if (next != std::string_view::npos) next += 3;
    } else if (rest.substr(0, 9) == "<![CDATA[") {
      next = text.find("]]>", i + 9);
      if (next != std::string_view::npos) next += 3;
    } else if (rest.substr(0, 2) == "<?") {
      next = text.find("?>", i + 2);
      if (next != std::string_view::npos) next += 2;
    } else if (rest.substr(0, 2) == "</") {
      next = text.find('>', i + 2);
      if (next == std::string_view::npos) return next;
      ++next;
      if (--depth == 0) return next;
    } else {
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < text.size(); ++j) {
        const char c = text[j];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      if (j == text.size()) return std::string_view::npos;
      next = j + 1;
      if (text[j - 1] != '/') ++depth;
      if (depth == 0) return next;
    }
    if (next == std::string_view::npos) return next;
    i = text.find('<', next);
  }
  return std::string_view::npos;
}

// Everything the parser needs to turn a node into `path:line:col`, and what to do with a
// problem: throw it (strict reading) or record it and go on (detailed reading).
class Reader {
 public:
  Reader(std::string_view text, const std::string& path, AnnotationDetails* details)
      : text_(text), path_(path), details_(details) {
    if (details_) {
      // Line starts, for positions in O(log n) each.
      line_starts_.push_back(0);
      for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') line_starts_.push_back(i + 1);
      }
    }
  }

  bool collecting() const { return details_ != nullptr; }
  void set_object(int position) { object_ = position; }

  // The position of the '<' of an element (offset_debug() is that of its name).
  TextPosition position(const pugi::xml_node& node) const {
    std::ptrdiff_t offset = node.offset_debug() + base_;
    if (offset > 0) --offset;
    return position_at(offset < 0 ? 0 : static_cast<std::size_t>(offset));
  }

  // The position of the '<' that starts any node (offset_debug() points past it, by how much
  // depends on the kind of node).
  TextPosition start_of(const pugi::xml_node& node) const {
    std::ptrdiff_t offset = node.offset_debug() + base_;
    switch (node.type()) {
      case pugi::node_element:
        offset -= 1;  // "<"
        break;
      case pugi::node_pi:
      case pugi::node_declaration:
        offset -= 2;  // "<?"
        break;
      case pugi::node_comment:
        offset -= 4;  // "<!--"
        break;
      case pugi::node_cdata:
        offset -= 9;  // "<![CDATA["
        break;
      case pugi::node_doctype: {  // "<!DOCTYPE" and white space
        const std::size_t at = text_.rfind("<!DOCTYPE", offset < 0 ? 0 : offset);
        offset = at == std::string_view::npos ? offset : static_cast<std::ptrdiff_t>(at);
        break;
      }
      default:
        break;
    }
    return position_at(offset < 0 ? 0 : static_cast<std::size_t>(offset));
  }

  TextPosition position_at(std::size_t offset) const {
    if (!details_) return position_of(text_, offset);
    offset = std::min(offset, text_.size());
    auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());
    return {static_cast<int>(line), static_cast<int>(offset - line_starts_[line - 1]) + 1};
  }

  ElementPosition element_position(const pugi::xml_node& node) const {
    if (!details_) return {};
    TextPosition p = position(node);
    return {p.line, p.column};
  }

  void problem(const pugi::xml_node& node, ProblemKind kind, const std::string& what) const {
    report(position(node), kind, what);
  }

  void report(TextPosition pos, ProblemKind kind, const std::string& what) const {
    if (!details_) throw ParseError(path_, pos.line, pos.column, what);
    details_->problems.push_back({kind, pos.line, pos.column, object_, what});
    if (object_ >= 0) details_->objects[static_cast<std::size_t>(object_)].complete = false;
  }

  // A required child; a null node (after recording the problem) when it is missing.
  void require(const pugi::xml_node& parent, bool seen, const char* name) const {
    if (!seen) {
      problem(parent, ProblemKind::missing_element,
              "<" + std::string(parent.name()) + "> has no <" + name + ">");
    }
  }

  // A finite number; NaN (after recording the problem) when it is not one.
  double number(const pugi::xml_node& node) const {
    double v = 0;
    std::string buffer;
    const std::string_view s = value_of(node, buffer);
    if (!detail::parse_double(s, v)) {
      problem(node, ProblemKind::bad_number,
              "<" + std::string(node.name()) + "> is not a finite number: '" +
                  std::string(detail::trim(s)) + "'");
      return std::numeric_limits<double>::quiet_NaN();
    }
    return v;
  }

  // An integer; 0 (after recording the problem) when it is not one.
  int integer(const pugi::xml_node& node, bool& ok) const {
    int v = 0;
    std::string buffer;
    const std::string_view s = value_of(node, buffer);
    ok = detail::parse_int(s, v);
    if (!ok) {
      const std::string_view text = detail::trim(s);
      // Digits that do not fit: say so rather than "not an integer".
      const std::string_view digits = text.substr(!text.empty() && text[0] == '-' ? 1 : 0);
      const bool too_large =
          !digits.empty() && digits.find_first_not_of("0123456789") == std::string_view::npos;
      problem(node, ProblemKind::bad_number,
              "<" + std::string(node.name()) +
                  (too_large ? "> is out of range: '" : "> is not an integer: '") +
                  std::string(text) +
                  (too_large ? "' (32-bit integers: -2147483648 to 2147483647)" : "'"));
    }
    return v;
  }

  int integer(const pugi::xml_node& node) const {
    bool ok = true;
    return integer(node, ok);
  }

  // The <num> list of <father> or <children>; entries that are not integers are left out (and
  // `ok` is then false, as it is for anything else than <num> in the list). A comment or
  // processing instruction is kept in `extra` as "father/K" (after the K-th <num>), and what is
  // inside a <num> besides its number as "father/K/".
  std::vector<int> num_list(const pugi::xml_node& list, std::vector<ExtraElement>& extra,
                            bool& ok) const {
    std::vector<int> out;
    ok = true;
    bool text_reported = false;
    if (!detail::trim(list.value()).empty()) {  // text before the first child node
      problem(list, ProblemKind::unexpected_element,
              "<" + std::string(list.name()) + "> holds text; expected <num> elements");
      text_reported = true;
      ok = false;
    }
    std::string prefix;  // "father/", made when first needed
    auto anchor = [&](std::size_t k) {
      if (prefix.empty()) prefix = std::string(list.name()) + "/";
      return prefix + std::to_string(k);
    };
    for (pugi::xml_node child = list.first_child(); child; child = child.next_sibling()) {
      if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
        if (!text_reported && !detail::trim(child.value()).empty()) {
          problem(list, ProblemKind::unexpected_element,
                  "<" + std::string(list.name()) + "> holds text; expected <num> elements");
          text_reported = true;
          ok = false;
        }
        continue;
      }
      if (child.type() == pugi::node_comment || child.type() == pugi::node_pi) {
        extra.push_back({anchor(out.size()), -1, to_node(child)});
        continue;
      }
      if (child.type() != pugi::node_element) continue;
      if (std::strcmp(child.name(), "num") != 0) {
        problem(child, ProblemKind::unexpected_element,
                "unexpected <" + std::string(child.name()) + "> in <" + list.name() +
                    ">; expected <num>");
        ok = false;
        continue;
      }
      bool read = true;
      int v = integer(child, read);
      if (!read) {
        ok = false;
        continue;
      }
      out.push_back(v);
      if (child.first_child()) keep_inside(child, extra, anchor(out.size()));
    }
    return out;
  }

  // Unknown elements deeper than this are refused: the model, its comparison and the writer
  // recurse once per level, and a file nested a few ten thousand deep would overflow the stack.
  static constexpr int kMaxUnknownDepth = 100;

  // Any node as the model keeps it. An element is kept as it is, white space included (see
  // XmlElement): the character data before its first child node is its `text`. The file was read
  // without white space between nodes, so an element that holds other nodes is read again from
  // its own bytes with all of it (`verbatim`: what is being read already has it).
  XmlElement to_node(const pugi::xml_node& node, int depth = 0, bool verbatim = false) const {
    if (!verbatim && node.type() == pugi::node_element && node.first_child()) {
      const std::ptrdiff_t start = node.offset_debug() - 1;  // its '<'
      const std::size_t end =
          start < 0 ? std::string_view::npos : element_end(text_, static_cast<std::size_t>(start));
      pugi::xml_document again;
      if (end != std::string_view::npos &&
          again.load_buffer(text_.data() + start, end - static_cast<std::size_t>(start),
                            kVerbatimOptions, pugi::encoding_utf8) &&
          again.first_child() == again.document_element() &&
          !again.document_element().next_sibling() &&
          std::strcmp(again.document_element().name(), node.name()) == 0) {
        struct Restore {
          std::ptrdiff_t& base;
          ~Restore() { base = 0; }
        } restore{base_};
        base_ = start;
        return to_node(again.document_element(), depth, true);
      }
    }
    XmlElement e;
    switch (node.type()) {
      case pugi::node_pcdata:
        e.kind = XmlKind::text;
        e.text = node.value();
        return e;
      case pugi::node_cdata:
        e.kind = XmlKind::cdata;
        e.text = node.value();
        return e;
      case pugi::node_comment:
        e.kind = XmlKind::comment;
        e.text = node.value();
        return e;
      case pugi::node_pi:
        e.kind = XmlKind::pi;
        e.name = node.name();
        e.text = node.value();
        return e;
      case pugi::node_doctype:
        e.kind = XmlKind::doctype;
        e.text = node.value();
        return e;
      case pugi::node_declaration:
        e.kind = XmlKind::declaration;
        for (pugi::xml_attribute a : node.attributes()) {
          e.attributes.emplace_back(a.name(), a.value());
        }
        return e;
      default:
        break;
    }
    e.name = node.name();
    for (pugi::xml_attribute a : node.attributes()) e.attributes.emplace_back(a.name(), a.value());
    e.text = node.value();  // the text before the first child node (parse_embed_pcdata)
    for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
      if (child.type() == pugi::node_element && depth + 1 >= kMaxUnknownDepth) {
        problem(child, ProblemKind::malformed,
                "elements nested more than " + std::to_string(kMaxUnknownDepth) + " deep");
        continue;
      }
      e.children.push_back(to_node(child, depth + 1, verbatim));
    }
    return e;
  }

  // What a known element that holds a value has besides its character data (a comment, an
  // element), kept in `extra` as `anchor` + "/": written inside it, after the value.
  void keep_inside(const pugi::xml_node& node, std::vector<ExtraElement>& extra,
                   std::string_view anchor) const {
    for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
      if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) continue;
      std::string after(anchor);
      after += '/';
      extra.push_back({std::move(after), -1, to_node(child)});
    }
  }

  // The text at the start of <annotation>, <object>, <size> or <bndbox> (before its first child
  // node, which pugixml keeps as the element's value): kept as keep_other keeps text.
  void keep_leading(const pugi::xml_node& node, std::vector<ExtraElement>& extra) const {
    if (only_xml_space(node.value())) return;
    const std::string_view text = detail::trim_xml(node.value());
    if (text.empty()) return;
    XmlElement e;
    e.kind = XmlKind::text;
    e.text = text;
    extra.push_back({std::string(), -1, std::move(e)});
  }

  // A node other than an element directly inside <annotation>, <object>, <size> or <bndbox>:
  // comments, processing instructions and CDATA are kept as they are, text without the white
  // space around it (layout, which the writer makes anew); white space alone is layout.
  void keep_other(const pugi::xml_node& node, std::vector<ExtraElement>& extra,
                  std::string_view after, int object_position = -1) const {
    const pugi::xml_node_type type = node.type();
    if (type == pugi::node_pcdata) {
      const char* value = node.value();
      if (only_xml_space(value)) return;  // layout: the common case, made quick
      XmlElement e;
      e.kind = XmlKind::text;
      e.text = detail::trim_xml(value);
      extra.push_back({std::string(after), object_position, std::move(e)});
    } else if (type == pugi::node_cdata || type == pugi::node_comment || type == pugi::node_pi) {
      extra.push_back({std::string(after), object_position, to_node(node)});
    }
  }

 private:
  std::string_view text_;
  const std::string& path_;
  AnnotationDetails* details_;
  std::vector<std::size_t> line_starts_;
  int object_ = -1;
  // Where the document being read starts in text_: not 0 while an unknown element is read again
  // from its own bytes (to_node).
  mutable std::ptrdiff_t base_ = 0;
};

// An element's name, compared with the known names. GCC stops inlining std::string_view's
// operator== in a unit of this size, and the known-element loops would then pay a call and a
// memcmp per comparison; these are always inlined.
struct TagName {
  std::string_view name;
  [[gnu::always_inline]] bool operator==(std::string_view other) const {
    return name.size() == other.size() && std::memcmp(name.data(), other.data(), name.size()) == 0;
  }
  [[gnu::always_inline]] bool operator!=(std::string_view other) const { return !(*this == other); }
  operator std::string_view() const { return name; }
};

bool is(const pugi::xml_node& node, const char* name) {
  return std::strcmp(node.name(), name) == 0;
}

// A second occurrence of a known element is a problem: which one to believe would be a guess.
// Returns false for the second one (which is then ignored when collecting).
bool once(const Reader& reader, const pugi::xml_node& node, bool& seen) {
  if (seen) {
    reader.problem(
        node, ProblemKind::duplicate_element,
        "<" + std::string(node.name()) + "> given twice in <" + node.parent().name() + ">");
    return false;
  }
  seen = true;
  return true;
}

Box read_box(const Reader& reader, const pugi::xml_node& node, std::vector<ExtraElement>& extra) {
  Box box;
  bool seen[4] = {false, false, false, false};
  double* fields[4] = {&box.xmin, &box.ymin, &box.xmax, &box.ymax};
  static constexpr const char* names[4] = {"xmin", "ymin", "xmax", "ymax"};
  std::string_view after;
  reader.keep_leading(node, extra);
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) {
      reader.keep_other(child, extra, after);
      continue;
    }
    const TagName tag{child.name()};
    int k = 0;
    while (k < 4 && tag != names[k]) ++k;
    if (k == 4) {
      extra.push_back({std::string(after), -1, reader.to_node(child)});
      continue;
    }
    if (!once(reader, child, seen[k])) continue;
    *fields[k] = reader.number(child);
    after = names[k];
    reader.keep_inside(child, extra, after);
  }
  for (int k = 0; k < 4; ++k) {
    reader.require(node, seen[k], names[k]);
    if (!seen[k]) *fields[k] = std::numeric_limits<double>::quiet_NaN();
  }
  return box;
}

// `ok`: whether <width> and <height> are both there and integers.
ImageSize read_size(const Reader& reader, const pugi::xml_node& node,
                    std::vector<ExtraElement>& extra, bool& ok) {
  ImageSize size;
  bool seen[3] = {false, false, false};
  bool read[3] = {false, false, false};
  int* fields[3] = {&size.width, &size.height, &size.depth};
  static constexpr const char* names[3] = {"width", "height", "depth"};
  std::string_view after;
  reader.keep_leading(node, extra);
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) {
      reader.keep_other(child, extra, after);
      continue;
    }
    const TagName tag{child.name()};
    int k = 0;
    while (k < 3 && tag != names[k]) ++k;
    if (k == 3) {
      extra.push_back({std::string(after), -1, reader.to_node(child)});
      continue;
    }
    if (!once(reader, child, seen[k])) continue;
    *fields[k] = reader.integer(child, read[k]);
    after = names[k];
    reader.keep_inside(child, extra, after);
  }
  for (int k = 0; k < 2; ++k) reader.require(node, seen[k], names[k]);  // <depth> is optional
  ok = read[0] && read[1];
  return size;
}

Object read_object(const Reader& reader, const pugi::xml_node& node,
                   std::vector<ExtraElement>& box_extra, ObjectPositions* where) {
  Object obj;
  bool seen_name = false, seen_pose = false, seen_truncated = false, seen_difficult = false,
       seen_box = false, seen_index = false, seen_father = false, seen_children = false;
  std::string_view after;
  reader.keep_leading(node, obj.extra);
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) {
      reader.keep_other(child, obj.extra, after);
      continue;
    }
    const TagName tag{child.name()};
    if (tag == "name") {
      if (!once(reader, child, seen_name)) continue;
      obj.name = value_of(child);
      if (where) where->name = reader.element_position(child);
    } else if (tag == "pose") {
      if (!once(reader, child, seen_pose)) continue;
      obj.pose = value_of(child);
    } else if (tag == "truncated") {
      if (!once(reader, child, seen_truncated)) continue;
      obj.truncated = reader.integer(child);
    } else if (tag == "difficult") {
      if (!once(reader, child, seen_difficult)) continue;
      obj.difficult = reader.integer(child) != 0;
    } else if (tag == "bndbox") {
      if (!once(reader, child, seen_box)) continue;
      obj.box = read_box(reader, child, box_extra);
      if (where) where->bndbox = reader.element_position(child);
    } else if (tag == "index") {
      if (!once(reader, child, seen_index)) continue;
      bool ok = true;
      obj.index = reader.integer(child, ok);
      if (where) where->index = reader.element_position(child);
      if (where) where->index_read = ok;
    } else if (tag == "father") {
      if (!once(reader, child, seen_father)) continue;
      bool ok = true;
      obj.parents = reader.num_list(child, obj.extra, ok);
      if (where) where->father = reader.element_position(child);
      if (where) where->father_read = ok;
    } else if (tag == "children") {
      if (!once(reader, child, seen_children)) continue;
      bool ok = true;
      obj.children = reader.num_list(child, obj.extra, ok);
      if (where) where->children = reader.element_position(child);
      if (where) where->children_read = ok;
    } else {
      obj.extra.push_back({std::string(after), -1, reader.to_node(child)});
      continue;
    }
    after = tag;
    if (child.first_child() && tag != "bndbox" && tag != "father" && tag != "children") {
      reader.keep_inside(child, obj.extra, after);
    }
  }
  reader.require(node, seen_name, "name");
  reader.require(node, seen_box, "bndbox");
  if (!seen_box) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    obj.box = {nan, nan, nan, nan};
  }
  reader.require(node, seen_index, "index");
  reader.require(node, seen_father, "father");
  reader.require(node, seen_children, "children");
  return obj;
}

// ---- encodings ----

// vmrd reads UTF-8 only (pugixml would convert other encodings, and its offsets, hence every
// line:column, would then be those of the converted text). What the file is instead, from its
// first bytes (XML 1.0, appendix F), or nothing when it looks like UTF-8.
std::optional<std::string> other_encoding(std::string_view text) {
  auto byte = [&](std::size_t i) {
    return i < text.size() ? static_cast<unsigned char>(text[i]) : 0x100u;
  };
  auto with_bom = [](const char* what, const char* bom, const char* iconv) {
    return std::string(what) + " (byte-order mark " + bom +
           "): vmrd reads UTF-8; convert it, e.g. " + "iconv -f " + iconv + " -t UTF-8";
  };
  auto without_bom = [](const char* what, const char* iconv) {
    return std::string(what) + " (no byte-order mark): vmrd reads UTF-8; convert it, e.g. " +
           "iconv -f " + iconv + " -t UTF-8";
  };
  const unsigned b0 = byte(0), b1 = byte(1), b2 = byte(2), b3 = byte(3);
  if (b0 == 0x00 && b1 == 0x00 && b2 == 0xFE && b3 == 0xFF) {
    return with_bom("UTF-32 big-endian", "00 00 FE FF", "UTF-32");
  }
  if (b0 == 0xFF && b1 == 0xFE && b2 == 0x00 && b3 == 0x00) {
    return with_bom("UTF-32 little-endian", "FF FE 00 00", "UTF-32");
  }
  if (b0 == 0xFE && b1 == 0xFF) return with_bom("UTF-16 big-endian", "FE FF", "UTF-16");
  if (b0 == 0xFF && b1 == 0xFE) return with_bom("UTF-16 little-endian", "FF FE", "UTF-16");
  if (text.size() < 4) return std::nullopt;
  // Without a byte-order mark: where the zero bytes of the first (ASCII) characters fall.
  if (b0 == 0 && b1 == 0 && b2 == 0 && b3 != 0) return without_bom("UTF-32 big-endian", "UTF-32BE");
  if (b0 != 0 && b1 == 0 && b2 == 0 && b3 == 0) {
    return without_bom("UTF-32 little-endian", "UTF-32LE");
  }
  if (b0 == 0 && b1 != 0 && b2 == 0 && b3 != 0) return without_bom("UTF-16 big-endian", "UTF-16BE");
  if (b0 != 0 && b1 == 0 && b2 != 0 && b3 == 0) {
    return without_bom("UTF-16 little-endian", "UTF-16LE");
  }
  return std::nullopt;
}

// A node outside the root element: refused where XML does not allow it (text, CDATA, a second
// root, a DOCTYPE or declaration after the root, a declared encoding other than UTF-8); false
// when refused.
bool check_outside_node(Reader& reader, const pugi::xml_node& node, const pugi::xml_node& root,
                        bool after_root) {
  // pugixml reads these; XML does not allow them, and the model has no place for them.
  if (node.type() == pugi::node_pcdata || node.type() == pugi::node_cdata) {
    TextPosition at = reader.start_of(node);
    if (node.type() == pugi::node_pcdata) {  // where the text itself starts
      const std::string_view text = node.value();
      const std::size_t lead = text.find_first_not_of(" \t\n\r");
      at = reader.position_at(static_cast<std::size_t>(node.offset_debug()) +
                              (lead == std::string_view::npos ? 0 : lead));
    }
    reader.report(at, ProblemKind::malformed,
                  std::string("XML is not well formed: ") +
                      (node.type() == pugi::node_cdata ? "a CDATA section" : "text") +
                      " outside the root element");
    return false;
  }
  if (node.type() == pugi::node_element) {
    reader.problem(node, ProblemKind::malformed,
                   "XML is not well formed: a second root element <" + std::string(node.name()) +
                       "> after <" + root.name() + ">");
    return false;
  }
  if (after_root && (node.type() == pugi::node_doctype || node.type() == pugi::node_declaration)) {
    reader.report(reader.start_of(node), ProblemKind::malformed,
                  std::string("XML is not well formed: ") +
                      (node.type() == pugi::node_doctype ? "a DOCTYPE" : "an XML declaration") +
                      " after the root element");
    return false;
  }
  if (node.type() == pugi::node_declaration) {
    const std::string_view encoding = node.attribute("encoding").value();
    if (!encoding.empty() && !iequals(encoding, "UTF-8") && !iequals(encoding, "US-ASCII") &&
        !iequals(encoding, "ASCII")) {
      reader.report(reader.start_of(node), ProblemKind::malformed,
                    "the XML declaration says encoding=\"" + std::string(encoding) +
                        "\": vmrd reads UTF-8; convert the file, e.g. iconv -f " +
                        std::string(encoding) +
                        " -t UTF-8, and write encoding=\"UTF-8\" in its declaration");
      return false;
    }
  }
  return true;
}

// The nodes before and after the root element, into the annotation's prolog and epilog; false
// when one is refused.
bool read_outside_nodes(Reader& reader, const pugi::xml_document& doc, const pugi::xml_node& root,
                        Annotation& ann) {
  bool after_root = false;
  for (pugi::xml_node node = doc.first_child(); node; node = node.next_sibling()) {
    if (node == root) {
      after_root = true;
      continue;
    }
    if (!check_outside_node(reader, node, root, after_root)) return false;
    (node.offset_debug() < root.offset_debug() ? ann.prolog : ann.epilog)
        .push_back(reader.to_node(node));
  }
  return true;
}

// An <object> child of the root (number `objects_seen`, 0-based), with its kept nodes.
Object read_root_object(Reader& reader, const pugi::xml_node& child, int objects_seen,
                        AnnotationDetails* details) {
  std::vector<ExtraElement> box_extra;
  ObjectPositions* where = nullptr;
  if (details) {
    details->objects.emplace_back();
    where = &details->objects.back();
    where->object = reader.element_position(child);
    reader.set_object(objects_seen);
  }
  Object obj = read_object(reader, child, box_extra, where);
  reader.set_object(-1);
  for (ExtraElement& x : box_extra) {
    x.after.insert(0, kBoxPrefix);
    obj.extra.push_back(std::move(x));
  }
  // In the order the writer writes them, so that a file whose known elements are in another
  // order reads the same before and after a rewrite.
  sort_in_write_order(obj.extra, true);
  return obj;
}

// The <size> child of the root, with the nodes kept inside it.
void read_root_size(Reader& reader, const pugi::xml_node& child, Annotation& ann,
                    AnnotationDetails* details) {
  std::vector<ExtraElement> size_extra;
  bool ok = true;
  ann.size = read_size(reader, child, size_extra, ok);
  if (details) details->size = reader.element_position(child);
  if (details) details->size_read = ok;
  for (ExtraElement& x : size_extra) {
    x.after.insert(0, kSizePrefix);
    ann.extra.push_back(std::move(x));
  }
}

// The attributes and children of <annotation>: its known elements, objects and kept nodes.
void read_root(Reader& reader, const pugi::xml_node& root, Annotation& ann,
               AnnotationDetails* details) {
  ann.has_folder = ann.has_filename = ann.has_size = false;
  ann.folder.clear();
  for (pugi::xml_attribute a : root.attributes()) ann.attributes.emplace_back(a.name(), a.value());
  std::string_view after;
  int objects_seen = 0;
  reader.keep_leading(root, ann.extra);
  for (pugi::xml_node child = root.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) {
      reader.keep_other(child, ann.extra, after, after == "object" ? objects_seen - 1 : -1);
      continue;
    }
    const TagName tag{child.name()};
    if (tag == "object") {
      ann.objects.push_back(read_root_object(reader, child, objects_seen, details));
      after = "object";
      ++objects_seen;
      continue;
    }
    if (tag == "folder") {
      if (!once(reader, child, ann.has_folder)) continue;
      ann.folder = value_of(child);
    } else if (tag == "filename") {
      if (!once(reader, child, ann.has_filename)) continue;
      ann.filename = value_of(child);
      if (details) details->filename = reader.element_position(child);
    } else if (tag == "size") {
      if (!once(reader, child, ann.has_size)) continue;
      read_root_size(reader, child, ann, details);
    } else {
      ann.extra.push_back(
          {std::string(after), after == "object" ? objects_seen - 1 : -1, reader.to_node(child)});
      continue;
    }
    after = tag;
    if (tag != "size") reader.keep_inside(child, ann.extra, after);
  }
}

// pugixml parses a copy of `xml`: the bytes stay as they were, for the positions of problems and
// for reading unknown elements again (Reader::to_node).
Annotation parse(std::string_view xml, const std::string& path, AnnotationDetails* details) {
  if (std::optional<std::string> encoding = other_encoding(xml)) {
    Reader reader(xml, path, details);
    reader.report({1, 1}, ProblemKind::malformed, "the file is " + *encoding);
    return {};
  }
  // A UTF-8 byte-order mark is not part of the text: positions count from after it (an editor
  // shows the first character in column 1), and the annotation remembers it for the writer.
  const bool bom = xml.substr(0, 3) == kByteOrderMark;
  if (bom) xml.remove_prefix(kByteOrderMark.size());
  Reader reader(xml, path, details);
  pugi::xml_document doc;
  pugi::xml_parse_result result =
      doc.load_buffer(xml.data(), xml.size(), kParseOptions, pugi::encoding_utf8);
  if (!result) {
    reader.report(
        reader.position_at(static_cast<std::size_t>(result.offset < 0 ? 0 : result.offset)),
        ProblemKind::malformed, std::string("XML is not well formed: ") + result.description());
    return {};
  }
  pugi::xml_node root = doc.document_element();
  if (!root) {
    reader.report({1, 1}, ProblemKind::malformed,
                  "XML is not well formed: No document element found");
    return {};
  }
  Annotation ann;
  ann.byte_order_mark = bom;
  if (!read_outside_nodes(reader, doc, root, ann)) return {};
  if (!is(root, "annotation")) {
    reader.problem(root, ProblemKind::malformed,
                   "root element is <" + std::string(root.name()) + ">, expected <annotation>");
    return {};
  }
  read_root(reader, root, ann, details);
  sort_in_write_order(ann.extra, false);
  return ann;
}

}  // namespace

XmlElement xml_detail::node_of(std::string_view text, const pugi::xml_node& node) {
  const std::string no_path;
  Reader reader(text, no_path, nullptr);
  return reader.to_node(node);
}

Annotation parse_annotation(std::string_view xml, const std::string& path) {
  return parse(xml, path, nullptr);
}

Annotation parse_annotation_detailed(std::string_view xml, const std::string& path,
                                     AnnotationDetails& details) {
  details = {};
  return parse(xml, path, &details);
}

Annotation read_annotation(const std::filesystem::path& path) {
  return parse(read_file(path), path.string(), nullptr);
}
}  // namespace vmrd

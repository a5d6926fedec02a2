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

namespace vmrd {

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

// Whether text is XML white space only, without measuring it first.
bool only_xml_space(const char* s) {
  while (detail::is_xml_space(*s)) ++s;
  return *s == '\0';
}

bool only_xml_space(std::string_view s) {
  return std::all_of(s.begin(), s.end(), detail::is_xml_space);
}

// Comments, processing instructions, the declaration and the DOCTYPE are nodes of the model. The
// text before an element's first child node is stored as the element's value rather than as a
// node of its own (parse_embed_pcdata): the model's XmlElement::text.
constexpr unsigned kNodeOptions = pugi::parse_default | pugi::parse_embed_pcdata |
                                  pugi::parse_comments | pugi::parse_pi | pugi::parse_declaration |
                                  pugi::parse_doctype;
// A file is read without nodes for white space between elements: among known elements it is
// layout, and a node each would cost a third more time. Text of white space only that is all an
// element holds is kept (`<x> </x>`). As a fragment, so that pugixml keeps the text it would
// otherwise drop without a word outside the root element (which the reader then refuses).
constexpr unsigned kParseOptions =
    kNodeOptions | pugi::parse_ws_pcdata_single | pugi::parse_fragment;
// Inside an unknown element white space is content: one that holds other nodes is read again
// from its own bytes with every white space kept (Reader::to_node).
constexpr unsigned kVerbatimOptions = kNodeOptions | pugi::parse_ws_pcdata;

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

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return (x >= 'A' && x <= 'Z' ? x + 32 : x) == (y >= 'A' && y <= 'Z' ? y + 32 : y);
         });
}

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

// The anchors of the nodes kept inside <bndbox> (in Object::extra) and <size> (in
// Annotation::extra) start with these.
constexpr std::string_view kBoxPrefix = "bndbox/";
constexpr std::string_view kSizePrefix = "size/";

// Where the writer puts a node of this anchor among the others of its parent: (rank of the anchor,
// then the object position or, in <father>/<children>, the <num> position). Anchors the writer
// does not know come last, as it writes them.
std::pair<int, int> write_order(const ExtraElement& x, bool in_object) {
  static constexpr std::string_view object_order[] = {"",
                                                      "name/",
                                                      "name",
                                                      "pose/",
                                                      "pose",
                                                      "truncated/",
                                                      "truncated",
                                                      "difficult/",
                                                      "difficult",
                                                      "bndbox/",
                                                      "bndbox/xmin/",
                                                      "bndbox/xmin",
                                                      "bndbox/ymin/",
                                                      "bndbox/ymin",
                                                      "bndbox/xmax/",
                                                      "bndbox/xmax",
                                                      "bndbox/ymax/",
                                                      "bndbox/ymax",
                                                      "bndbox",
                                                      "index/",
                                                      "index",
                                                      "father/",
                                                      "father",
                                                      "children/",
                                                      "children"};
  static constexpr std::string_view annotation_order[] = {"",
                                                          "folder/",
                                                          "folder",
                                                          "filename/",
                                                          "filename",
                                                          "size/",
                                                          "size/width/",
                                                          "size/width",
                                                          "size/height/",
                                                          "size/height",
                                                          "size/depth/",
                                                          "size/depth",
                                                          "size",
                                                          "object"};
  const std::string_view after = x.after;
  if (in_object) {
    for (std::string_view list : {std::string_view("father/"), std::string_view("children/")}) {
      if (after.substr(0, list.size()) != list) continue;
      // "father/K/" (inside the K-th <num>) comes just before "father/K" (after it); an anchor
      // with no K, at the end of the list, as the writer puts it.
      const int rank = list == "father/" ? 21 : 23;
      int k = 0;
      std::size_t i = list.size();
      for (; i < after.size() && after[i] >= '0' && after[i] <= '9' && k < 1000000; ++i) {
        k = k * 10 + (after[i] - '0');
      }
      const bool inside = i + 1 == after.size() && after[i] == '/';
      if (i == list.size() || (i != after.size() && !inside)) {
        return {rank, std::numeric_limits<int>::max()};
      }
      return {rank, 2 * k - (inside ? 1 : 0)};
    }
    for (std::size_t i = 0; i < std::size(object_order); ++i) {
      if (after == object_order[i]) return {static_cast<int>(i), 0};
    }
    return {1000, 0};
  }
  for (std::size_t i = 0; i < std::size(annotation_order); ++i) {
    if (after == annotation_order[i]) return {static_cast<int>(i), x.object_position};
  }
  return {1000, 0};
}

void sort_in_write_order(std::vector<ExtraElement>& extra, bool in_object) {
  if (extra.size() < 2) return;
  std::stable_sort(extra.begin(), extra.end(), [&](const ExtraElement& a, const ExtraElement& b) {
    return write_order(a, in_object) < write_order(b, in_object);
  });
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
  bool after_root = false;
  for (pugi::xml_node node = doc.first_child(); node; node = node.next_sibling()) {
    if (node == root) {
      after_root = true;
      continue;
    }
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
      return {};
    }
    if (node.type() == pugi::node_element) {
      reader.problem(node, ProblemKind::malformed,
                     "XML is not well formed: a second root element <" + std::string(node.name()) +
                         "> after <" + root.name() + ">");
      return {};
    }
    if (after_root &&
        (node.type() == pugi::node_doctype || node.type() == pugi::node_declaration)) {
      reader.report(reader.start_of(node), ProblemKind::malformed,
                    std::string("XML is not well formed: ") +
                        (node.type() == pugi::node_doctype ? "a DOCTYPE" : "an XML declaration") +
                        " after the root element");
      return {};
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
        return {};
      }
    }
    (node.offset_debug() < root.offset_debug() ? ann.prolog : ann.epilog)
        .push_back(reader.to_node(node));
  }
  if (!is(root, "annotation")) {
    reader.problem(root, ProblemKind::malformed,
                   "root element is <" + std::string(root.name()) + ">, expected <annotation>");
    return {};
  }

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
      ann.objects.push_back(std::move(obj));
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
      std::vector<ExtraElement> size_extra;
      bool ok = true;
      ann.size = read_size(reader, child, size_extra, ok);
      if (details) details->size = reader.element_position(child);
      if (details) details->size_read = ok;
      for (ExtraElement& x : size_extra) {
        x.after.insert(0, kSizePrefix);
        ann.extra.push_back(std::move(x));
      }
    } else {
      ann.extra.push_back(
          {std::string(after), after == "object" ? objects_seen - 1 : -1, reader.to_node(child)});
      continue;
    }
    after = tag;
    if (tag != "size") reader.keep_inside(child, ann.extra, after);
  }
  sort_in_write_order(ann.extra, false);
  return ann;
}

// ---- writing ----

[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("cannot write the annotation as XML: " + what);
}

void append_escaped(std::string& out, std::string_view s, bool attribute) {
  for (char c : s) {
    switch (c) {
      case '\r':  // a raw CR would be read back as LF
        out += "&#13;";
        break;
      case '\t':  // raw white space in an attribute value is read back as a space
      case '\n':
        if (attribute) {
          out += c == '\t' ? "&#9;" : "&#10;";
        } else {
          out += c;
        }
        break;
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

void append_attributes(std::string& out,
                       const std::vector<std::pair<std::string, std::string>>& attributes) {
  for (const auto& [name, value] : attributes) {
    out += ' ';
    out += name;
    out += "=\"";
    append_escaped(out, value, true);
    out += '"';
  }
}

void indent(std::string& out, int depth) {
  out.append(static_cast<std::size_t>(depth), '\t');
}

bool is_name_start(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || c >= 0x80;
}

bool is_name_char(unsigned char c) {
  return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

// The content of a comment, CDATA section or processing instruction is written as it is: there is
// no escape inside them, so what would end the node early, or read back otherwise, is refused.
// (A comment holding "--" or ending in "-" is not well-formed XML 1.0; pugixml, and so vmrd,
// reads it back exactly, and a file that holds one keeps it: see docs/format.md.)
void check_raw(std::string_view text, std::string_view end, const char* what) {
  if (text.find(end) != std::string_view::npos) {
    refuse(std::string(what) + " cannot hold \"" + std::string(end) + "\"");
  }
  if (text.find('\r') != std::string_view::npos) {
    refuse(std::string(what) + " cannot hold a carriage return (it reads back as a line feed)");
  }
  if (text.find('\0') != std::string_view::npos) {
    refuse(std::string(what) + " cannot hold a zero byte");
  }
}

void check_pi(const XmlElement& e) {
  const std::string_view name = e.name;
  if (name.empty() || !is_name_start(static_cast<unsigned char>(name[0])) ||
      !std::all_of(name.begin(), name.end(),
                   [](char c) { return is_name_char(static_cast<unsigned char>(c)); })) {
    refuse("a processing instruction needs a target that is an XML name, not '" + e.name + "'");
  }
  if (iequals(name, "xml")) {
    refuse("a processing instruction cannot be named '" + e.name + "' (that is the declaration)");
  }
  if (e.text.find("?>") != std::string::npos) {
    refuse("a processing instruction cannot hold \"?>\"");
  }
  if (!e.text.empty() && detail::is_xml_space(e.text.front())) {
    refuse("a processing instruction cannot start with white space (it is read as a separator)");
  }
  if (e.text.find('\0') != std::string::npos) {
    refuse("a processing instruction cannot hold a zero byte");
  }
}

// Writes a node with no white space added: an unknown element and everything in it as it is held
// (white space in it is content), or another node.
void write_node(std::string& out, const XmlElement& e) {
  switch (e.kind) {
    case XmlKind::text:
      if (e.text.empty()) refuse("a text node cannot be empty");
      append_escaped(out, e.text, false);
      return;
    case XmlKind::cdata:
      check_raw(e.text, "]]>", "a CDATA section");
      out += "<![CDATA[";
      out += e.text;
      out += "]]>";
      return;
    case XmlKind::comment:
      check_raw(e.text, "-->", "a comment");
      out += "<!--";
      out += e.text;
      out += "-->";
      return;
    case XmlKind::pi:
      check_pi(e);
      out += "<?";
      out += e.name;
      if (!e.text.empty()) {
        out += ' ';
        out += e.text;
      }
      out += "?>";
      return;
    case XmlKind::declaration:
      refuse("an XML declaration can only come before <annotation>");
    case XmlKind::doctype:
      refuse("a DOCTYPE can only come before <annotation>");
    case XmlKind::element:
      break;
  }
  out += '<';
  out += e.name;
  append_attributes(out, e.attributes);
  if (e.text.empty() && e.children.empty()) {
    out += "/>";
    return;
  }
  out += '>';
  append_escaped(out, e.text, false);
  bool after_text = true;  // the element's own text comes first
  for (const XmlElement& c : e.children) {
    if (c.kind == XmlKind::text && after_text) {
      refuse("<" + e.name +
             ">: a text node cannot follow text (the two read back as one; the text before "
             "the first child node is the element's `text`)");
    }
    write_node(out, c);
    after_text = c.kind == XmlKind::text;
  }
  out += "</";
  out += e.name;
  out += '>';
}

// A declaration or DOCTYPE as written, checked by reading it back: they come once per file, so
// the exact test costs nothing.
void write_prolog_node(std::string& out, const XmlElement& e) {
  std::string text;
  if (e.kind == XmlKind::declaration) {
    text = "<?xml";
    append_attributes(text, e.attributes);
    text += "?>";
  } else if (e.kind == XmlKind::doctype) {
    text = "<!DOCTYPE ";
    text += e.text;
    text += '>';
  } else {
    write_node(out, e);
    return;
  }
  const std::string probe = text + "<a/>";
  pugi::xml_document doc;
  bool same = doc.load_buffer(probe.data(), probe.size(), kParseOptions, pugi::encoding_utf8) &&
              doc.first_child() && doc.first_child().next_sibling() == doc.document_element();
  if (same) {
    const std::string no_path;
    Reader reader(probe, no_path, nullptr);
    XmlElement back = reader.to_node(doc.first_child());
    same = back == e;
  }
  if (!same) {
    refuse(std::string(e.kind == XmlKind::declaration ? "this XML declaration" : "this DOCTYPE") +
           " would not read back as it is: " + text);
  }
  out += text;
}

// The nodes of one parent, handed out by anchor in the order the writer writes the parent, each
// once; what no anchor claimed is written at the end. A sorted index when there are many, so that
// writing stays linear however many comments or unknown elements a file holds.
class Placement {
 public:
  explicit Placement(const std::vector<ExtraElement>& extra)
      : extra_(extra), taken_(extra.size(), 0) {
    if (extra.size() > kScan) {
      order_.resize(extra.size());
      std::iota(order_.begin(), order_.end(), std::size_t{0});
      std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
        return key(extra_[a]) < key(extra_[b]);
      });
    }
  }

  bool empty() const { return extra_.empty(); }

  // Calls f for each node anchored at (after, position), in file order.
  template <typename F>
  void take(std::string_view after, int position, F&& f) {
    if (!extra_.empty()) take_some(after, position, f);
  }

  template <typename F>
  void take(std::string_view after, F&& f) {
    if (!extra_.empty()) take_some(after, -1, f);
  }

  // Calls f for each node not taken yet whose anchor starts with `prefix` (or, with an empty
  // prefix, every node not taken yet), in file order.
  template <typename F>
  void rest(std::string_view prefix, F&& f) {
    for (std::size_t i = 0; i < extra_.size(); ++i) {
      if (!taken_[i] && std::string_view(extra_[i].after).substr(0, prefix.size()) == prefix) {
        give(i, f);
      }
    }
  }

 private:
  static constexpr std::size_t kScan = 8;

  template <typename F>
  void take_some(std::string_view after, int position, F& f) {
    const std::pair<std::string_view, int> k{after, position};
    if (order_.empty()) {
      for (std::size_t i = 0; i < extra_.size(); ++i) {
        if (!taken_[i] && key(extra_[i]) == k) give(i, f);
      }
      return;
    }
    auto it = std::lower_bound(order_.begin(), order_.end(), k,
                               [&](std::size_t i, const auto& v) { return key(extra_[i]) < v; });
    for (; it != order_.end() && key(extra_[*it]) == k; ++it) {
      if (!taken_[*it]) give(*it, f);
    }
  }

  static std::pair<std::string_view, int> key(const ExtraElement& x) {
    return {x.after, x.object_position};
  }

  template <typename F>
  void give(std::size_t i, F& f) {
    taken_[i] = 1;
    f(extra_[i].element);
  }

  const std::vector<ExtraElement>& extra_;
  std::vector<char> taken_;
  std::vector<std::size_t> order_;
};

// Writes the annotation; the content of the known elements in VMRD's layout (tabs, one element a
// line), the other nodes among them on lines of their own.
class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}

  // A node among known elements, on a line of its own. Text loses the white space around it when
  // read (it is layout there), so text with white space at either end, or next to other text,
  // could not read back equal.
  void line(const XmlElement& e, int depth) {
    if (e.kind == XmlKind::text) {
      if (e.text.empty() || detail::is_xml_space(e.text.front()) ||
          detail::is_xml_space(e.text.back())) {
        refuse(
            "text among known elements cannot be empty or have white space at either end "
            "(that is layout): '" +
            e.text + "'");
      }
      if (last_text_)
        refuse("text among known elements cannot follow other text: '" + e.text + "'");
    }
    indent(out_, depth);
    write_node(out_, e);
    out_ += '\n';
    last_text_ = e.kind == XmlKind::text;
  }

  auto lines(int depth) {
    return [this, depth](const XmlElement& e) { line(e, depth); };
  }

  // Inside a known element that holds a value, after the value: no text (it would be part of the
  // value).
  auto inside() {
    return [this](const XmlElement& e) {
      if (e.kind == XmlKind::text || e.kind == XmlKind::cdata) {
        refuse("a text node inside a known element would be read as part of its value");
      }
      write_node(out_, e);
    };
  }

  void open(int depth, std::string_view name) {
    indent(out_, depth);
    out_ += '<';
    out_ += name;
    out_ += ">\n";
    last_text_ = false;
  }

  void close(int depth, std::string_view name) {
    indent(out_, depth);
    out_ += "</";
    out_ += name;
    out_ += ">\n";
    last_text_ = false;
  }

  // The value of a known element, escaped. White space alone beside another node would be read
  // as layout: as character references it is kept.
  void value(std::string_view value) {
    if (value.empty() || !only_xml_space(value)) {
      append_escaped(out_, value, false);
      return;
    }
    for (char c : value) {
      out_ += "&#";
      out_ += std::to_string(static_cast<int>(c));
      out_ += ';';
    }
  }

  // <name>value</name>, and the nodes kept inside it after the value.
  void leaf(int depth, std::string_view name, std::string_view value, Placement& p,
            std::string_view anchor) {
    indent(out_, depth);
    out_ += '<';
    out_ += name;
    out_ += '>';
    this->value(value);
    if (!p.empty()) {
      std::string inside(anchor);
      inside += '/';
      p.take(inside, this->inside());
    }
    out_ += "</";
    out_ += name;
    out_ += ">\n";
    last_text_ = false;
  }

  // <father> or <children> on one line: nodes kept in it go after the K-th <num> ("father/K") or
  // inside it ("father/K/"); those whose <num> is gone, at the end of the list.
  void num_list(int depth, const char* name, const std::vector<int>& nums, Placement& p) {
    indent(out_, depth);
    out_ += '<';
    out_ += name;
    out_ += '>';
    std::string prefix;
    if (!p.empty()) {
      prefix = name;
      prefix += '/';
      p.take(prefix + "0", inside());
    }
    for (std::size_t k = 0; k < nums.size(); ++k) {
      out_ += "<num>";
      out_ += std::to_string(nums[k]);
      if (!p.empty()) {
        const std::string after = prefix + std::to_string(k + 1);
        p.take(after + "/", inside());
        out_ += "</num>";
        p.take(after, inside());
      } else {
        out_ += "</num>";
      }
    }
    if (!p.empty()) p.rest(prefix, inside());
    out_ += "</";
    out_ += name;
    out_ += ">\n";
    last_text_ = false;
  }

  // An object with no other node in it, the common case: the same text as object() writes for it,
  // in a few appends (tests/vmrd/xml_io_test.cpp checks that the two agree).
  void plain_object(const Object& obj) {
    std::string& out = out_;
    out += "\t<object>\n\t\t<name>";
    value(obj.name);
    out += "</name>\n\t\t<pose>";
    value(obj.pose);
    out += "</pose>\n\t\t<truncated>";
    out += std::to_string(obj.truncated);
    out += "</truncated>\n\t\t<difficult>";
    out += obj.difficult ? '1' : '0';
    out += "</difficult>\n\t\t<bndbox>\n\t\t\t<xmin>";
    out += detail::format_number(obj.box.xmin);
    out += "</xmin>\n\t\t\t<ymin>";
    out += detail::format_number(obj.box.ymin);
    out += "</ymin>\n\t\t\t<xmax>";
    out += detail::format_number(obj.box.xmax);
    out += "</xmax>\n\t\t\t<ymax>";
    out += detail::format_number(obj.box.ymax);
    out += "</ymax>\n\t\t</bndbox>\n\t\t<index>";
    out += std::to_string(obj.index);
    out += "</index>\n\t\t<father>";
    for (int n : obj.parents) {
      out += "<num>";
      out += std::to_string(n);
      out += "</num>";
    }
    out += "</father>\n\t\t<children>";
    for (int n : obj.children) {
      out += "<num>";
      out += std::to_string(n);
      out += "</num>";
    }
    out += "</children>\n\t</object>\n";
    last_text_ = false;
  }

  void object(const Object& obj) {
    if (obj.extra.empty()) {
      plain_object(obj);
      return;
    }
    const int d = 2;
    Placement p(obj.extra);
    open(1, "object");
    p.take("", lines(d));
    leaf(d, "name", obj.name, p, "name");
    p.take("name", lines(d));
    leaf(d, "pose", obj.pose, p, "pose");
    p.take("pose", lines(d));
    leaf(d, "truncated", std::to_string(obj.truncated), p, "truncated");
    p.take("truncated", lines(d));
    leaf(d, "difficult", obj.difficult ? "1" : "0", p, "difficult");
    p.take("difficult", lines(d));
    open(d, "bndbox");
    p.take(kBoxPrefix, lines(d + 1));
    const double coordinates[4] = {obj.box.xmin, obj.box.ymin, obj.box.xmax, obj.box.ymax};
    static constexpr std::string_view names[4] = {"xmin", "ymin", "xmax", "ymax"};
    static constexpr std::string_view anchors[4] = {"bndbox/xmin", "bndbox/ymin", "bndbox/xmax",
                                                    "bndbox/ymax"};
    for (int k = 0; k < 4; ++k) {
      leaf(d + 1, names[k], detail::format_number(coordinates[k]), p, anchors[k]);
      p.take(anchors[k], lines(d + 1));
    }
    close(d, "bndbox");
    p.take("bndbox", lines(d));
    leaf(d, "index", std::to_string(obj.index), p, "index");
    p.take("index", lines(d));
    num_list(d, "father", obj.parents, p);
    p.take("father", lines(d));
    num_list(d, "children", obj.children, p);
    p.take("children", lines(d));
    // Nodes whose anchor names nothing written above still must not be lost.
    p.rest("", lines(d));
    close(1, "object");
  }

  void annotation(const Annotation& ann) {
    if (ann.byte_order_mark) out_ += kByteOrderMark;
    for (const XmlElement& e : ann.prolog) {
      if (e.kind != XmlKind::declaration && e.kind != XmlKind::doctype &&
          e.kind != XmlKind::comment && e.kind != XmlKind::pi) {
        refuse(
            "only a declaration, a DOCTYPE, comments and processing instructions can come "
            "before <annotation>");
      }
      write_prolog_node(out_, e);
      out_ += '\n';
    }
    out_ += "<annotation";
    append_attributes(out_, ann.attributes);
    out_ += ">\n";
    Placement p(ann.extra);
    p.take("", lines(1));
    if (ann.has_folder) leaf(1, "folder", ann.folder, p, "folder");
    p.take("folder", lines(1));
    if (ann.has_filename) leaf(1, "filename", ann.filename, p, "filename");
    p.take("filename", lines(1));
    if (ann.has_size) {
      open(1, "size");
      p.take(kSizePrefix, lines(2));
      const int values[3] = {ann.size.width, ann.size.height, ann.size.depth};
      static constexpr std::string_view names[3] = {"width", "height", "depth"};
      static constexpr std::string_view anchors[3] = {"size/width", "size/height", "size/depth"};
      for (int k = 0; k < 3; ++k) {
        leaf(2, names[k], std::to_string(values[k]), p, anchors[k]);
        p.take(anchors[k], lines(2));
      }
      close(1, "size");
    }
    p.take("size", lines(1));
    for (std::size_t i = 0; i < ann.objects.size(); ++i) {
      object(ann.objects[i]);
      p.take("object", static_cast<int>(i), lines(1));
    }
    // Nodes anchored to something no longer there (an object removed since, an unknown anchor,
    // or <size> nodes when the size is gone) go at the end rather than being lost.
    p.rest("", lines(1));
    out_ += "</annotation>\n";
    for (const XmlElement& e : ann.epilog) {
      if (e.kind != XmlKind::comment && e.kind != XmlKind::pi) {
        refuse("only comments and processing instructions can come after </annotation>");
      }
      write_node(out_, e);
      out_ += '\n';
    }
  }

 private:
  std::string& out_;
  bool last_text_ = false;  // the last node written among known elements was text
};

}  // namespace

void sort_kept_nodes(Annotation& annotation) {
  sort_in_write_order(annotation.extra, false);
  for (Object& o : annotation.objects) sort_in_write_order(o.extra, true);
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

std::string format_annotation(const Annotation& ann) {
  std::string out;
  out.reserve(256 + ann.objects.size() * 400);
  Writer(out).annotation(ann);
  return out;
}

void write_annotation(const std::filesystem::path& path, const Annotation& annotation,
                      bool durable) {
  write_file_atomic(path, format_annotation(annotation), durable);
}

}  // namespace vmrd

// Writing VMRD annotation XML: escaping, the checks on kept nodes, their placement among the
// known elements, and the Writer (reading in xml_read.cpp).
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
    XmlElement back = node_of(probe, doc.first_child());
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

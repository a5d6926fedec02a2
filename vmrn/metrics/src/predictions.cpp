// The predictions file. The reader is a SAX handler that builds the structures directly: a
// 50,000-image file is parsed without a JSON tree (which would take ~20 times the file's size in
// memory), and every key and type is checked on the way, so that a wrong file is refused with
// the entry it concerns rather than half read.
#include "vmrn/metrics/predictions.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/number.hpp"
#include "vmrd/utf8.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrn {

namespace {

using json = nlohmann::json;

// `s` in double quotes with " and \ escaped, its other bytes as they are (the message's printer
// escapes what is not UTF-8).
std::string escaped_in_quotes(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

// An entry that breaks the format: where (`image`: position in "images", when inside one;
// `entry`: the path below it, e.g. "detections[2]") and what.
struct EntryError {
  std::optional<std::size_t> image;
  std::optional<std::string> id;  // the image's id, when it was read before the error
  std::string entry;
  std::string message;
};

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return vmrd::format_number(v);
}

std::string indexed(const char* name, std::size_t k) {
  std::string s = name;
  s += '[';
  s += std::to_string(k);
  s += ']';
  return s;
}

// The checks on values that do not depend on the dataset, shared by the reader (after an image
// is read) and the writer (which refuses what the reader would refuse).
void check_pair(const PairPrediction& p, const std::string& entry, bool gt,
                std::size_t detections) {
  if (!gt) {
    for (int v : {p.subject, p.object}) {
      if (v < 0 || static_cast<std::size_t>(v) >= detections) {
        throw EntryError{
            {},
            {},
            entry,
            "detection position " + std::to_string(v) + " is out of range: the image has " +
                std::to_string(detections) + (detections == 1 ? " detection" : " detections") +
                (detections == 0 ? ""
                                 : " (positions 0 to " + std::to_string(detections - 1) + ")")};
      }
    }
  }
  if (p.subject == p.object) {
    throw EntryError{{},
                     {},
                     entry,
                     std::string(gt ? "ground-truth index " : "detection position ") +
                         std::to_string(p.subject) + " is both subject and object"};
  }
  if (const auto* scores = std::get_if<RelationScores>(&p.value)) {
    for (double s : *scores) {
      if (!std::isfinite(s)) {
        throw EntryError{
            {},
            {},
            entry,
            "\"scores\" must be three finite numbers, not " + number_text(s) + " among them"};
      }
    }
  }
}

void check_image(const ImagePredictions& image) {
  for (std::size_t k = 0; k < image.detections.size(); ++k) {
    const Detection& d = image.detections[k];
    const std::string entry = indexed("detections", k);
    if (!std::isfinite(d.score)) {
      throw EntryError{
          {}, {}, entry, "\"score\" must be a finite number, not " + number_text(d.score)};
    }
    const vmrd::Box& b = d.box;
    for (double v : {b.xmin, b.ymin, b.xmax, b.ymax}) {
      if (!std::isfinite(v)) {
        throw EntryError{
            {},
            {},
            entry,
            "\"box\" must be four finite numbers, not " + number_text(v) + " among them"};
      }
    }
    if (b.xmin > b.xmax) {
      throw EntryError{{},
                       {},
                       entry,
                       "\"box\" has xmin " + number_text(b.xmin) + " > xmax " +
                           number_text(b.xmax) + " (a box is [xmin, ymin, xmax, ymax])"};
    }
    if (b.ymin > b.ymax) {
      throw EntryError{{},
                       {},
                       entry,
                       "\"box\" has ymin " + number_text(b.ymin) + " > ymax " +
                           number_text(b.ymax) + " (a box is [xmin, ymin, xmax, ymax])"};
    }
  }
  for (std::size_t k = 0; k < image.relations.size(); ++k) {
    check_pair(image.relations[k], indexed("relations", k), false, image.detections.size());
  }
  if (image.gt_relations) {
    for (std::size_t k = 0; k < image.gt_relations->size(); ++k) {
      check_pair((*image.gt_relations)[k], indexed("gt_relations", k), true, 0);
    }
  }
}

// --- the reader ---------------------------------------------------------------------------------

// What the value at the parser's position is.
enum class Slot : std::uint8_t {
  top,
  format,
  version,
  threshold,
  images,
  image,
  id,
  detections,
  detection,
  det_label,
  det_score,
  box,
  box_number,
  relations,
  relation,
  subject,
  object,
  rel_label,
  scores,
  score_number,
};

enum class Node : std::uint8_t {
  top,
  images,
  image,
  detections,
  detection,
  box,
  relations,
  relation,
  scores
};

struct KeySpec {
  const char* name;
  Slot slot;
};

constexpr KeySpec kTopKeys[] = {{"format", Slot::format},
                                {"version", Slot::version},
                                {"relation_score_threshold", Slot::threshold},
                                {"images", Slot::images}};
constexpr KeySpec kImageKeys[] = {{"id", Slot::id},
                                  {"detections", Slot::detections},
                                  {"relations", Slot::relations},
                                  {"gt_relations", Slot::relations}};
constexpr KeySpec kDetectionKeys[] = {
    {"label", Slot::det_label}, {"score", Slot::det_score}, {"box", Slot::box}};
constexpr KeySpec kRelationKeys[] = {{"subject", Slot::subject},
                                     {"object", Slot::object},
                                     {"label", Slot::rel_label},
                                     {"scores", Slot::scores}};

struct Frame {
  Node node;
  int key = -1;            // objects: the position of the current key in its KeySpec list
  std::uint32_t seen = 0;  // objects: the keys seen so far (bit per KeySpec position)
  std::size_t count = 0;   // arrays: elements so far
};

class PredictionsReader : public nlohmann::json_sax<json> {
 public:
  Predictions result;
  std::optional<EntryError> error;
  std::size_t error_position = 0;
  std::string syntax_error;

  bool null() override { return other("null"); }
  bool boolean(bool v) override { return other(v ? "true" : "false"); }
  bool number_integer(number_integer_t v) override {
    return number(static_cast<double>(v), Number{true, v, 0, nullptr});
  }
  bool number_unsigned(number_unsigned_t v) override {
    const bool fits = v <= static_cast<number_unsigned_t>(std::numeric_limits<std::int64_t>::max());
    return number(static_cast<double>(v),
                  Number{fits, fits ? static_cast<std::int64_t>(v) : 0, v, nullptr});
  }
  bool number_float(number_float_t v, const string_t& literal) override {
    return number(v, Number{false, 0, 0, &literal});
  }
  bool string(string_t& v) override { return text(v); }
  bool binary(binary_t&) override { return other("binary data"); }

  bool start_object(std::size_t) override {
    const Slot s = element_slot();
    switch (s) {
      case Slot::top:
        stack_.push_back({Node::top});
        return true;
      case Slot::image:
        image_ = ImagePredictions{};
        id_read_ = false;
        stack_.push_back({Node::image});
        return true;
      case Slot::detection:
        detection_ = Detection{};
        stack_.push_back({Node::detection});
        return true;
      case Slot::relation:
        pair_ = PairPrediction{};
        pair_has_value_ = false;
        stack_.push_back({Node::relation});
        return true;
      default:
        return wrong_type(s, "an object");
    }
  }

  bool key(string_t& name) override {
    Frame& f = stack_.back();
    const auto [keys, count] = key_specs(f.node);
    for (std::size_t k = 0; k < count; ++k) {
      if (name != keys[k].name) continue;
      if (f.seen & (1u << k)) fail(escaped_in_quotes(name) + " is given twice");
      if (f.node == Node::relation &&
          (keys[k].slot == Slot::rel_label || keys[k].slot == Slot::scores) && pair_has_value_) {
        fail("has both \"label\" and \"scores\": give one");
      }
      f.seen |= 1u << k;
      f.key = static_cast<int>(k);
      return true;
    }
    std::string known;
    for (std::size_t k = 0; k < count; ++k)
      known += (k ? ", " : "") + escaped_in_quotes(keys[k].name);
    fail("unknown key " + escaped_in_quotes(name) + " (the keys here are " + known + ")");
  }

  bool end_object() override {
    Frame f = stack_.back();
    // (Not a structured binding: clang before 16 cannot capture one in the lambda below.)
    const std::pair<const KeySpec*, std::size_t> specs = key_specs(f.node);
    const KeySpec* keys = specs.first;
    const std::size_t count = specs.second;
    auto require = [&](const char* name) {
      for (std::size_t k = 0; k < count; ++k) {
        if (std::string_view(keys[k].name) == name && !(f.seen & (1u << k))) {
          fail(std::string("has no ") + escaped_in_quotes(name));
        }
      }
    };
    switch (f.node) {
      case Node::top:
        require("format");
        require("version");
        require("images");
        break;
      case Node::image: {
        require("id");
        try {
          check_image(image_);
        } catch (EntryError& e) {
          e.image = image_position();
          e.id = image_.id;
          throw;
        }
        const std::size_t position = image_position();
        auto [it, inserted] = seen_ids_.emplace(image_.id, position);
        if (!inserted) {
          fail_in_image("the id was already given by " + indexed("images", it->second));
        }
        result.images.push_back(std::move(image_));
        break;
      }
      case Node::detection:
        require("label");
        require("score");
        require("box");
        stack_.pop_back();
        current_detections().push_back(std::move(detection_));
        return true;
      case Node::relation:
        require("subject");
        require("object");
        if (!pair_has_value_) fail("has neither \"label\" nor \"scores\"");
        stack_.pop_back();
        current_pairs().push_back(pair_);
        return true;
      default:
        break;
    }
    stack_.pop_back();
    return true;
  }

  bool start_array(std::size_t) override {
    const Slot s = element_slot();
    switch (s) {
      case Slot::images:
        stack_.push_back({Node::images});
        return true;
      case Slot::detections:
        stack_.push_back({Node::detections});
        return true;
      case Slot::relations:
        if (is_gt_key()) image_.gt_relations.emplace();
        stack_.push_back({Node::relations});
        return true;
      case Slot::box:
        stack_.push_back({Node::box});
        return true;
      case Slot::scores:
        pair_.value = RelationScores{};
        pair_has_value_ = true;
        stack_.push_back({Node::scores});
        return true;
      default:
        return wrong_type(s, "an array");
    }
  }

  bool end_array() override {
    const Frame f = stack_.back();
    stack_.pop_back();
    if (f.node == Node::box && f.count != 4) {
      fail("\"box\" must be four numbers [xmin, ymin, xmax, ymax], not " + std::to_string(f.count));
    }
    if (f.node == Node::scores && f.count != 3) {
      fail("\"scores\" must be three numbers [p_parent, p_child, p_none], not " +
           std::to_string(f.count));
    }
    return true;
  }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    error_position = position;
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    const std::size_t column = what.find("column ");
    const std::size_t colon =
        column == std::string::npos ? what.find("] ") : what.find(": ", column);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    syntax_error = what;
    return false;
  }

 private:
  std::vector<Frame> stack_;
  ImagePredictions image_;
  Detection detection_;
  PairPrediction pair_;
  bool pair_has_value_ = false;
  bool id_read_ = false;  // image_.id holds the current image's id
  std::unordered_map<std::string, std::size_t> seen_ids_;

  static std::pair<const KeySpec*, std::size_t> key_specs(Node node) {
    switch (node) {
      case Node::top:
        return {kTopKeys, std::size(kTopKeys)};
      case Node::image:
        return {kImageKeys, std::size(kImageKeys)};
      case Node::detection:
        return {kDetectionKeys, std::size(kDetectionKeys)};
      case Node::relation:
        return {kRelationKeys, std::size(kRelationKeys)};
      default:
        return {nullptr, 0};
    }
  }

  // The slot of the value that starts now; counts it as an element of the array it is in.
  Slot element_slot() {
    if (stack_.empty()) return Slot::top;
    Frame& f = stack_.back();
    switch (f.node) {
      case Node::top:
      case Node::image:
      case Node::detection:
      case Node::relation:
        return key_specs(f.node).first[f.key].slot;
      case Node::images:
        ++f.count;
        return Slot::image;
      case Node::detections:
        ++f.count;
        return Slot::detection;
      case Node::relations:
        ++f.count;
        return Slot::relation;
      case Node::box:
        ++f.count;
        return Slot::box_number;
      case Node::scores:
        ++f.count;
        return Slot::score_number;
    }
    return Slot::top;
  }

  bool is_gt_key() const {
    const Frame& f = stack_.back();
    return f.node == Node::image && std::string_view(kImageKeys[f.key].name) == "gt_relations";
  }

  std::vector<Detection>& current_detections() { return image_.detections; }
  std::vector<PairPrediction>& current_pairs() {
    // The relations array is the top frame; the image frame below it says which key it is.
    const Frame& image = stack_[stack_.size() - 2];
    if (std::string_view(kImageKeys[image.key].name) == "gt_relations") return *image_.gt_relations;
    return image_.relations;
  }

  std::size_t image_position() const {
    for (const Frame& f : stack_) {
      if (f.node == Node::images) return f.count - 1;
    }
    return 0;
  }

  // The entry the parser is in, below its image: "detections[2]", "relations[0]"; or the key at
  // the top level.
  std::string entry_path() const {
    std::string path;
    for (std::size_t k = 0; k < stack_.size(); ++k) {
      const Frame& f = stack_[k];
      switch (f.node) {
        case Node::detections:
          path = indexed("detections", f.count - 1);
          break;
        case Node::relations:
          path = indexed(std::string_view(kImageKeys[stack_[k - 1].key].name) == "gt_relations"
                             ? "gt_relations"
                             : "relations",
                         f.count - 1);
          break;
        default:
          break;
      }
    }
    return path;
  }

  [[noreturn]] void fail(std::string message) {
    EntryError e{{}, {}, entry_path(), std::move(message)};
    for (std::size_t k = 0; k < stack_.size(); ++k) {
      if (stack_[k].node == Node::images && stack_[k].count > 0) {
        e.image = stack_[k].count - 1;
        if (k + 1 < stack_.size() && id_read_) e.id = image_.id;
      }
    }
    throw e;
  }

  [[noreturn]] void fail_in_image(std::string message) {
    throw EntryError{image_position(), image_.id, {}, std::move(message)};
  }

  static const char* expected(Slot s) {
    switch (s) {
      case Slot::top:
        return "the file must hold a JSON object";
      case Slot::format:
        return "\"format\" must be the string \"vmrd-predictions\"";
      case Slot::version:
        return "\"version\" must be the integer 1";
      case Slot::threshold:
        return "\"relation_score_threshold\" must be a number";
      case Slot::images:
        return "\"images\" must be an array";
      case Slot::image:
        return "an entry of \"images\" must be an object";
      case Slot::id:
        return "\"id\" must be a string";
      case Slot::detections:
        return "\"detections\" must be an array";
      case Slot::detection:
        return "a detection must be an object";
      case Slot::det_label:
        return "\"label\" must be a class name (a string)";
      case Slot::det_score:
        return "\"score\" must be a number";
      case Slot::box:
        return "\"box\" must be an array [xmin, ymin, xmax, ymax]";
      case Slot::box_number:
        return "\"box\" must hold numbers";
      case Slot::relations:
        return "relations must be an array";
      case Slot::relation:
        return "a relation must be an object";
      case Slot::subject:
        return "\"subject\" must be an integer";
      case Slot::object:
        return "\"object\" must be an integer";
      case Slot::rel_label:
        return "\"label\" must be \"parent\", \"child\" or \"none\"";
      case Slot::scores:
        return "\"scores\" must be an array [p_parent, p_child, p_none]";
      case Slot::score_number:
        return "\"scores\" must hold numbers";
    }
    return "unexpected value";
  }

  bool wrong_type(Slot s, const std::string& actual) {
    std::string what = expected(s);
    if (s == Slot::relations && is_gt_key()) what = "\"gt_relations\" must be an array";
    if (s == Slot::relations && !is_gt_key()) what = "\"relations\" must be an array";
    fail(what + ", not " + actual);
  }

  // A number as the parser saw it; its text is only made for an error message.
  struct Number {
    bool integral;               // an integer that fits std::int64_t
    std::int64_t value;          // when integral
    std::uint64_t big;           // an unsigned integer beyond std::int64_t
    const std::string* literal;  // a number with a fraction or exponent, as written
    std::string text() const {
      if (literal) return *literal;
      return integral ? std::to_string(value) : std::to_string(big);
    }
  };

  bool other(const char* actual) { return wrong_type(element_slot(), actual); }

  bool text(const std::string& v) {
    const Slot s = element_slot();
    switch (s) {
      case Slot::format:
        if (v != "vmrd-predictions") {
          fail("\"format\" is " + escaped_in_quotes(v) +
               ": this is not a vmrd-predictions file (\"format\" must be "
               "\"vmrd-predictions\")");
        }
        return true;
      case Slot::id:
        image_.id = v;
        id_read_ = true;
        return true;
      case Slot::det_label:
        if (v.empty()) fail("\"label\" is empty: it must be a class name");
        detection_.label = v;
        return true;
      case Slot::rel_label: {
        const std::optional<vmrd::Relation> r = parse_relation_label(v);
        if (!r) {
          fail("unknown relation label " + escaped_in_quotes(v) +
               " (a label is \"parent\", \"child\" or \"none\")");
        }
        pair_.value = *r;
        pair_has_value_ = true;
        return true;
      }
      default:
        return wrong_type(s, "a string (" + escaped_in_quotes(v) + ")");
    }
  }

  bool number(double v, const Number& n) {
    const Slot s = element_slot();
    const bool integral = n.integral;
    const std::int64_t i = n.value;
    auto as_int = [&](const char* name) {
      if (!integral || i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max()) {
        fail(escaped_in_quotes(name) + " must be an integer, not " + n.text());
      }
      return static_cast<int>(i);
    };
    switch (s) {
      case Slot::version:
        if (!integral) fail("\"version\" must be the integer 1, not " + n.text());
        if (i != kPredictionsVersion) {
          fail("version " + n.text() + " is not supported: this reader knows version " +
               std::to_string(kPredictionsVersion));
        }
        return true;
      case Slot::threshold:
        if (!std::isfinite(v)) fail("\"relation_score_threshold\" must be finite, not " + n.text());
        result.relation_score_threshold = v;
        return true;
      case Slot::det_score:
        detection_.score = v;
        return true;
      case Slot::box_number: {
        const std::size_t k = stack_.back().count - 1;
        if (k >= 4) return true;  // end_array reports the length
        double* coords[] = {&detection_.box.xmin, &detection_.box.ymin, &detection_.box.xmax,
                            &detection_.box.ymax};
        *coords[k] = v;
        return true;
      }
      case Slot::subject:
        pair_.subject = as_int("subject");
        return true;
      case Slot::object:
        pair_.object = as_int("object");
        return true;
      case Slot::score_number: {
        const std::size_t k = stack_.back().count - 1;
        if (k < 3) std::get<RelationScores>(pair_.value)[k] = v;
        return true;
      }
      default:
        return wrong_type(s, "a number (" + n.text() + ")");
    }
  }
};

// A second, light pass that finds the id of images[k] (for an error met before the id was read).
class IdFinder : public nlohmann::json_sax<json> {
 public:
  explicit IdFinder(std::size_t image) : image_(image) {}
  std::optional<std::string> id;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool string(string_t& v) override {
    if (depth_ == 3 && in_target() && key_ == "id") {
      id = v;
      return false;
    }
    return value();
  }
  bool start_object(std::size_t) override { return open(); }
  bool start_array(std::size_t) override { return open(); }
  bool key(string_t& k) override {
    if (depth_ == 1) top_key_ = k;
    key_ = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  std::size_t image_;
  int depth_ = 0;
  std::string top_key_, key_;
  std::size_t element_ = 0;  // elements of "images" started
  bool in_images_ = false;

  bool in_target() const { return in_images_ && element_ == image_ + 1; }
  bool value() {
    if (depth_ == 2 && in_images_) ++element_;
    return true;
  }
  bool open() {
    if (depth_ == 2 && in_images_) ++element_;
    if (depth_ == 1 && top_key_ == "images") in_images_ = true;
    ++depth_;
    return !(in_images_ && depth_ == 3 && element_ > image_ + 1);
  }
  bool close() {
    --depth_;
    if (depth_ == 1) in_images_ = false;
    return true;
  }
};

// --- the writer ---------------------------------------------------------------------------------

void write_string(std::string& out, std::string_view s, const char* what) {
  if (!vmrd::is_valid_utf8(s)) {
    throw std::invalid_argument(std::string(what) + " " + escaped_in_quotes(s) +
                                " is not valid UTF-8: JSON cannot hold it");
  }
  out += '"';
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20) {
      static const char hex[] = "0123456789abcdef";
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  out += '"';
}

void write_pairs(std::string& out, const std::vector<PairPrediction>& pairs) {
  out += '[';
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const PairPrediction& p = pairs[k];
    if (k) out += ", ";
    out += "{\"subject\": ";
    out += std::to_string(p.subject);
    out += ", \"object\": ";
    out += std::to_string(p.object);
    if (const auto* label = std::get_if<vmrd::Relation>(&p.value)) {
      out += ", \"label\": \"";
      out += vmrd::to_string(*label);
      out += '"';
    } else {
      const RelationScores& s = std::get<RelationScores>(p.value);
      out += ", \"scores\": [";
      out += vmrd::format_number(s[0]);
      out += ", ";
      out += vmrd::format_number(s[1]);
      out += ", ";
      out += vmrd::format_number(s[2]);
      out += ']';
    }
    out += '}';
  }
  out += ']';
}

std::string describe(const EntryError& e, const std::string& image_label) {
  std::string where = image_label;
  if (!e.entry.empty()) where += (where.empty() ? "" : ", ") + e.entry;
  return where.empty() ? e.message : where + ": " + e.message;
}

}  // namespace

std::optional<vmrd::Relation> parse_relation_label(std::string_view label) {
  if (label == "parent") return vmrd::Relation::parent;
  if (label == "child") return vmrd::Relation::child;
  if (label == "none") return vmrd::Relation::none;
  return std::nullopt;
}

Predictions parse_predictions(std::string_view text, const std::string& source) {
  PredictionsReader reader;
  try {
    const bool ok = json::sax_parse(text.begin(), text.end(), &reader);
    if (!ok) {
      // The position is the count of bytes read, the offending one included.
      const vmrd::TextPosition at =
          vmrd::position_of(text, reader.error_position > 0 ? reader.error_position - 1 : 0);
      throw vmrd::ParseError(source, at.line, at.column, "not valid JSON: " + reader.syntax_error);
    }
  } catch (const EntryError& e) {
    std::string label;
    if (e.image) {
      std::optional<std::string> id = e.id;
      if (!id) {
        IdFinder finder(*e.image);
        json::sax_parse(text.begin(), text.end(), &finder);
        id = finder.id;
      }
      label = id ? "image " + escaped_in_quotes(*id) + " (" + indexed("images", *e.image) + ")"
                 : indexed("images", *e.image);
    }
    throw vmrd::ParseError(source, 0, 0, describe(e, label));
  }
  return std::move(reader.result);
}

Predictions read_predictions(const std::filesystem::path& path) {
  return parse_predictions(vmrd::read_file(path), path.string());
}

std::string format_predictions(const Predictions& predictions) {
  std::unordered_map<std::string, std::size_t> ids;
  std::string out = "{\n  \"format\": \"vmrd-predictions\",\n  \"version\": ";
  out += std::to_string(kPredictionsVersion);
  out += ",\n";
  if (predictions.relation_score_threshold) {
    if (!std::isfinite(*predictions.relation_score_threshold)) {
      throw std::invalid_argument("relation_score_threshold must be finite");
    }
    out += "  \"relation_score_threshold\": ";
    out += vmrd::format_number(*predictions.relation_score_threshold);
    out += ",\n";
  }
  out += "  \"images\": [";
  for (std::size_t k = 0; k < predictions.images.size(); ++k) {
    const ImagePredictions& image = predictions.images[k];
    try {
      check_image(image);
    } catch (const EntryError& e) {
      throw std::invalid_argument(
          describe(e, "image " + escaped_in_quotes(image.id) + " (" + indexed("images", k) + ")"));
    }
    if (auto [it, inserted] = ids.emplace(image.id, k); !inserted) {
      throw std::invalid_argument("image " + escaped_in_quotes(image.id) + " (" +
                                  indexed("images", k) + "): the id was already given by " +
                                  indexed("images", it->second));
    }
    out += k ? ",\n    " : "\n    ";
    out += "{\"id\": ";
    write_string(out, image.id, "image id");
    out += ", \"detections\": [";
    for (std::size_t d = 0; d < image.detections.size(); ++d) {
      const Detection& det = image.detections[d];
      if (d) out += ", ";
      out += "{\"label\": ";
      write_string(out, det.label, "class name");
      out += ", \"score\": ";
      out += vmrd::format_number(det.score);
      out += ", \"box\": [";
      out += vmrd::format_number(det.box.xmin);
      out += ", ";
      out += vmrd::format_number(det.box.ymin);
      out += ", ";
      out += vmrd::format_number(det.box.xmax);
      out += ", ";
      out += vmrd::format_number(det.box.ymax);
      out += "]}";
    }
    out += "], \"relations\": ";
    write_pairs(out, image.relations);
    if (image.gt_relations) {
      out += ", \"gt_relations\": ";
      write_pairs(out, *image.gt_relations);
    }
    out += '}';
  }
  out += predictions.images.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

void write_predictions(const std::filesystem::path& path, const Predictions& predictions) {
  vmrd::write_file_atomic(path, format_predictions(predictions));
}

}  // namespace vmrn

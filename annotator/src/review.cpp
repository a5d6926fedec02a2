#include "vmrd/annotator/review.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <system_error>

#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_header.hpp"
#include "vmrd/validators/validate.hpp"

namespace vmrd::annotator {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kAnnotations = "Annotations/";

// The id of "Annotations/<id>.xml", or none for any other file.
std::optional<std::string> annotation_id(const std::string& file) {
  if (file.size() <= kAnnotations.size() + 4 || file.compare(0, kAnnotations.size(), kAnnotations))
    return std::nullopt;
  if (file.compare(file.size() - 4, 4, ".xml")) return std::nullopt;
  std::string id = file.substr(kAnnotations.size(), file.size() - kAnnotations.size() - 4);
  if (id.find('/') != std::string::npos) return std::nullopt;
  return id;
}

// The findings a re-check cannot see on the annotation file: they are about the split files, or
// the file cannot be read or named (validate.cpp adds them outside validate_annotation_text).
bool rechecked(const std::string& code, const std::optional<int>& line) {
  if (code == "not-in-split" || code == "annotation-unreadable") return false;
  return !(code == "invalid-utf8" && !line);
}

// One entry of "findings", checked; `where` is "findings[3]".
struct Entry {
  std::string code, file, message;
  validators::Severity severity = validators::Severity::error;
  std::optional<int> line, object;
};

Entry read_entry(const json& j, const std::string& where, const std::string& name) {
  const auto fail = [&](const std::string& why) { throw ParseError(name, 0, 0, where + why); };
  if (!j.is_object()) fail(" is not an object");
  const auto text = [&](const char* key) {
    const auto it = j.find(key);
    if (it == j.end()) fail(std::string(": no \"") + key + "\"");
    if (!it->is_string()) fail(std::string(": \"") + key + "\" is not a string");
    return it->get<std::string>();
  };
  const auto number = [&](const char* key) -> std::optional<int> {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return std::nullopt;
    if (!it->is_number_integer() || *it < -2147483647 || *it > 2147483647) {
      fail(std::string(": \"") + key + "\" is not a whole number or null");
    }
    return it->get<int>();
  };
  Entry e;
  e.code = text("code");
  const std::string severity = text("severity");
  if (severity == "warning") {
    e.severity = validators::Severity::warning;
  } else if (severity != "error") {
    fail(": \"severity\" is " + in_quotes(severity) + ", not \"error\" or \"warning\"");
  }
  e.file = text("file");
  e.line = number("line");
  number("column");
  e.object = number("object");
  e.message = text("message");
  return e;
}

json parse_json(const std::string& text, const std::string& name) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    const std::size_t column = what.find("column ");
    const std::size_t colon =
        column == std::string::npos ? what.find("] ") : what.find(": ", column);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    const TextPosition at = position_of(text, e.byte > 0 ? e.byte - 1 : 0);
    throw ParseError(name, at.line, at.column, what);
  }
}

// "NAME: 2 findings not queued: WHY (a, b)", naming the first five of `what`.
std::string note(const std::string& name, std::size_t count, const std::string& why,
                 const std::vector<std::string>& what) {
  std::string s = name + ": " + std::to_string(count) + (count == 1 ? " finding" : " findings") +
                  " not queued: " + why + " (";
  for (std::size_t k = 0; k < what.size() && k < 5; ++k) s += (k ? ", " : "") + what[k];
  return s + (what.size() > 5 ? ", ...)" : ")");
}

// What was left out, per reason, the things named once each in the order met.
struct LeftOut {
  std::size_t count = 0;
  std::vector<std::string> named;
  void add(const std::string& what) {
    ++count;
    if (std::find(named.begin(), named.end(), what) == named.end()) named.push_back(what);
  }
};

// The findings of `id`'s saved annotation file, as `vmrd validate` makes them (check_annotation
// in validators/src/validate.cpp: the image's header, the grasp file), on the annotation file
// only; none when there is no file.
std::optional<std::vector<validators::Finding>> check_saved(const Session& session,
                                                            const std::string& id) {
  const fs::path& root = session.root();
  std::string xml;
  try {
    xml = read_file(annotation_path(root, id));
  } catch (const ParseError&) {
    return std::nullopt;
  }
  validators::AnnotationContext ctx;
  ctx.id = id;
  ctx.file = kAnnotations + id + ".xml";
  ctx.classes = &session.classes();
  try {
    ctx.image = read_image_header(image_path(root, id));
  } catch (const ParseError&) {
    ctx.image.reset();  // image-missing or image-unreadable: findings on JPEGImages/, not queued
  }
  std::error_code ec;
  ctx.dataset_has_grasps = fs::is_directory(root / "Grasps", ec);
  ctx.grasp_file = "Grasps/" + id + ".txt";
  if (ctx.dataset_has_grasps) {
    const fs::path grasps = grasp_path(root, id);
    try {
      ctx.grasp_text = read_file(grasps);
    } catch (const ParseError& e) {
      if (fs::is_directory(grasps, ec)) {
        ctx.grasp_unreadable = "is a directory, not a grasp file";
      } else if (fs::exists(fs::symlink_status(grasps, ec))) {
        ctx.grasp_unreadable = e.reason();
      }
    }
  }
  std::vector<validators::Finding> all = validators::validate_annotation_text(xml, ctx);
  std::vector<validators::Finding> own;
  for (validators::Finding& f : all) {
    if (f.file == ctx.file) own.push_back(std::move(f));
  }
  return own;
}

// Whether `f` is what the queued finding `q` is about: the same code, on the same object where
// `q` named one.
bool same(const ReviewFinding& q, const validators::Finding& f) {
  return q.code == f.code && (!q.object || q.object == f.object);
}

}  // namespace

std::size_t ReviewImage::open() const {
  return static_cast<std::size_t>(std::count_if(
      findings.begin(), findings.end(), [](const ReviewFinding& f) { return !f.resolved; }));
}

ReviewQueue ReviewQueue::read(const fs::path& file, const Session& session) {
  return parse(read_file(file), file.string(), session);
}

ReviewQueue ReviewQueue::parse(const std::string& text, const std::string& name,
                               const Session& session) {
  const json top = parse_json(text, name);
  if (!top.is_object() || !top.contains("findings")) {
    throw ParseError(name, 0, 0,
                     "not a findings file: expected an object with \"findings\" (what vmrd "
                     "validate --json prints)");
  }
  const json& list = top["findings"];
  if (!list.is_array()) throw ParseError(name, 0, 0, "\"findings\" is not an array");
  ReviewQueue queue;
  std::map<std::size_t, ReviewImage> by_position;
  LeftOut not_annotation, unknown_image, not_rechecked;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Entry e = read_entry(list[k], "findings[" + std::to_string(k) + "]", name);
    const std::optional<std::string> id = annotation_id(e.file);
    if (!id) {
      not_annotation.add(e.file);
      continue;
    }
    const std::optional<std::size_t> position = session.find(*id);
    if (!position) {
      unknown_image.add(*id);
      continue;
    }
    if (!rechecked(e.code, e.line)) {
      not_rechecked.add(e.code);
      continue;
    }
    ReviewImage& image = by_position[*position];
    image.id = *id;
    image.position = *position;
    image.findings.push_back({e.code, e.severity, e.object, e.line, e.message, false, false});
  }
  for (auto& [position, image] : by_position) queue.images_.push_back(std::move(image));
  if (not_annotation.count) {
    queue.notes_.push_back(
        note(name, not_annotation.count, "not on an annotation file", not_annotation.named));
  }
  if (unknown_image.count) {
    queue.notes_.push_back(
        note(name, unknown_image.count, "no such image in this dataset", unknown_image.named));
  }
  if (not_rechecked.count) {
    queue.notes_.push_back(note(name, not_rechecked.count,
                                "the annotator cannot change what they are about",
                                not_rechecked.named));
  }
  return queue;
}

const ReviewImage* ReviewQueue::find(const std::string& id) const {
  for (const ReviewImage& image : images_) {
    if (image.id == id) return &image;
  }
  return nullptr;
}

std::size_t ReviewQueue::open_count() const {
  std::size_t n = 0;
  for (const ReviewImage& image : images_) n += image.open();
  return n;
}

std::size_t ReviewQueue::resolved_count() const {
  std::size_t n = 0;
  for (const ReviewImage& image : images_) n += image.findings.size() - image.open();
  return n;
}

std::size_t ReviewQueue::images_open() const {
  return static_cast<std::size_t>(std::count_if(images_.begin(), images_.end(),
                                                [](const ReviewImage& i) { return i.open() > 0; }));
}

std::vector<ReviewFinding> ReviewQueue::open_findings(const std::string& id) const {
  std::vector<ReviewFinding> out;
  if (const ReviewImage* image = find(id)) {
    for (const ReviewFinding& f : image->findings) {
      if (!f.resolved) out.push_back(f);
    }
  }
  return out;
}

std::optional<std::size_t> ReviewQueue::first_open() const {
  for (const ReviewImage& image : images_) {
    if (image.open() > 0) return image.position;
  }
  return std::nullopt;
}

std::optional<std::size_t> ReviewQueue::next_open(const Session& session) const {
  for (const ReviewImage& image : images_) {
    if (image.position > session.position() && image.open() > 0) return image.position;
  }
  return std::nullopt;
}

std::optional<std::size_t> ReviewQueue::previous_open(const Session& session) const {
  for (auto it = images_.rbegin(); it != images_.rend(); ++it) {
    if (it->position < session.position() && it->open() > 0) return it->position;
  }
  return std::nullopt;
}

std::size_t ReviewQueue::recheck(const Session& session, const std::string& id) {
  const std::optional<std::size_t> position = session.find(id);
  if (!position) return 0;
  const std::optional<std::vector<validators::Finding>> now = check_saved(session, id);
  auto it = std::find_if(images_.begin(), images_.end(),
                         [&](const ReviewImage& i) { return i.id == id; });
  if (!now) return it == images_.end() ? 0 : it->open();
  if (it == images_.end()) {
    if (now->empty()) return 0;
    it = images_.insert(std::find_if(images_.begin(), images_.end(),
                                     [&](const ReviewImage& i) { return i.position > *position; }),
                        ReviewImage{id, *position, {}});
  }
  std::vector<bool> used(now->size(), false);
  for (ReviewFinding& q : it->findings) {
    bool found = false;
    std::size_t paired = now->size();
    for (std::size_t k = 0; k < now->size(); ++k) {
      if (!same(q, (*now)[k])) continue;
      found = true;
      if (!used[k]) {
        paired = k;
        break;
      }
    }
    q.resolved = !found;
    if (paired < now->size()) {
      used[paired] = true;
      q.message = (*now)[paired].message;
      q.line = (*now)[paired].line;
    }
  }
  for (const validators::Finding& f : *now) {
    const bool known = std::any_of(it->findings.begin(), it->findings.end(),
                                   [&](const ReviewFinding& q) { return same(q, f); });
    if (!known)
      it->findings.push_back({f.code, f.severity, f.object, f.line, f.message, false, true});
  }
  return it->open();
}

std::size_t save_and_recheck(Session& session, ReviewQueue* queue) {
  const std::vector<std::string> saved = session.modified_ids();
  const std::size_t written = session.save();
  if (queue) {
    for (const std::string& id : saved) queue->recheck(session, id);
  }
  return written;
}

std::string describe(const ReviewFinding& f) {
  return f.code + (f.object ? " object " + std::to_string(*f.object) : std::string()) + ": " +
         f.message;
}

std::string open_findings_line(const ReviewQueue& queue, const std::string& id) {
  const std::vector<ReviewFinding> open = queue.open_findings(id);
  std::string s = id + ": " + std::to_string(open.size()) + " open";
  for (std::size_t k = 0; k < open.size(); ++k) s += (k ? "; " : ": ") + describe(open[k]);
  return s;
}

std::vector<std::string> findings_lines(const ReviewQueue& queue, const std::string& id) {
  const ReviewImage* image = queue.find(id);
  if (!image || image->findings.empty()) return {id + ": no findings"};
  const std::size_t n = image->findings.size();
  std::vector<std::string> lines = {id + ": " + std::to_string(n) +
                                    (n == 1 ? " finding, " : " findings, ") +
                                    std::to_string(image->open()) + " open"};
  for (const ReviewFinding& f : image->findings) {
    lines.push_back(std::string("  ") + (f.resolved ? "resolved" : "open") +
                    (f.added ? " (new)" : "") + ": " + describe(f));
  }
  return lines;
}

}  // namespace vmrd::annotator

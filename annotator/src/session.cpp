#include "vmrd/annotator/session.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <system_error>
#include <utility>

#include "journal.hpp"
#include "session_files.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/image_header.hpp"
#include "vmrd/number.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::annotator {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// One undo (or redo) step: what turns the annotation back into what it was. An edit touches a
// few objects, so a step keeps the annotation without its objects, and only the objects between
// the longest common head and tail of the two object lists: undo costs memory in proportion to
// what changed, not to the size of the image (an image of 100,000 objects is 30 MB).
struct Change {
  Annotation header;            // the annotation's other fields, objects empty
  std::size_t head = 0;         // objects [0, head) are the same before and after
  std::size_t tail = 0;         // and so are the last `tail`
  std::vector<Object> objects;  // what stood between them
};

namespace {

std::string box_text(const Box& b) {
  return format_number(b.xmin) + " " + format_number(b.ymin) + " " + format_number(b.xmax) + " " +
         format_number(b.ymax);
}

void remove_value(std::vector<int>& list, int value) {
  list.erase(std::remove(list.begin(), list.end(), value), list.end());
}

void add_value(std::vector<int>& list, int value) {
  if (std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
}

bool lists(const std::vector<int>& list, int value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

// A path of support edges from `from` down to `to` (each element rests on the next), or empty.
std::vector<int> support_path(const Annotation& a, int from, int to) {
  std::map<int, std::vector<int>> supports;  // index -> what it rests on
  for (const auto& [parent, child] : support_edges(a)) supports[child].push_back(parent);
  std::map<int, int> came_from;
  std::vector<int> frontier{from};
  came_from[from] = from;
  while (!frontier.empty()) {
    std::vector<int> next;
    for (int node : frontier) {
      if (node == to) {
        std::vector<int> path{to};
        while (path.back() != from) path.push_back(came_from[path.back()]);
        std::reverse(path.begin(), path.end());
        return path;
      }
      for (int s : supports[node]) {
        if (came_from.emplace(s, node).second) next.push_back(s);
      }
    }
    frontier = std::move(next);
  }
  return {};
}

// An annotation without its objects: what an undo step keeps besides the objects that changed.
Annotation without_objects(Annotation& a) {
  std::vector<Object> objects = std::move(a.objects);
  a.objects.clear();
  Annotation header = a;
  a.objects = std::move(objects);
  return header;
}

template <typename It>
std::vector<Object> take(It first, It last) {
  return {std::make_move_iterator(first), std::make_move_iterator(last)};
}

// The change that turns `after` back into `before`, taking what it needs from `before` (which
// the caller then replaces with `after`).
Change change_back(Annotation& before, const Annotation& after) {
  const std::vector<Object>& a = before.objects;
  const std::vector<Object>& b = after.objects;
  const std::size_t shorter = std::min(a.size(), b.size());
  Change c;
  while (c.head < shorter && a[c.head] == b[c.head]) ++c.head;
  while (c.tail < shorter - c.head && a[a.size() - 1 - c.tail] == b[b.size() - 1 - c.tail]) {
    ++c.tail;
  }
  c.objects = take(before.objects.begin() + static_cast<std::ptrdiff_t>(c.head),
                   before.objects.end() - static_cast<std::ptrdiff_t>(c.tail));
  c.header = without_objects(before);
  return c;
}

// Applies `c` to `a`; returns the change that undoes it.
Change apply_change(Annotation& a, Change c) {
  Change back;
  back.header = without_objects(a);
  back.head = c.head;
  back.tail = c.tail;
  std::vector<Object>& objects = a.objects;
  const auto first = objects.begin() + static_cast<std::ptrdiff_t>(c.head);
  const auto last = objects.end() - static_cast<std::ptrdiff_t>(c.tail);
  back.objects = take(first, last);
  const auto at = objects.erase(first, last);
  objects.insert(at, std::make_move_iterator(c.objects.begin()),
                 std::make_move_iterator(c.objects.end()));
  std::vector<Object> kept = std::move(objects);
  a = std::move(c.header);
  a.objects = std::move(kept);
  return back;
}

}  // namespace

struct ImageState {
  bool has_file = false;
  Annotation saved;    // as on disk, or the fresh annotation when there is no file
  Annotation current;  // what the user sees
  std::vector<Change> undo, redo;
  bool journal_pending = false;  // changed since last journalled
  Clock::time_point changed_at{};
};

struct Session::Impl {
  std::unique_ptr<SessionLock> lock;  // first: released last
  fs::path root;
  SessionOptions options;
  std::vector<std::string> ids;
  std::vector<std::string> skipped_images;
  std::size_t position = 0;
  std::map<std::string, ImageState> states;  // the images visited
  std::vector<std::string> classes, saved_classes;
  bool class_file = false;
  bool classes_pending = false;  // classes changed since last journalled
  std::vector<RecoveredImage> recovery;
  std::vector<std::string> recovered_classes;
  bool has_recovered_classes = false;
  std::unique_ptr<Journal> journal;
  std::function<void()> changed;
  bool closed = false;

  void notify() const {
    if (changed) changed();
  }

  const std::string& id() const { return ids[position]; }

  fs::path image_file(const std::string& id) const { return image_path(root, id); }

  Annotation fresh_annotation(const std::string& id) const {
    Annotation a;
    const fs::path image = image_file(id);
    a.filename = image.filename().string();
    std::error_code ec;
    if (fs::exists(image, ec)) {
      const ImageHeader h = read_image_header(image);
      a.size.width = h.width;
      a.size.height = h.height;
      a.size.depth = h.channels > 0 ? h.channels : 3;
    }
    return a;
  }

  ImageState& state(const std::string& id) {
    auto it = states.find(id);
    if (it != states.end()) return it->second;
    ImageState s;
    const fs::path file = annotation_path(root, id);
    std::error_code ec;
    s.has_file = fs::exists(file, ec);
    s.saved = s.has_file ? read_annotation(file) : fresh_annotation(id);
    s.current = s.saved;
    return states.emplace(id, std::move(s)).first->second;
  }

  ImageState& current() { return state(id()); }

  void refuse_while_recovering() const {
    if (closed) throw Refused("the session has ended");
    if (recovery.empty() && !has_recovered_classes) return;
    throw Refused("the recovery journal holds unsaved edits of an earlier session (" +
                  std::to_string(recovery.size()) + " images): restore or discard them first");
  }

  // Applies one edit to the current image as one undo step. `edit` throws Refused (nothing
  // changes) or modifies its argument.
  template <typename Edit>
  void apply(Edit&& edit) {
    refuse_while_recovering();
    ImageState& s = current();
    Annotation next = s.current;
    edit(next);
    if (next == s.current) return;
    s.undo.push_back(change_back(s.current, next));
    s.current = std::move(next);
    s.redo.clear();
    touched(s);
  }

  void touched(ImageState& s) {
    if (!s.journal_pending) s.changed_at = Clock::now();
    s.journal_pending = true;
    if (options.autosave_interval.count() == 0) journal_all();
    notify();
  }

  Object& object(Annotation& a, int index) {
    Object* o = a.find(index);
    if (!o) throw Refused("no object has index " + std::to_string(index) + " in " + id());
    return *o;
  }

  void check_box(const Annotation& a, const Box& b, const std::string& what) const {
    for (double v : {b.xmin, b.ymin, b.xmax, b.ymax}) {
      if (!std::isfinite(v)) throw Refused(what + ": coordinates must be finite numbers");
    }
    if (b.xmin > b.xmax || b.ymin > b.ymax) {
      throw Refused(what + ": box " + box_text(b) + " has xmin > xmax or ymin > ymax");
    }
    const int w = a.size.width, h = a.size.height;
    if (w > 0 && h > 0 && (b.xmin < 1 || b.ymin < 1 || b.xmax > w || b.ymax > h)) {
      throw Refused(what + ": box " + box_text(b) + " is outside the image (x 1.." +
                    std::to_string(w) + ", y 1.." + std::to_string(h) + ")");
    }
  }

  std::string class_name(const std::string& name) const {
    const int k = class_position(classes, name);
    if (k < 0) {
      throw Refused("\"" + name + "\" is not in the class list (" + std::to_string(classes.size()) +
                    " classes); add it to the list first");
    }
    return classes[static_cast<std::size_t>(k)];
  }

  bool classes_modified() const { return classes != saved_classes; }

  void journal_all() {
    if (!journal || !journal->enabled()) {
      for (auto& [id, s] : states) s.journal_pending = false;
      classes_pending = false;
      return;
    }
    for (auto& [image, s] : states) {
      if (!s.journal_pending) continue;
      if (s.current != s.saved) {
        journal->write(image, s.current);
      } else {
        journal->remove(image);
      }
      s.journal_pending = false;
    }
    if (classes_pending) {
      if (classes_modified()) {
        journal->write_classes(classes);
      } else {
        journal->remove_classes();
      }
      classes_pending = false;
    }
  }

  bool journal_due() const {
    const auto now = Clock::now();
    for (const auto& [image, s] : states) {
      if (s.journal_pending && now - s.changed_at >= options.autosave_interval) return true;
    }
    return classes_pending;
  }

  void switch_to(std::size_t i) {
    if (i == position) return;
    journal_all();
    position = i;
    notify();
  }
};

Session::Session(const fs::path& root, SessionOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.root = root;
  m.options = options;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw std::runtime_error(root.string() + ": not a folder");
  const fs::path annotations = root / "Annotations", images = root / "JPEGImages";
  const bool has_annotations = fs::is_directory(annotations, ec);
  const bool has_images = fs::is_directory(images, ec);
  if (!has_annotations && !has_images) {
    throw std::runtime_error(root.string() + ": has neither Annotations/ nor JPEGImages/");
  }
  // The lock before anything else: no file is read, and none removed, before this session is
  // the only one; then what dead sessions left of their saves (session_files.hpp).
  m.lock = std::make_unique<SessionLock>(root);
  remove_dead_session_saves(root);
  remove_dead_session_saves(annotations);
  std::set<std::string> ids;
  if (has_annotations) {
    for (const auto& entry : fs::directory_iterator(annotations, ec)) {
      const fs::path& p = entry.path();
      if (p.extension() == ".xml" && p.filename().string()[0] != '.') ids.insert(p.stem().string());
    }
  }
  if (has_images) {
    // The images the rest of the toolkit reads (image_id: JPEGImages/<id>.jpg); the others are
    // named in skipped_images(), hidden files (temporaries) aside.
    for (const auto& entry : fs::directory_iterator(images, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.empty() || name[0] == '.') continue;
      std::error_code type;
      const bool folder = entry.is_directory(type);
      const std::optional<std::string> id = image_id(name);
      if (id && !folder) {
        ids.insert(*id);
      } else {
        m.skipped_images.push_back(folder ? name + "/" : name);
      }
    }
    std::sort(m.skipped_images.begin(), m.skipped_images.end());
  }
  m.classes = load_class_list(root, &m.class_file);
  m.saved_classes = m.classes;

  m.journal = std::make_unique<Journal>(root, options.journal);
  for (const std::string& id : m.journal->ids()) {
    Annotation journalled = m.journal->read(id);
    ids.insert(id);
    const fs::path file = annotation_path(root, id);
    const bool had_file = fs::exists(file, ec);
    ImageState state;  // read now: kept, so that a restore does not read it again
    state.has_file = had_file;
    state.saved = had_file ? read_annotation(file) : m.fresh_annotation(id);
    state.current = state.saved;
    const bool same = journalled == state.saved;
    m.states.emplace(id, std::move(state));
    if (same) {
      m.journal->remove(id);  // saved after it was journalled: nothing to recover
      continue;
    }
    m.recovery.push_back({id, m.journal->file(id), std::move(journalled), had_file});
  }
  if (m.journal->has_classes()) {
    m.recovered_classes = m.journal->read_classes();
    if (m.recovered_classes == m.classes) {
      m.journal->remove_classes();
    } else {
      m.has_recovered_classes = true;
    }
  }
  m.ids.assign(ids.begin(), ids.end());
  if (m.ids.empty()) {
    throw std::runtime_error(root.string() + ": no images (JPEGImages/*.jpg) and no annotations");
  }
}

const std::vector<std::string>& Session::skipped_images() const {
  return impl_->skipped_images;
}

Session::~Session() {
  if (impl_ && !impl_->closed) {
    try {
      close(false);
    } catch (...) {  // a destructor must not throw; the journal keeps what it had
    }
  }
}

Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

const fs::path& Session::root() const {
  return impl_->root;
}

std::size_t Session::size() const {
  return impl_->ids.size();
}

const std::string& Session::id(std::size_t i) const {
  return impl_->ids.at(i);
}

std::size_t Session::position() const {
  return impl_->position;
}

const std::string& Session::current_id() const {
  return impl_->id();
}

std::optional<std::size_t> Session::find(const std::string& id) const {
  const auto& ids = impl_->ids;
  auto it = std::lower_bound(ids.begin(), ids.end(), id);
  if (it == ids.end() || *it != id) return std::nullopt;
  return static_cast<std::size_t>(it - ids.begin());
}

void Session::go_to(std::size_t i) {
  if (i >= size()) {
    throw Refused("there is no image " + std::to_string(i + 1) + " (the dataset has " +
                  std::to_string(size()) + ")");
  }
  impl_->switch_to(i);
}

void Session::go_to(const std::string& id) {
  const auto i = find(id);
  if (!i) throw Refused("no image has the id \"" + id + "\"");
  impl_->switch_to(*i);
}

void Session::next() {
  if (impl_->position + 1 >= size()) throw Refused("already at the last image");
  impl_->switch_to(impl_->position + 1);
}

void Session::prev() {
  if (impl_->position == 0) throw Refused("already at the first image");
  impl_->switch_to(impl_->position - 1);
}

fs::path Session::image_file() const {
  return impl_->image_file(impl_->id());
}

const Annotation& Session::annotation() const {
  return impl_->current().current;
}

const std::vector<std::string>& Session::classes() const {
  return impl_->classes;
}

bool Session::classes_changed() const {
  return impl_->classes_modified();
}

void Session::add_class(const std::string& name) {
  Impl& m = *impl_;
  m.refuse_while_recovering();
  const std::string key = class_key(name);
  if (key.empty()) throw Refused("a class needs a name");
  if (name.find('\n') != std::string::npos || name.find('\r') != std::string::npos) {
    throw Refused("a class name cannot hold a line break");
  }
  const int k = class_position(m.classes, name);
  if (k >= 0) {
    throw Refused("\"" + m.classes[static_cast<std::size_t>(k)] +
                  "\" is already in the class list");
  }
  // Trimmed, as class_key compares; the spelling otherwise as given.
  const std::size_t a = name.find_first_not_of(" \t"), b = name.find_last_not_of(" \t");
  m.classes.push_back(name.substr(a, b - a + 1));
  m.classes_pending = true;
  if (m.options.autosave_interval.count() == 0) m.journal_all();
  m.notify();
}

int Session::add_box(const std::string& class_name, const Box& box) {
  Impl& m = *impl_;
  int index = 0;
  m.apply([&](Annotation& a) {
    const std::string name = m.class_name(class_name);
    m.check_box(a, box, "new box");
    for (const Object& o : a.objects) index = std::max(index, o.index);
    ++index;
    Object o;
    o.name = name;
    o.box = box;
    o.index = index;
    a.objects.push_back(std::move(o));
  });
  return index;
}

void Session::set_class(int index, const std::string& class_name) {
  Impl& m = *impl_;
  m.apply([&](Annotation& a) {
    Object& o = m.object(a, index);
    o.name = m.class_name(class_name);
  });
}

void Session::move(int index, double dx, double dy) {
  Impl& m = *impl_;
  m.apply([&](Annotation& a) {
    Object& o = m.object(a, index);
    Box b = o.box;
    b.xmin += dx;
    b.xmax += dx;
    b.ymin += dy;
    b.ymax += dy;
    m.check_box(
        a, b,
        "moving " + std::to_string(index) + " by " + format_number(dx) + " " + format_number(dy));
    o.box = b;
  });
}

void Session::resize(int index, const Box& box) {
  Impl& m = *impl_;
  m.apply([&](Annotation& a) {
    Object& o = m.object(a, index);
    m.check_box(a, box, "resizing " + std::to_string(index));
    o.box = box;
  });
}

void Session::remove(int index) {
  Impl& m = *impl_;
  m.apply([&](Annotation& a) {
    m.object(a, index);
    a.objects.erase(std::find_if(a.objects.begin(), a.objects.end(),
                                 [&](const Object& o) { return o.index == index; }));
    for (Object& o : a.objects) {
      remove_value(o.parents, index);
      remove_value(o.children, index);
    }
  });
}

void Session::link(int child, int parent) {
  Impl& m = *impl_;
  m.apply([&](Annotation& a) {
    m.object(a, child);
    m.object(a, parent);
    if (child == parent) throw Refused("an object cannot rest on itself");
    if (lists(a.find(child)->parents, parent) && lists(a.find(parent)->children, child)) {
      throw Refused(std::to_string(child) + " already rests on " + std::to_string(parent));
    }
    const std::vector<int> path = support_path(a, parent, child);
    if (!path.empty()) {
      std::vector<int> cycle{child};
      cycle.insert(cycle.end(), path.begin(), path.end() - 1);
      throw Refused(std::to_string(child) + " cannot rest on " + std::to_string(parent) +
                    ": that would make the cycle " + format_cycle(cycle));
    }
    add_value(a.find(child)->parents, parent);
    add_value(a.find(parent)->children, child);
  });
}

void Session::unlink(int child, int parent) {
  Impl& m = *impl_;
  m.apply([&](Annotation& a) {
    m.object(a, child);
    m.object(a, parent);
    if (!lists(a.find(child)->parents, parent) && !lists(a.find(parent)->children, child)) {
      throw Refused(std::to_string(child) + " does not rest on " + std::to_string(parent));
    }
    remove_value(a.find(child)->parents, parent);
    remove_value(a.find(parent)->children, child);
  });
}

void Session::set_verified(bool verified) {
  impl_->apply([&](Annotation& a) {
    auto it = std::find_if(a.attributes.begin(), a.attributes.end(),
                           [](const auto& kv) { return kv.first == "verified"; });
    if (verified) {
      if (it == a.attributes.end()) {
        a.attributes.emplace_back("verified", "yes");
      } else {
        it->second = "yes";
      }
    } else if (it != a.attributes.end()) {
      a.attributes.erase(it);
    }
  });
}

void Session::set_difficult(int index, bool difficult) {
  Impl& m = *impl_;
  m.apply([&](Annotation& a) { m.object(a, index).difficult = difficult; });
}

void Session::set_truncated(int index, bool truncated) {
  Impl& m = *impl_;
  m.apply([&](Annotation& a) { m.object(a, index).truncated = truncated ? 1 : 0; });
}

int Session::duplicate(int index) {
  Impl& m = *impl_;
  int copy = 0;
  m.apply([&](Annotation& a) {
    Object o = m.object(a, index);
    // kDuplicateOffset down and right, less where the image ends (a copy of a box that reaches
    // the image's right and bottom edges lies on it).
    const auto shift = [](double high, int size) {
      const double room = size > 0 ? size - high : kDuplicateOffset;
      return std::clamp(room, 0.0, kDuplicateOffset);
    };
    const double dx = shift(o.box.xmax, a.size.width), dy = shift(o.box.ymax, a.size.height);
    o.box = Box{o.box.xmin + dx, o.box.ymin + dy, o.box.xmax + dx, o.box.ymax + dy};
    for (const Object& other : a.objects) copy = std::max(copy, other.index);
    o.index = ++copy;
    o.parents.clear();
    o.children.clear();
    a.objects.push_back(std::move(o));
  });
  return copy;
}

std::vector<int> Session::copy_previous() {
  Impl& m = *impl_;
  if (m.position == 0) throw Refused("no previous image: " + m.id() + " is the first");
  const std::string& from = m.ids[m.position - 1];
  const Annotation previous = m.state(from).current;
  if (previous.objects.empty()) throw Refused("the previous image " + from + " has no objects");
  std::vector<int> added;
  m.apply([&](Annotation& a) {
    added.clear();
    int next = 0;
    for (const Object& o : a.objects) next = std::max(next, o.index);
    std::map<int, int> renamed;  // the previous image's index -> the copy's
    for (const Object& o : previous.objects) renamed.emplace(o.index, ++next);
    const int w = a.size.width, h = a.size.height;
    for (const Object& o : previous.objects) {
      Object c = o;
      c.index = renamed.at(o.index);
      if (w > 0 && h > 0) {  // an image of another size: the boxes cut to it
        c.box = Box{std::max(1.0, o.box.xmin), std::max(1.0, o.box.ymin),
                    std::min<double>(w, o.box.xmax), std::min<double>(h, o.box.ymax)};
        if (c.box.xmin > c.box.xmax || c.box.ymin > c.box.ymax)
          throw Refused("object " + std::to_string(o.index) + " of " + from + " (" +
                        box_text(o.box) + ") lies outside this image (x 1.." + std::to_string(w) +
                        ", y 1.." + std::to_string(h) + ")");
      }
      for (auto* list : {&c.parents, &c.children}) {
        std::vector<int> kept;
        for (int k : *list)
          if (renamed.count(k)) kept.push_back(renamed.at(k));
        *list = kept;
      }
      added.push_back(c.index);
      a.objects.push_back(std::move(c));
    }
  });
  return added;
}

std::optional<std::size_t> Session::next_unverified() const {
  Impl& m = *impl_;
  for (std::size_t i = m.position + 1; i < m.ids.size(); ++i) {
    const Annotation& a = m.state(m.ids[i]).current;
    const auto it = std::find_if(a.attributes.begin(), a.attributes.end(),
                                 [](const auto& kv) { return kv.first == "verified"; });
    if (it == a.attributes.end() || it->second != "yes") return i;
  }
  return std::nullopt;
}

bool Session::verified() const {
  for (const auto& [name, value] : annotation().attributes) {
    if (name == "verified") return value == "yes";
  }
  return false;
}

bool Session::can_undo() const {
  return !impl_->current().undo.empty();
}

bool Session::can_redo() const {
  return !impl_->current().redo.empty();
}

void Session::undo() {
  Impl& m = *impl_;
  m.refuse_while_recovering();
  ImageState& s = m.current();
  if (s.undo.empty()) throw Refused("nothing to undo in " + m.id());
  Change back = std::move(s.undo.back());
  s.undo.pop_back();
  s.redo.push_back(apply_change(s.current, std::move(back)));
  m.touched(s);
}

void Session::redo() {
  Impl& m = *impl_;
  m.refuse_while_recovering();
  ImageState& s = m.current();
  if (s.redo.empty()) throw Refused("nothing to redo in " + m.id());
  Change forward = std::move(s.redo.back());
  s.redo.pop_back();
  s.undo.push_back(apply_change(s.current, std::move(forward)));
  m.touched(s);
}

bool Session::modified() const {
  const ImageState& s = impl_->current();
  return s.current != s.saved;
}

std::vector<std::string> Session::modified_ids() const {
  std::vector<std::string> out;
  for (const auto& [id, s] : impl_->states) {
    if (s.current != s.saved) out.push_back(id);
  }
  return out;  // std::map: sorted
}

std::size_t Session::save() {
  Impl& m = *impl_;
  m.refuse_while_recovering();
  std::size_t written = 0;
  if (m.classes_modified()) {
    std::string text;
    for (const std::string& c : m.classes) text += c + "\n";
    save_file(m.root / "classes.txt", text);
    m.saved_classes = m.classes;
    m.class_file = true;
    m.journal->remove_classes();
    m.classes_pending = false;
  }
  for (auto& [id, s] : m.states) {
    if (s.current == s.saved) continue;
    const fs::path file = annotation_path(m.root, id);
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    // The file first, then the journal entry: a crash in between leaves an entry equal to the
    // file, which the next session drops.
    save_file(file, format_annotation(s.current));
    m.journal->remove(id);
    s.saved = s.current;
    s.has_file = true;
    s.journal_pending = false;
    ++written;
  }
  m.notify();
  return written;
}

void Session::write_journal() {
  impl_->journal_all();
}

bool Session::tick() {
  Impl& m = *impl_;
  if (!m.journal_due()) return false;
  m.journal_all();
  return true;
}

void Session::close(bool discard) {
  Impl& m = *impl_;
  if (m.closed) return;
  if (discard) {
    for (auto& [id, s] : m.states) {
      if (s.current != s.saved) m.journal->remove(id);
      s.current = s.saved;
      s.journal_pending = false;
    }
    if (m.classes_modified()) m.journal->remove_classes();
    m.classes = m.saved_classes;
  } else if (m.recovery.empty() && !m.has_recovered_classes) {
    m.journal_all();
  }
  m.closed = true;
  m.journal.reset();
  m.lock.reset();  // the next session may open the dataset
}

const std::vector<RecoveredImage>& Session::recovery() const {
  return impl_->recovery;
}

void Session::restore() {
  Impl& m = *impl_;
  std::vector<RecoveredImage> recovered = std::move(m.recovery);
  m.recovery.clear();
  if (m.has_recovered_classes) {
    m.classes = m.recovered_classes;
    m.has_recovered_classes = false;
  }
  for (RecoveredImage& r : recovered) {
    ImageState& s = m.state(r.id);
    s.undo.push_back(change_back(s.current, r.annotation));
    s.current = std::move(r.annotation);
    s.redo.clear();
    s.journal_pending = false;  // the journal already holds it
  }
  m.notify();
}

void Session::discard() {
  Impl& m = *impl_;
  if (m.closed) throw Refused("the session has ended");
  for (const RecoveredImage& r : m.recovery) m.journal->remove(r.id);
  m.recovery.clear();
  if (m.has_recovered_classes) m.journal->remove_classes();
  m.has_recovered_classes = false;
  m.notify();
}

void Session::export_tensors(const fs::path& output, int size, bool force) {
  Impl& m = *impl_;
  const std::vector<std::string> unsaved = modified_ids();
  if (!unsaved.empty() || m.classes_modified()) {
    throw Refused("save first: " + std::to_string(unsaved.size()) + " images have unsaved changes" +
                  (m.classes_modified() ? std::string(", and the class list") : std::string()));
  }
  TensorExportOptions options;
  options.size = size;
  options.force = force;
  try {
    vmrd::export_tensors(m.root, output, options);
  } catch (const std::exception& e) {
    throw Refused(std::string("export: ") + e.what());
  }
}

void Session::on_change(std::function<void()> callback) {
  impl_->changed = std::move(callback);
}

std::string skipped_images_note(const Session& session) {
  const std::vector<std::string>& skipped = session.skipped_images();
  if (skipped.empty()) return {};
  std::string out = std::to_string(skipped.size()) + (skipped.size() == 1 ? " image" : " images") +
                    " skipped: only JPEGImages/<id>.jpg are read (";
  for (std::size_t k = 0; k < skipped.size() && k < 10; ++k) out += (k ? ", " : "") + skipped[k];
  if (skipped.size() > 10) out += ", ...";
  return out + ")";
}

}  // namespace vmrd::annotator

// The annotator's window. One loop: draw when something changed, wait up to 30 ms for input,
// give the session its tick (autosave). Input goes through one dispatcher, whatever the mode, so
// that prompts, modes and the key map cannot disagree.
//
// Keys: OpenCV's Qt backend drops keys pressed with Ctrl, and keeps only the last of several keys
// that arrive between two waitKeyEx calls (measured: see keymap.cpp). With VMRD_QT_KEYS (the
// build found Qt's headers) the window therefore takes every key press from Qt itself, through
// an event filter on the application, in order, and turns it into the codes of keymap.hpp.
// Without it, the codes of cv::waitKeyEx are used as they come (GTK gives Ctrl in them).
#include "vmrd/annotator/window.hpp"

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <utility>
#include <vector>

#include "vmrd/annotator/canvas.hpp"
#include "vmrd/annotator/keymap.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/error.hpp"

#include "window_input.hpp"
#include "window_labeling.hpp"
#include "window_model.hpp"

#if defined(VMRD_QT_KEYS)
#include <QtCore/QCoreApplication>
#endif

namespace vmrd::annotator {

namespace {

namespace fs = std::filesystem;
using window_detail::Input;
using window_detail::InputQueue;
using window_detail::ModelPanel;
using window_detail::QuickLabel;
using window_detail::Said;
#if defined(VMRD_QT_KEYS)
using window_detail::KeyCapture;
#endif

constexpr int kWaitMs = 30;
constexpr int kHitTolerance = 6;  // canvas pixels
constexpr int kHandleTolerance = 6;
constexpr int kDragThreshold = 3;  // canvas pixels before a press becomes a drag
constexpr int kMinBoxPixels = 3;   // a drawn box smaller than this on the canvas is a click

enum class Mode { select, draw, link_a, link_b };

enum class Drag { none, pending, draw, move, resize };

enum class PromptKind {
  none,
  recovery,
  class_for_new_box,
  class_for_selected,
  new_class,
  quit,
  overwrite_export,
  go_to
};

struct Prompt {
  PromptKind kind = PromptKind::none;
  std::string typed;
  std::size_t choice = 0;
};

class Window {
 public:
  Window(Session& session, const WindowOptions& options)
      : session_(session),
        options_(options),
        model_(session, options.proposals, options.disagreements),
        quick_(session, options.hotlist) {}

  int run();

 private:
  // Input.
  void on_mouse(int event, int x, int y);
  void on_key(int key);
  void on_prompt_key(int key);
  bool complete_prompt(bool classes);
  void on_action(Action action);
  void on_keyed_action(Action action, int key);
  void add_drawn_box(const std::string& class_name);
  void press(int x, int y);
  void move_pointer(int x, int y);
  void release(int x, int y);

  // State.
  void load_current();
  const Annotation* annotation();
  void redraw();
  void message(std::string text, bool error = false);
  void say(const Said& said) { message(said.text, said.error); }
  template <typename F>
  bool attempt(F&& f);
  void clear_selection();
  void start_prompt(PromptKind kind, std::string initial_class = {});
  std::vector<std::string> candidates() const {
    return window_detail::class_candidates(session_.classes(), prompt_.typed);
  }
  std::string prompt_text() const;
  void take_screenshot();
  void save_all();  // Ctrl+S
  void do_export(bool force);
  // Review queue (WindowOptions::review).
  void next_finding();
  void show_findings();
  std::string review_counts() const { return window_detail::review_counts(options_.review); }
  fs::path export_path() const { return session_.root() / "all.h5"; }

  Session& session_;
  const WindowOptions& options_;
  ModelPanel model_;
  QuickLabel quick_;
  InputQueue inputs_;
  Canvas canvas_;
  CanvasState state_;
  cv::Mat shown_;
  std::string shown_id_;
  bool have_image_ = false;
  std::string title_;
  bool dirty_ = true;
  bool running_ = true;

  Mode mode_ = Mode::select;
  Prompt prompt_;
  std::optional<Box> pending_box_;  // drawn, waiting for its class

  Drag drag_ = Drag::none;
  Drag drag_kind_ = Drag::none;  // what a pending drag becomes
  cv::Point press_at_;           // canvas pixels
  Point press_image_;            // image pixel under the press
  Handle handle_ = Handle::none;
  Box drag_original_;
  std::optional<Box> drag_preview_;
};

template <typename F>
bool Window::attempt(F&& f) {
  try {
    f();
    return true;
  } catch (const Refused& e) {
    message(e.what(), true);
  } catch (const ParseError& e) {
    message(e.what(), true);
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
  return false;
}

void Window::message(std::string text, bool error) {
  if (options_.log && !text.empty()) options_.log(text);
  state_.message = std::move(text);
  state_.message_is_error = error;
  dirty_ = true;
}

const Annotation* Window::annotation() {
  try {
    return &session_.annotation();
  } catch (const std::exception&) {
    return nullptr;  // load_current has shown why
  }
}

void Window::load_current() {
  shown_id_ = session_.current_id();
  clear_selection();
  mode_ = Mode::select;
  drag_ = Drag::none;
  int width = 640, height = 480;
  if (const Annotation* a = nullptr; attempt([&] { a = &session_.annotation(); }) && a) {
    if (a->size.width > 0 && a->size.height > 0) {
      width = a->size.width;
      height = a->size.height;
    }
  }
  const fs::path file = session_.image_file();
  cv::Mat image;
  std::error_code ec;
  if (fs::exists(file, ec)) image = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (image.empty()) {
    canvas_.set_blank(width, height, options_.max_width, options_.max_height);
    message("no image to show: " + file.string() +
                (ec || !fs::exists(file, ec) ? " does not exist" : " cannot be read"),
            true);
  } else {
    canvas_.set_image(image, options_.max_width, options_.max_height);
    show_findings();
    if (const Said said = model_.on_image(); !said.text.empty()) say(said);
  }
  dirty_ = true;
}

void Window::clear_selection() {
  state_.selected.reset();
  state_.selected_link.reset();
  state_.link_from.reset();
  model_.clear_selection();
  dirty_ = true;
}

void Window::redraw() {
  if (session_.current_id() != shown_id_) load_current();
  const Annotation* current = annotation();
  static const Annotation empty;
  Annotation preview;
  if (current && state_.selected && drag_preview_) {
    preview = *current;
    if (Object* o = preview.find(*state_.selected)) o->box = *drag_preview_;
    current = &preview;
  }
  // Forget a selection that an undo or a removal took away.
  if (current && state_.selected && !current->find(*state_.selected)) state_.selected.reset();
  state_.position = session_.position();
  state_.count = session_.size();
  state_.id = session_.current_id();
  state_.modified = session_.modified();
  state_.verified = current && session_.verified();
  state_.flagged.clear();
  state_.review.clear();
  if (options_.review && options_.review->find(state_.id)) {
    const std::vector<ReviewFinding> open = options_.review->open_findings(state_.id);
    for (const ReviewFinding& f : open) {
      if (f.object) state_.flagged.push_back(*f.object);
    }
    state_.review = open.empty() ? "findings resolved"
                                 : std::to_string(open.size()) + " open finding(s) (f: next)";
  }
  model_.fill(state_);
  switch (mode_) {
    case Mode::select:
      state_.mode = "select";
      break;
    case Mode::draw:
      state_.mode = "draw a box";
      break;
    case Mode::link_a:
      state_.mode = "rests on: click A";
      break;
    case Mode::link_b:
      state_.mode = "rests on: click B";
      break;
  }
  if (const std::string quick = quick_.status(); !quick.empty()) state_.mode += "  " + quick;
  if (prompt_.kind != PromptKind::none) {
    state_.message = prompt_text();
    state_.message_is_error = false;
  }
  canvas_.draw(current ? *current : empty, session_.classes(), state_, shown_);
  cv::imshow(options_.title, shown_);
  std::string title = options_.title + " - " + state_.id + " (" +
                      std::to_string(state_.position + 1) + "/" + std::to_string(state_.count) +
                      ")" + (state_.modified ? " *" : "");
  if (title != title_) {
    cv::setWindowTitle(options_.title, title);
    title_ = std::move(title);
  }
  dirty_ = false;
}

// --- prompts ------------------------------------------------------------------------------------

void Window::start_prompt(PromptKind kind, std::string initial_class) {
  prompt_ = Prompt{kind, {}, 0};
  if (!initial_class.empty()) {
    const int p = class_position(session_.classes(), initial_class);
    if (p >= 0) prompt_.choice = static_cast<std::size_t>(p);
  }
  dirty_ = true;
}

std::string Window::prompt_text() const {
  switch (prompt_.kind) {
    case PromptKind::none:
      return {};
    case PromptKind::recovery:
      return "unsaved edits of " + std::to_string(session_.recovery().size()) +
             " image(s) from an earlier session (" + window_detail::join_ids(session_.recovery()) +
             "): y restore them, n discard them";
    case PromptKind::quit:
      return std::to_string(session_.modified_ids().size()) +
             " image(s) unsaved: y save and quit, n quit (edits kept in the recovery journal), "
             "Esc stay";
    case PromptKind::overwrite_export:
      return export_path().string() + " exists: y overwrite, n keep it";
    case PromptKind::new_class:
      return "new class: " + prompt_.typed + "_   (Enter: add, Esc: cancel)";
    case PromptKind::go_to: {
      const std::optional<std::string> id = complete_id(session_, prompt_.typed);
      return "go to image: " + prompt_.typed + "_  " + (id ? "[" + *id + "]" : "no id matches") +
             "   (Tab: complete, Enter: go, Esc: cancel)";
    }
    case PromptKind::class_for_new_box:
    case PromptKind::class_for_selected:
      return window_detail::class_prompt_text(candidates(), prompt_.typed, prompt_.choice);
  }
  return {};
}

void Window::on_prompt_key(int key) {
  const PromptKind kind = prompt_.kind;
  auto finish = [&] {
    if (kind == PromptKind::class_for_new_box) state_.rubber_band.reset();
    prompt_ = Prompt{};
    dirty_ = true;
  };
  if (kind == PromptKind::recovery) {
    if (key == 'y' || key == 'Y') {
      const std::size_t n = session_.recovery().size();
      finish();
      if (attempt([&] { session_.restore(); })) {
        message("restored the edits of " + std::to_string(n) + " image(s) (unsaved: Ctrl+S)");
      }
    } else if (key == 'n' || key == 'N') {
      finish();
      if (attempt([&] { session_.discard(); })) message("discarded the recovered edits");
    }
    return;
  }
  if (kind == PromptKind::quit) {
    if (key == 'y' || key == 'Y') {
      finish();
      if (attempt([&] { save_and_recheck(session_, options_.review); })) running_ = false;
    } else if (key == 'n' || key == 'N') {
      finish();
      running_ = false;
    } else if (key == keys::escape) {
      finish();
      message("");
    }
    return;
  }
  if (kind == PromptKind::overwrite_export) {
    finish();
    if (key == 'y' || key == 'Y') {
      do_export(true);
    } else {
      message("export cancelled");
    }
    return;
  }
  // Text prompts.
  if (key == keys::escape) {
    finish();
    if (kind == PromptKind::class_for_new_box) {
      pending_box_.reset();
      message("box dropped");
    } else {
      message("");
    }
    return;
  }
  if (key == keys::backspace) {
    if (!prompt_.typed.empty()) prompt_.typed.pop_back();
    prompt_.choice = 0;
    dirty_ = true;
    return;
  }
  const bool choosing =
      kind == PromptKind::class_for_new_box || kind == PromptKind::class_for_selected;
  if (key == keys::tab && (choosing || kind == PromptKind::go_to)) {
    if (complete_prompt(choosing) || !choosing) return;  // else Tab goes to the next match
  }
  if (choosing && (key == keys::left || key == keys::up || key == keys::right ||
                   key == keys::down || key == keys::tab)) {
    const std::size_t n = candidates().size();
    if (n > 0) {
      const bool back = key == keys::left || key == keys::up;
      prompt_.choice = (prompt_.choice % n + (back ? n - 1 : 1)) % n;
    }
    dirty_ = true;
    return;
  }
  if (key == keys::enter) {
    if (kind == PromptKind::new_class) {
      const std::string name = prompt_.typed;
      finish();
      if (attempt([&] { session_.add_class(name); })) {
        message("added the class \"" + name + "\" (written to classes.txt on save)");
      }
      return;
    }
    if (kind == PromptKind::go_to) {
      const std::string id = prompt_.typed;
      finish();
      say(quick_.jump(id));
      return;
    }
    const std::vector<std::string> list = candidates();
    if (list.empty()) {
      dirty_ = true;
      return;  // stay: nothing to accept
    }
    const std::string chosen = list[prompt_.choice % list.size()];
    finish();
    if (kind == PromptKind::class_for_new_box && pending_box_) {
      add_drawn_box(chosen);
    } else if (kind == PromptKind::class_for_selected && state_.selected) {
      const int index = *state_.selected;
      if (attempt([&] { session_.set_class(index, chosen); })) {
        quick_.used(chosen);
        message(std::to_string(index) + " is now " + chosen);
      }
    }
    return;
  }
  if (key >= 32 && key < 127) {
    prompt_.typed += static_cast<char>(key);
    prompt_.choice = 0;
    dirty_ = true;
  }
}

// Tab in the class or go-to prompt: the typed text completed to the first class (id) that starts
// with it; false when there is nothing more to complete.
bool Window::complete_prompt(bool classes) {
  const std::optional<std::string> done = classes
                                              ? complete_class(session_.classes(), prompt_.typed)
                                              : complete_id(session_, prompt_.typed);
  if (!done || (classes ? class_key(*done) == class_key(prompt_.typed) : *done == prompt_.typed)) {
    return false;
  }
  prompt_.typed = *done;  // completed: the candidate is now the first choice
  prompt_.choice = 0;
  dirty_ = true;
  return true;
}

// --- keys ---------------------------------------------------------------------------------------

void Window::on_key(int key) {
  if (key < 0) return;
  if (prompt_.kind != PromptKind::none) {
    on_prompt_key(key);
    return;
  }
  if (key == keys::escape) {
    if (state_.show_help) {
      state_.show_help = false;
    } else if (mode_ != Mode::select || drag_ != Drag::none) {
      mode_ = Mode::select;
      drag_ = Drag::none;
      drag_preview_.reset();
      state_.rubber_band.reset();
      state_.link_from.reset();
      message("");
    } else {
      clear_selection();
    }
    dirty_ = true;
    return;
  }
  if (key >= 'A' && key <= 'Z') key += 'a' - 'A';  // Caps Lock
  if (state_.selected && (key == keys::left || key == keys::right)) {
    on_keyed_action(Action::nudge, key);  // with a box selected, Left/Right nudge it
  } else if (const std::optional<Action> action = action_for_key(key)) {
    on_keyed_action(*action, key);
  } else if (key != keys::backspace) {
    message("no action on " + key_label(key) + " (h: help)");
  }
}

// The actions that need their key (nudge, hotlist), then the others.
void Window::on_keyed_action(Action action, int key) {
  if (action == Action::nudge) {
    if (!state_.selected) {
      message("select a box first (click it)", true);
    } else {
      say(quick_.nudge(*state_.selected, key));
    }
  } else if (action == Action::hotlist) {
    say(quick_.hotkey(key - '0', state_.selected));
  } else if (action == Action::jump) {
    start_prompt(PromptKind::go_to);
  } else {
    on_action(action);
  }
}

// A drawn box (pending_box_) gets `class_name`; the next boxes take it too (sticky class).
void Window::add_drawn_box(const std::string& class_name) {
  const Box box = *pending_box_;
  pending_box_.reset();
  state_.rubber_band.reset();
  int index = 0;
  if (attempt([&] { index = session_.add_box(class_name, box); })) {
    quick_.used(class_name);
    state_.selected = index;
    state_.selected_link.reset();
    message("added " + std::to_string(index) + " " + class_name);
  }
}

void Window::on_action(Action action) {
  const auto index_text = [&](int index) {
    const Annotation* a = annotation();
    const Object* o = a ? a->find(index) : nullptr;
    return std::to_string(index) + (o ? " " + o->name : std::string());
  };
  switch (action) {
    case Action::draw_box:
      mode_ = Mode::draw;
      clear_selection();
      message("drag on the image to draw a box (Esc: cancel)");
      break;
    case Action::previous_image:
      attempt([&] { session_.prev(); });
      break;
    case Action::next_image:
      attempt([&] { session_.next(); });
      break;
    case Action::delete_box:
      if (model_.has_selection()) {
        say(model_.reject());
      } else if (!state_.selected) {
        message("select a box first (click it)", true);
      } else {
        const int index = *state_.selected;
        const std::string what = index_text(index);
        if (attempt([&] { session_.remove(index); })) {
          state_.selected.reset();
          message("removed " + what);
        }
      }
      break;
    case Action::change_class:
      if (!state_.selected) {
        message("select a box first (click it)", true);
      } else if (const Annotation* a = annotation(); a && a->find(*state_.selected)) {
        start_prompt(PromptKind::class_for_selected, a->find(*state_.selected)->name);
      }
      break;
    case Action::add_class:
      start_prompt(PromptKind::new_class);
      break;
    case Action::nudge:
    case Action::hotlist:
    case Action::jump:
      break;  // on_keyed_action
    case Action::link:
      mode_ = Mode::link_a;
      clear_selection();
      message("rests on: click A, the object on top (Esc: cancel)");
      break;
    case Action::unlink:
      if (!state_.selected_link) {
        message("select a relation first (click its arrow)", true);
      } else {
        const auto [child, parent] = *state_.selected_link;
        const std::string what = index_text(child) + " no longer rests on " + index_text(parent);
        if (attempt([&] { session_.unlink(child, parent); })) {
          state_.selected_link.reset();
          message(what);
        }
      }
      break;
    case Action::undo:
      if (attempt([&] { session_.undo(); })) message("undone");
      break;
    case Action::redo:
      if (attempt([&] { session_.redo(); })) message("redone");
      break;
    case Action::save:
      save_all();
      break;
    case Action::toggle_verified: {
      const bool now = !session_.verified();
      if (attempt([&] { session_.set_verified(now); })) {
        message(now ? "marked verified" : "no longer marked verified");
      }
      break;
    }
    case Action::export_tensors:
      if (std::error_code ec; fs::exists(export_path(), ec)) {
        start_prompt(PromptKind::overwrite_export);
      } else {
        do_export(false);
      }
      break;
    case Action::screenshot:
      take_screenshot();
      break;
    case Action::next_finding:
      next_finding();
      break;
    case Action::next_proposal:
    case Action::accept_proposal:
    case Action::accept_all:
    case Action::next_disagreement:
      if (action == Action::next_proposal) state_.selected.reset(), state_.selected_link.reset();
      say(model_.act(action));
      break;
    case Action::help:
      state_.show_help = !state_.show_help;
      dirty_ = true;
      break;
    case Action::quit:
      if (!session_.modified_ids().empty() || session_.classes_changed()) {
        start_prompt(PromptKind::quit);
      } else {
        running_ = false;
      }
      break;
  }
}

void Window::save_all() {
  std::size_t written = 0;
  const bool classes = session_.classes_changed();
  if (attempt([&] { written = save_and_recheck(session_, options_.review); })) {
    message((written == 0 && !classes ? std::string("nothing to save")
                                      : "saved " + std::to_string(written) + " annotation file(s)" +
                                            (classes ? " and classes.txt" : "")) +
            review_counts());
  }
}

void Window::next_finding() {
  if (!options_.review) {
    message("no review queue (vmrd annotate ROOT --review FINDINGS.json)", true);
    return;
  }
  const std::optional<std::size_t> next = options_.review->next_open(session_);
  if (!next) {
    message("no image after " + session_.current_id() + " has open findings" + review_counts(),
            true);
    return;
  }
  attempt([&] { session_.go_to(*next); });  // redraw() loads it and shows its findings
}

// The current image's first open finding on the status line, and how many more there are.
void Window::show_findings() {
  if (!options_.review) return;
  const std::vector<ReviewFinding> open = options_.review->open_findings(session_.current_id());
  if (open.empty()) return;
  message(describe(open.front()) +
              (open.size() > 1 ? " (+" + std::to_string(open.size() - 1) + " more)" : ""),
          true);
}

void Window::do_export(bool force) {
  const fs::path out = export_path();
  message("exporting the training tensors to " + out.string() + " ...");
  redraw();
  cv::waitKey(1);
  if (attempt([&] { session_.export_tensors(out, 300, force); })) {
    message("wrote " + out.string());
  }
}

void Window::take_screenshot() {
  if (shown_.empty()) return;
  say(window_detail::write_screenshot(
      shown_, options_.screenshot_dir.empty() ? fs::current_path() : options_.screenshot_dir,
      session_.current_id()));
}

// --- mouse --------------------------------------------------------------------------------------

void Window::on_mouse(int event, int x, int y) {
  if (prompt_.kind != PromptKind::none) return;  // answer the prompt first
  switch (event) {
    case cv::EVENT_LBUTTONDOWN:
      press(x, y);
      break;
    case cv::EVENT_MOUSEMOVE:
      move_pointer(x, y);
      break;
    case cv::EVENT_LBUTTONUP:
      release(x, y);
      break;
    default:
      break;
  }
}

void Window::press(int x, int y) {
  const Viewport& v = canvas_.viewport();
  if (!v.contains(x, y)) return;
  const Annotation* a = annotation();
  if (!a) return;
  press_at_ = {x, y};
  press_image_ = v.to_image(x, y);
  drag_preview_.reset();
  switch (mode_) {
    case Mode::draw:
      drag_ = Drag::draw;
      state_.rubber_band = span_box(press_image_, press_image_);
      break;
    case Mode::link_a:
    case Mode::link_b: {
      const Hit hit = hit_box(*a, press_image_.x, press_image_.y);
      if (hit.kind != Hit::Kind::box) {
        message("click inside a box", true);
        break;
      }
      const Object* o = a->find(hit.index);
      if (mode_ == Mode::link_a) {
        state_.link_from = hit.index;
        mode_ = Mode::link_b;
        message("A = " + std::to_string(hit.index) + " " + o->name +
                ": now click B, the object it rests on");
      } else {
        const int child = *state_.link_from;
        const Object* c = a->find(child);
        const std::string what = std::to_string(child) + " " + (c ? c->name : "") + " rests on " +
                                 std::to_string(hit.index) + " " + o->name;
        state_.link_from.reset();
        mode_ = Mode::select;
        if (attempt([&] { session_.link(child, hit.index); })) {
          state_.selected.reset();
          state_.selected_link = std::pair{child, hit.index};
          message(what);
        }
      }
      break;
    }
    case Mode::select: {
      if (state_.selected) {
        if (const Object* o = a->find(*state_.selected)) {
          const Handle h = handle_at(v, o->box, x, y, kHandleTolerance);
          if (h != Handle::none) {
            drag_ = Drag::pending;
            drag_kind_ = Drag::resize;
            handle_ = h;
            drag_original_ = o->box;
            break;
          }
        }
      }
      const Hit hit = hit_test(*a, press_image_.x, press_image_.y, kHitTolerance / v.scale());
      state_.selected.reset();
      model_.clear_selection();
      state_.selected_link.reset();
      if (hit.kind == Hit::Kind::box) {
        state_.selected = hit.index;
        drag_ = Drag::pending;
        drag_kind_ = Drag::move;
        drag_original_ = a->find(hit.index)->box;
      } else if (hit.kind == Hit::Kind::link) {
        state_.selected_link = std::pair{hit.child, hit.parent};
      }
      break;
    }
  }
  dirty_ = true;
}

void Window::move_pointer(int x, int y) {
  if (drag_ == Drag::none) return;
  const Viewport& v = canvas_.viewport();
  if (drag_ == Drag::pending) {
    if (std::max(std::abs(x - press_at_.x), std::abs(y - press_at_.y)) < kDragThreshold) return;
    drag_ = drag_kind_;
  }
  const Point at = v.to_image(x, y);
  switch (drag_) {
    case Drag::draw:
      state_.rubber_band = span_box(press_image_, at);
      break;
    case Drag::move: {
      const Point d = clamp_move(drag_original_, at.x - press_image_.x, at.y - press_image_.y,
                                 v.image_width, v.image_height);
      drag_preview_ = Box{drag_original_.xmin + d.x, drag_original_.ymin + d.y,
                          drag_original_.xmax + d.x, drag_original_.ymax + d.y};
      break;
    }
    case Drag::resize:
      drag_preview_ = drag_handle(drag_original_, handle_, at, v.image_width, v.image_height);
      break;
    default:
      break;
  }
  dirty_ = true;
}

void Window::release(int x, int y) {
  if (drag_ == Drag::none) return;
  move_pointer(x, y);
  const Drag done = drag_;
  drag_ = Drag::none;
  dirty_ = true;
  const std::optional<Box> preview = std::exchange(drag_preview_, std::nullopt);
  if (done == Drag::draw) {
    const Box box = *state_.rubber_band;
    state_.rubber_band.reset();
    const cv::Rect r = canvas_.viewport().to_canvas(box);
    if (r.width < kMinBoxPixels || r.height < kMinBoxPixels) {
      message("drag to draw a box (Esc: cancel)", true);
      return;
    }
    mode_ = Mode::select;
    pending_box_ = box;
    if (quick_.sticky()) {
      add_drawn_box(*quick_.sticky());  // the sticky class: no prompt
      return;
    }
    state_.rubber_band = box;  // shown until the class is chosen
    start_prompt(PromptKind::class_for_new_box);
    return;
  }
  if (!state_.selected || !preview || *preview == drag_original_) return;
  const int index = *state_.selected;
  if (done == Drag::move) {
    const double dx = preview->xmin - drag_original_.xmin;
    const double dy = preview->ymin - drag_original_.ymin;
    attempt([&] { session_.move(index, dx, dy); });
  } else if (done == Drag::resize) {
    attempt([&] { session_.resize(index, *preview); });
  }
}

// --- the loop -----------------------------------------------------------------------------------

int Window::run() {
  cv::namedWindow(options_.title, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
  cv::setMouseCallback(
      options_.title,
      [](int event, int x, int y, int, void* self) {
        static_cast<Window*>(self)->inputs_.push(Input{-1, event, x, y});
      },
      this);
#if defined(VMRD_QT_KEYS)
  KeyCapture capture(inputs_);
  QCoreApplication* app = QCoreApplication::instance();
  if (app) app->installEventFilter(&capture);
#endif
  session_.on_change([this] { dirty_ = true; });
  if (options_.review) {
    if (const std::optional<std::size_t> first = options_.review->first_open()) {
      attempt([&] { session_.go_to(*first); });
    }
  } else if (options_.disagreements) {
    if (const std::optional<std::size_t> first = options_.disagreements->first()) {
      attempt([&] { session_.go_to(*first); });
    }
  }
  load_current();
  if (!session_.recovery().empty()) {
    start_prompt(PromptKind::recovery);
  } else if (const std::string note = skipped_images_note(session_);
             !note.empty() && state_.message.empty()) {
    message(note);
  }

  while (running_) {
    if (dirty_) redraw();
    const int raw = cv::waitKeyEx(kWaitMs);
#if defined(VMRD_QT_KEYS)
    const bool own_keys = app != nullptr;
#else
    const bool own_keys = false;
#endif
    if (!own_keys && raw >= 0) inputs_.push(Input{normalize_key(raw)});
    while (running_) {
      const std::optional<Input> input = inputs_.pop();
      if (!input) break;
      if (input->key >= 0) {
        on_key(input->key);
      } else {
        on_mouse(input->event, input->x, input->y);
      }
    }
    attempt([&] { session_.tick(); });
    if (running_ && cv::getWindowProperty(options_.title, cv::WND_PROP_VISIBLE) < 1) {
      running_ = false;  // closed by the window manager: unsaved edits stay in the session
    }
  }
#if defined(VMRD_QT_KEYS)
  if (app) app->removeEventFilter(&capture);
#endif
  session_.on_change([] {});
  cv::destroyWindow(options_.title);
  cv::waitKey(1);
  return 0;
}

}  // namespace

int run_window(Session& session, const WindowOptions& options) {
  Window window(session, options);
  return window.run();
}

}  // namespace vmrd::annotator

// The key map. The codes were measured on Debian 12 (OpenCV 4.6.0+dfsg, Qt 5.15.8, X11 under
// Xvfb) by a probe that printed cv::waitKeyEx for keys sent with `xdotool key`:
//   Delete 0xffff   Space 32   Left 0xff51  Up 0xff52  Right 0xff53  Down 0xff54
//   Prior (Page Up) 0xff55  Next (Page Down) 0xff56 (Qt's Key_PageUp / Key_PageDown, taken by
//   the window's own key reading, window_input.cpp; the GUI test steps images with them)
//   Escape 27       Return 13  KP_Enter 13  BackSpace 8  F1 0xffbe   letters: lower-case ASCII
//   Ctrl+Z, Ctrl+Y, Ctrl+S, Tab: nothing at all (OpenCV's Qt backend drops every key pressed
//   with Ctrl alone held, and Qt keeps Tab for focus changes).
// The window therefore reads keys from Qt itself when it can (window.cpp) and produces these
// same codes, with kCtrl | letter for Ctrl+letter.
#include "vmrd/annotator/keymap.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace vmrd::annotator {

namespace {

int ctrl(char letter) {
  return kCtrl | letter;
}

}  // namespace

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> table = {
      {Action::draw_box, {'w'}, "draw box", "draw a box: drag on the image, then choose its class"},
      {Action::previous_image,
       {'a', keys::left, keys::page_up},
       "previous",
       "previous image (Left: only with no box selected)"},
      {Action::next_image,
       {'d', keys::right, keys::page_down},
       "next",
       "next image (Right: only with no box selected)"},
      {Action::delete_box,
       {keys::delete_key},
       "delete",
       "remove the selected box, or reject the selected proposal"},
      {Action::change_class, {'c'}, "class", "change the selected box's class"},
      {Action::add_class, {'n'}, "new class", "add a class to the dataset's class list"},
      {Action::link, {'r'}, "rests on", "click A, then B: \"A rests on B\""},
      {Action::unlink, {'u'}, "unlink", "remove the selected relation (click its arrow)"},
      {Action::undo, {ctrl('z')}, "undo", "undo the last edit of this image"},
      {Action::redo, {ctrl('y')}, "redo", "redo"},
      {Action::save, {ctrl('s')}, "save", "save every changed image"},
      {Action::toggle_verified, {keys::space}, "verified", "mark the image verified, or not"},
      {Action::export_tensors, {'e'}, "export", "export the training tensors (ROOT/all.h5)"},
      {Action::screenshot, {'p'}, "screenshot", "write what the window shows to a PNG"},
      {Action::next_finding,
       {'f'},
       "next finding",
       "next image with open findings (--review FINDINGS.json)"},
      {Action::next_proposal,
       {keys::tab, 't'},
       "next proposal",
       "select the next model proposal (--pred PRED.json)"},
      {Action::accept_proposal, {keys::enter}, "accept", "accept the selected proposal"},
      {Action::accept_all, {'y'}, "accept all", "accept every proposal shown on this image"},
      {Action::next_disagreement,
       {'l'},
       "next disagreement",
       "next image where the model disagrees with the labels (--review-pred PRED.json)"},
      {Action::nudge,
       {keys::up, keys::down, kShift | keys::left, kShift | keys::right, kShift | keys::up,
        kShift | keys::down},
       "nudge",
       "move the selected box 1 px (Left and Right too; Shift: 10 px)"},
      {Action::hotlist,
       {'1', '2', '3', '4', '5', '6', '7', '8', '9'},
       "hotlist",
       "the hotlist's k-th class for the selected box, or for the next box (--classes-hotlist)"},
      {Action::jump, {'g'}, "go to", "go to an image by id (Tab completes)"},
      {Action::help, {'h'}, "help", "show or hide this help"},
      {Action::quit, {'q'}, "quit", "quit (asks when there are unsaved changes)"},
  };
  return table;
}

std::optional<Action> action_for_key(const std::vector<KeyBinding>& bindings, int key) {
  for (const KeyBinding& b : bindings) {
    if (std::find(b.keys.begin(), b.keys.end(), key) != b.keys.end()) return b.action;
  }
  return std::nullopt;
}

std::optional<Action> action_for_key(int key) {
  return action_for_key(key_bindings(), key);
}

const KeyBinding& binding(Action action) {
  for (const KeyBinding& b : key_bindings()) {
    if (b.action == action) return b;
  }
  // Every enumerator has a row (keymap_test checks it); reaching here is a programmer error.
  return key_bindings().front();
}

std::string key_label(int key) {
  if (key & kShift) return "Shift+" + key_label(key & ~kShift);
  if (key & kCtrl) {
    std::string s = "Ctrl+";
    const int letter = key & ~kCtrl;
    s += static_cast<char>(letter >= 'a' && letter <= 'z' ? letter - 'a' + 'A' : letter);
    return s;
  }
  switch (key) {
    case keys::delete_key:
      return "Delete";
    case keys::space:
      return "Space";
    case keys::escape:
      return "Esc";
    case keys::enter:
      return "Enter";
    case keys::backspace:
      return "Backspace";
    case keys::tab:
      return "Tab";
    case keys::left:
      return "Left";
    case keys::right:
      return "Right";
    case keys::up:
      return "Up";
    case keys::down:
      return "Down";
    case keys::page_up:
      return "PageUp";
    case keys::page_down:
      return "PageDown";
    default:
      break;
  }
  if (key > 32 && key < 127) return std::string(1, static_cast<char>(key));
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%x", static_cast<unsigned>(key));
  return buf;
}

std::vector<std::string> key_conflicts(const std::vector<KeyBinding>& bindings) {
  std::map<int, std::vector<const KeyBinding*>> actions_of;
  for (const KeyBinding& b : bindings) {
    for (int key : b.keys) {
      auto& rows = actions_of[key];
      const bool listed = std::any_of(rows.begin(), rows.end(),
                                      [&](const KeyBinding* r) { return r->action == b.action; });
      if (!listed) rows.push_back(&b);
    }
  }
  std::vector<std::string> conflicts;
  for (const auto& [key, rows] : actions_of) {
    if (rows.size() < 2) continue;
    std::string line = key_label(key) + ":";
    for (std::size_t k = 0; k < rows.size(); ++k) {
      line += k == 0 ? " " : ", ";
      line += rows[k]->name;
    }
    conflicts.push_back(std::move(line));
  }
  return conflicts;
}

std::vector<std::string> help_lines() {
  std::vector<std::string> lines;
  for (const KeyBinding& b : key_bindings()) {
    std::string keys_text;
    for (std::size_t k = 0; k < b.keys.size(); ++k) {
      if (k > 0) keys_text += " / ";
      keys_text += key_label(b.keys[k]);
    }
    keys_text.resize(std::max<std::size_t>(keys_text.size(), 12), ' ');
    lines.push_back(keys_text + " " + std::string(b.description));
  }
  return lines;
}

int normalize_key(int raw) {
  if (raw < 0) return -1;
  const int key = raw & 0xffff;
  const bool arrow = key >= keys::left && key <= keys::down;
  return key | (raw & kCtrl) | (arrow ? raw & kShift : 0);
}

}  // namespace vmrd::annotator

// The annotator window's key map: one table of actions and their keys, read both by the window
// (to dispatch a key press) and by the help overlay and docs/annotator.md (to list them).
//
// Key codes are those cv::waitKeyEx returns with OpenCV 4.6's Qt backend on X11 (measured; see
// keymap.cpp): printable keys are their character, other keys their X keysym (Delete 0xffff,
// arrows 0xff51..0xff54), Escape 27, Return and keypad Enter 13, Backspace 8. Ctrl+letter is
// `kCtrl | letter` (lower case): OpenCV's Qt backend drops keys pressed with Ctrl, so the
// window reads them itself; its GTK backend returns the same value (GDK's ControlMask << 16).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vmrd::annotator {

enum class Action {
  draw_box,           // w: the next drag draws a box
  previous_image,     // a, Left (with no box selected), Page Up
  next_image,         // d, Right (with no box selected), Page Down
  delete_box,         // Delete: remove the selected box, or reject the selected proposal
  change_class,       // c: choose the selected box's class
  add_class,          // n: add a class to the dataset's list
  link,               // r: click A, then B: "A rests on B"
  unlink,             // u: remove the selected relation (arrow)
  undo,               // Ctrl+Z
  redo,               // Ctrl+Y
  save,               // Ctrl+S
  toggle_verified,    // Space
  export_tensors,     // e
  screenshot,         // p: the displayed canvas to a PNG
  next_finding,       // f: the next image with open findings (the review queue)
  next_proposal,      // Tab or t: select the next model proposal (--pred)
  accept_proposal,    // Enter: accept the selected proposal
  accept_all,         // g: accept every shown proposal
  next_disagreement,  // l: the next image where the model disagrees with the labels
  nudge,              // Up, Down (and Left, Right with a box selected): move it 1 px; Shift: 10
  hotlist,            // 1-9: the hotlist's k-th class for the selected box, or the next box
  jump,               // g: go to an image by id
  help,               // h: show or hide the key map
  quit,               // q: asks when there are unsaved changes
};

// Ctrl held with a letter: kCtrl | 'z'.
inline constexpr int kCtrl = 0x40000;
// Shift held with an arrow key: kShift | keys::left (GDK's ShiftMask << 16, as GTK gives it).
inline constexpr int kShift = 0x10000;

// Keys that are not actions but that prompts and modes read.
namespace keys {
inline constexpr int escape = 27;
inline constexpr int enter = 13;
inline constexpr int backspace = 8;
inline constexpr int tab = 9;
inline constexpr int space = 32;
inline constexpr int delete_key = 0xffff;
inline constexpr int left = 0xff51;
inline constexpr int up = 0xff52;
inline constexpr int right = 0xff53;
inline constexpr int down = 0xff54;
inline constexpr int page_up = 0xff55;    // X's Prior
inline constexpr int page_down = 0xff56;  // X's Next
}  // namespace keys

struct KeyBinding {
  Action action;
  std::vector<int> keys;         // codes as above; the first is the one shown
  std::string_view name;         // a short name of the action, e.g. "undo"
  std::string_view description;  // one line for the help overlay and the docs
};

// The key map, in the order the help lists it.
const std::vector<KeyBinding>& key_bindings();

// The action bound to `key` in `bindings` (the key map by default), if any.
std::optional<Action> action_for_key(int key);
std::optional<Action> action_for_key(const std::vector<KeyBinding>& bindings, int key);

// The binding of an action (every action has one).
const KeyBinding& binding(Action action);

// How a key is written for people: "w", "Delete", "Space", "Ctrl+Z", "Left", "Shift+Left",
// "PageUp".
std::string key_label(int key);

// Every key bound to more than one action, as "Ctrl+Z: undo, redo"; empty when each key has at
// most one action.
std::vector<std::string> key_conflicts(const std::vector<KeyBinding>& bindings);

// The help overlay's lines: "<keys>  <description>", one per action, in table order.
std::vector<std::string> help_lines();

// A raw code from cv::waitKeyEx made comparable with the table: GTK's modifier bits other than
// Ctrl are dropped (Caps Lock, Num Lock; Shift but on the arrow keys); -1 (no key) stays -1.
int normalize_key(int raw);

}  // namespace vmrd::annotator

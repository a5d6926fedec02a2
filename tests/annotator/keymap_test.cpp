#include "vmrd/annotator/keymap.hpp"

#include <gtest/gtest.h>

#include <set>

#include "support/temp_dir.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd::annotator {
namespace {

constexpr Action kLastAction = Action::quit;

std::vector<Action> all_actions() {
  std::vector<Action> all;
  for (int a = 0; a <= static_cast<int>(kLastAction); ++a) all.push_back(static_cast<Action>(a));
  return all;
}

TEST(KeyMap, NoTwoActionsShareAKey) {
  EXPECT_EQ(key_conflicts(key_bindings()), std::vector<std::string>{});
  std::set<int> seen;
  for (const KeyBinding& b : key_bindings()) {
    for (int key : b.keys) EXPECT_TRUE(seen.insert(key).second) << key_label(key);
  }
}

TEST(KeyMap, ConflictsAreReportedWithTheKeyAndBothActions) {
  std::vector<KeyBinding> table = key_bindings();
  table.push_back({Action::save, {'w'}, "save again", "a second binding"});
  EXPECT_EQ(key_conflicts(table), std::vector<std::string>{"w: draw box, save again"});
  // A key listed twice for one action is no conflict.
  std::vector<KeyBinding> twice = {{Action::help, {'h', 'h'}, "help", "help"}};
  EXPECT_TRUE(key_conflicts(twice).empty());
}

TEST(KeyMap, EveryActionHasExactlyOneRowWithAKey) {
  for (Action a : all_actions()) {
    int rows = 0;
    for (const KeyBinding& b : key_bindings()) {
      if (b.action != a) continue;
      ++rows;
      EXPECT_FALSE(b.keys.empty());
      EXPECT_FALSE(b.name.empty());
      EXPECT_FALSE(b.description.empty());
    }
    EXPECT_EQ(rows, 1) << static_cast<int>(a);
    EXPECT_EQ(binding(a).action, a);
  }
  EXPECT_EQ(key_bindings().size(), all_actions().size());
}

TEST(KeyMap, TheIssuesKeys) {
  EXPECT_EQ(action_for_key('w'), Action::draw_box);
  EXPECT_EQ(action_for_key('a'), Action::previous_image);
  EXPECT_EQ(action_for_key('d'), Action::next_image);
  EXPECT_EQ(action_for_key(0xffff), Action::delete_box);  // Delete, as measured
  EXPECT_EQ(action_for_key('c'), Action::change_class);
  EXPECT_EQ(action_for_key('r'), Action::link);
  EXPECT_EQ(action_for_key('u'), Action::unlink);
  EXPECT_EQ(action_for_key(kCtrl | 'z'), Action::undo);
  EXPECT_EQ(action_for_key(kCtrl | 'y'), Action::redo);
  EXPECT_EQ(action_for_key(kCtrl | 's'), Action::save);
  EXPECT_EQ(action_for_key(32), Action::toggle_verified);
  EXPECT_EQ(action_for_key('e'), Action::export_tensors);
  EXPECT_EQ(action_for_key('h'), Action::help);
  EXPECT_EQ(action_for_key('q'), Action::quit);
  EXPECT_EQ(action_for_key('n'), Action::add_class);
  EXPECT_EQ(action_for_key('p'), Action::screenshot);
  EXPECT_EQ(action_for_key('f'), Action::next_finding);
  EXPECT_EQ(action_for_key(keys::tab), Action::next_proposal);
  EXPECT_EQ(action_for_key('t'), Action::next_proposal);
  EXPECT_EQ(action_for_key(keys::enter), Action::accept_proposal);
  EXPECT_EQ(action_for_key('y'), Action::accept_all);
  EXPECT_EQ(action_for_key('l'), Action::next_disagreement);
  EXPECT_EQ(action_for_key(keys::page_up), Action::previous_image);
  EXPECT_EQ(action_for_key(keys::page_down), Action::next_image);
  EXPECT_EQ(action_for_key(keys::left), Action::previous_image);  // with no box selected
  EXPECT_EQ(action_for_key(keys::up), Action::nudge);
  EXPECT_EQ(action_for_key(kShift | keys::right), Action::nudge);
  EXPECT_EQ(action_for_key('g'), Action::jump);
  for (int k = '1'; k <= '9'; ++k) EXPECT_EQ(action_for_key(k), Action::hotlist);
  // Keys that prompts read are no actions, but for Enter, Tab and the arrows: keys a prompt
  // takes first while it is open (window.cpp's on_key).
  for (int k : {keys::escape, keys::backspace}) {
    EXPECT_EQ(action_for_key(k), std::nullopt) << key_label(k);
  }
  EXPECT_EQ(action_for_key('z'), std::nullopt);  // Ctrl is part of the key
}

TEST(KeyMap, Labels) {
  EXPECT_EQ(key_label(kCtrl | 'z'), "Ctrl+Z");
  EXPECT_EQ(key_label(keys::delete_key), "Delete");
  EXPECT_EQ(key_label(keys::space), "Space");
  EXPECT_EQ(key_label(keys::left), "Left");
  EXPECT_EQ(key_label('w'), "w");
  EXPECT_EQ(key_label(0xffbe), "0xffbe");
  EXPECT_EQ(key_label(kShift | keys::left), "Shift+Left");
  EXPECT_EQ(key_label(keys::page_down), "PageDown");
}

TEST(KeyMap, HelpListsEveryActionWithItsKeys) {
  const std::vector<std::string> lines = help_lines();
  ASSERT_EQ(lines.size(), key_bindings().size());
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const KeyBinding& b = key_bindings()[k];
    EXPECT_NE(lines[k].find(b.description), std::string::npos) << lines[k];
    for (int key : b.keys) EXPECT_NE(lines[k].find(key_label(key)), std::string::npos) << lines[k];
  }
}

TEST(KeyMap, NormalizesGtkModifierBits) {
  EXPECT_EQ(normalize_key(-1), -1);
  EXPECT_EQ(normalize_key('w'), 'w');
  EXPECT_EQ(normalize_key(0xffff), 0xffff);
  EXPECT_EQ(normalize_key(0x4007a), kCtrl | 'z');           // GDK ControlMask << 16
  EXPECT_EQ(normalize_key(0x14007a), kCtrl | 'z');          // and Num Lock (Mod2Mask << 16)
  EXPECT_EQ(normalize_key(0x10077), 'w');                   // Shift
  EXPECT_EQ(normalize_key(0x1ff53), kShift | keys::right);  // Shift kept on an arrow key
}

// docs/annotator.md has the key map table: each key, in backquotes, and each description.
TEST(KeyMap, TheDocsListEveryKey) {
  const auto docs = testing::test_data_dir() / ".." / ".." / "docs" / "annotator.md";
  const std::string page = read_file(docs);
  for (const KeyBinding& b : key_bindings()) {
    for (int key : b.keys) {
      EXPECT_NE(page.find("`" + key_label(key) + "`"), std::string::npos) << key_label(key);
    }
    EXPECT_NE(page.find(std::string(b.description)), std::string::npos) << b.description;
  }
}

}  // namespace
}  // namespace vmrd::annotator

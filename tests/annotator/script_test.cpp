// Script mode: parsing (errors with line and column, nothing runs) and running.
#include "vmrd/annotator/script.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "annotator/session_support.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::annotator {
namespace {

namespace fs = std::filesystem;
using test_support::copy_sample;

std::string parse_error(const std::string& text) {
  try {
    parse_script(text, "s.txt");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Script, ParsesEveryCommand) {
  const auto commands = parse_script(
      "# a comment\n"
      "open 00002\n"
      "box mobile phone 10 20 30.5 40\n"
      "\n"
      "  class 4   remote controller \n"
      "move 4 -5 +2.25\r\n"
      "resize 4 1 2 3 4\n"
      "delete 4\nlink 3 1\nunlink 3 1\nverified yes\nadd-class rubber duck\n"
      "undo\nredo\nsave\nnext\nprev\nexport out dir/t.h5",
      "s.txt");
  ASSERT_EQ(commands.size(), 16u);
  EXPECT_EQ(commands[0].verb, "open");
  EXPECT_EQ(commands[0].text, "00002");
  EXPECT_EQ(commands[0].line, 2);
  EXPECT_EQ(commands[1].text, "mobile phone");
  EXPECT_EQ(commands[1].numbers, (std::vector<double>{10, 20, 30.5, 40}));
  EXPECT_EQ(commands[2].line, 5);
  EXPECT_EQ(commands[2].text, "remote controller");
  EXPECT_EQ(commands[2].numbers, std::vector<double>{4});
  EXPECT_EQ(commands[3].numbers, (std::vector<double>{4, -5, 2.25}));
  EXPECT_EQ(commands[6].numbers, (std::vector<double>{3, 1}));
  EXPECT_EQ(commands[8].text, "yes");
  EXPECT_EQ(commands[9].text, "rubber duck");
  EXPECT_EQ(commands[15].text, "out dir/t.h5");
}

TEST(Script, BadLinesAreUsageErrorsWithLineAndColumn) {
  EXPECT_EQ(parse_error("save\nfly 1 2\n"), "s.txt:2:1: unknown command \"fly\"");
  EXPECT_EQ(parse_error("move 1 2\n"), "s.txt:1:1: expected \"move INDEX DX DY\"");
  EXPECT_EQ(parse_error("  link 1 2 3\n"), "s.txt:1:3: expected \"link CHILD PARENT\"");
  EXPECT_EQ(parse_error("box cup 1 2 x 4\n"), "s.txt:1:13: \"x\" is not a number");
  EXPECT_EQ(parse_error("box 1 2 3 4\n"), "s.txt:1:1: expected \"box CLASS XMIN YMIN XMAX YMAX\"");
  EXPECT_EQ(parse_error("delete 1.5\n"),
            "s.txt:1:8: \"1.5\" is not an object index (a whole number)");
  EXPECT_EQ(parse_error("move 1 nan 0\n"), "s.txt:1:8: \"nan\" is not a number");
  EXPECT_EQ(parse_error("verified maybe\n"), "s.txt:1:10: expected \"verified yes|no\"");
  EXPECT_EQ(parse_error("difficult 2 on\n"), "s.txt:1:13: expected \"difficult INDEX yes|no\"");
  EXPECT_EQ(parse_error("truncated x yes\n"), "s.txt:1:11: \"x\" is not a number");
  EXPECT_EQ(parse_error("duplicate 1.5\n"),
            "s.txt:1:11: \"1.5\" is not an object index (a whole number)");
  EXPECT_EQ(parse_error("copy-prev 1\n"), "s.txt:1:1: expected \"copy-prev\"");
  EXPECT_EQ(parse_error("open\n"), "s.txt:1:1: expected \"open ID\"");
}

struct ScriptRun {
  int status;
  std::string out, err;
};

ScriptRun run(Session& s, const std::string& text, bool keep_going = false) {
  std::ostringstream out, err;
  ScriptOptions o;
  o.keep_going = keep_going;
  const int status = run_script(s, parse_script(text, "s.txt"), "s.txt", o, out, err);
  return {status, out.str(), err.str()};
}

TEST(Script, RunsCommandsAndPrintsNewIndices) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root);
  const ScriptRun r = run(s,
                          "open 00001\n"
                          "box cup 10 10 60 60\n"
                          "box mobile phone 100 100 150 130\n"
                          "link 5 4\n"
                          "class 4 Wallet\n"
                          "move 5 1 -1\n"
                          "verified yes\n"
                          "save\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "4\n5\n");
  EXPECT_EQ(r.err, "");
  const Annotation a = read_annotation(annotation_path(root, "00001"));
  ASSERT_EQ(a.objects.size(), 5u);
  EXPECT_EQ(a.find(4)->name, "wallet");
  EXPECT_EQ(a.find(5)->name, "mobile phone");
  EXPECT_EQ(a.find(5)->box, (Box{101, 99, 151, 129}));
  EXPECT_EQ(a.find(5)->parents, std::vector<int>{4});
  EXPECT_EQ(a.find(4)->children, std::vector<int>{5});
  EXPECT_EQ(a.attributes.at(0), (std::pair<std::string, std::string>{"verified", "yes"}));
}

// The relabeling commands: difficult, truncated, duplicate (prints the copy's index),
// copy-prev (prints the copies' indices) and next-unverified (refused past the last).
TEST(Script, RelabelingCommands) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root);
  const ScriptRun r = run(s,
                          "difficult 3 yes\n"
                          "truncated 1 yes\n"
                          "duplicate 3\n"
                          "verified yes\n"
                          "next\n"
                          "verified yes\n"
                          "copy-prev\n"
                          "open 00001\n"
                          "next-unverified\n"
                          "save\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "4\n5 6 7 8\n");
  EXPECT_EQ(s.current_id(), "00003");
  const Annotation a = read_annotation(annotation_path(root, "00001"));
  EXPECT_TRUE(a.find(3)->difficult);
  EXPECT_EQ(a.find(1)->truncated, 1);
  EXPECT_EQ(a.find(4)->box, (Box{160, 230, 370, 255}));
  const Annotation b = read_annotation(annotation_path(root, "00002"));
  ASSERT_EQ(b.objects.size(), 8u);
  EXPECT_EQ(b.find(5)->name, "pen");
  EXPECT_EQ(b.find(5)->parents, std::vector<int>{6});
  s.go_to(s.size() - 1);
  const ScriptRun last = run(s, "next-unverified\n");
  EXPECT_EQ(last.err, "s.txt:1: next-unverified: no image after 00008 is unverified\n");
}

TEST(Script, ARefusedCommandStopsTheScriptUnlessKeepGoing) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  {
    Session s(root);
    const ScriptRun r = run(s, "link 1 3\nmove 2 1 0\n");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err,
              "s.txt:1: link 1 3: 1 cannot rest on 3: that would make the cycle 1 -> 3 -> 1\n");
    EXPECT_FALSE(s.modified());  // the move did not run
    s.close(true);
  }
  Session s(root);
  const ScriptRun r = run(s, "link 1 3\nmove 2 1 0\nundo\nundo\nbox dragon 1 1 2 2\n", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "s.txt:1: link 1 3: 1 cannot rest on 3: that would make the cycle 1 -> 3 -> 1\n"
            "s.txt:4: undo: nothing to undo in 00001\n"
            "s.txt:5: box dragon 1 1 2 2: \"dragon\" is not in the class list (31 classes); add "
            "it to the list first\n");
  EXPECT_FALSE(s.modified());
}

}  // namespace
}  // namespace vmrd::annotator

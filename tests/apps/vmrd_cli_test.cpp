// The vmrd program, run as a user runs it: output, JSON, exit codes and messages.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_header.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code;
  std::string out;
  std::string err;
};

Result vmrd(const std::string& args) {
  testing::TempDir dir;
  const std::string cmd = std::string(VMRD_EXE) + " " + args + " >" + (dir / "out").string() +
                          " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(dir / "out"),
          read_file(dir / "err")};
}

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

const fs::path kSample = testing::test_data_dir() / "sample";
const fs::path kSmall = testing::fixtures_dir() / "vmrd-small";

TEST(VmrdCli, StatsJson) {
  const Result r = vmrd("stats " + q(kSmall) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["images"], 60);
  EXPECT_EQ(j["objects"], 235);
  EXPECT_EQ(j["relations"], 116);
  EXPECT_EQ(j["objects_per_class"].size(), 31u);
  EXPECT_EQ(j["objects_per_class"]["bottle"], 14);
  EXPECT_EQ(j["objects_per_image"]["2"], 12);
  int sum = 0;
  for (const auto& [k, v] : j["objects_per_class"].items()) sum += v.get<int>();
  EXPECT_EQ(sum, 235);
}

TEST(VmrdCli, StatsPlot) {
  testing::TempDir dir;
  const Result r = vmrd("stats " + q(kSmall) + " --plot " + q(dir / "stats.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_image_header(dir / "stats.png"), (ImageHeader{"png", 1400, 980, 3}));
  EXPECT_GT(fs::file_size(dir / "stats.png"), 20000u);  // bars, labels and text, not a blank page
}

TEST(VmrdCli, StatsOfASplit) {
  const Result r = vmrd("stats " + q(kSmall) + " --split test --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["images"], 6);
  EXPECT_EQ(j["split"], "test");
}

TEST(VmrdCli, StatsText) {
  const Result r = vmrd("stats " + q(kSample));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("images     8\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("objects    33 (0 difficult)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("relations  16 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  box                       3\n"), std::string::npos) << r.out;
}

TEST(VmrdCli, OrderJson) {
  Result r = vmrd("order " + q(kSample) + " 00002 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "{\"layers\":[[4],[3],[1,2]],\"sequence\":[4,3,1,2]}\n");
  r = vmrd("order " + q(kSample) + " 00005 --json --target 6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "{\"layers\":[[2,4,5,7],[9],[6]],\"sequence\":[2,7,9,6]}\n");
}

TEST(VmrdCli, OrderText) {
  const Result r = vmrd("order " + q(kSample) + " 00002 --target 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "00002: 4 objects, 3 layers (the objects of a layer can be picked in any order)\n"
            "  layer 1: 4 (mobile phone)   <- free to pick now\n"
            "  layer 2: 3 (notebook)\n"
            "  layer 3: 1 (box), 2 (box)\n"
            "to pick 1 (box): first pick 4 (mobile phone), 3 (notebook)\n"
            "sequence: 4 3 1\n");
}

TEST(VmrdCli, OrderErrors) {
  Result r = vmrd("order " + q(kSample) + " 00002 --target 42");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (kSample / "Annotations/00002.xml").string() + ": no object has index 42\n");
  r = vmrd("order " + q(kSample) + " 99999");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (kSample / "Annotations/99999.xml").string() +
                       ": cannot read: No such file or directory\n");
  testing::TempDir dir;
  testing::write_text(dir / "Annotations/1.xml",
                      "<annotation><object><name>a</name><bndbox><xmin>1</xmin><ymin>1</ymin>"
                      "<xmax>2</xmax><ymax>2</ymax></bndbox><index>1</index><father><num>2</num>"
                      "</father><children/></object>\n<object><name>b</name><bndbox><xmin>1</xmin>"
                      "<ymin>1</ymin><xmax>2</xmax><ymax>2</ymax></bndbox><index>2</index>"
                      "<father><num>1</num></father><children/></object></annotation>");
  r = vmrd("order " + q(dir.path()) + " 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "Annotations/1.xml").string() +
                       ": the relations form a cycle (each rests on the next): 1 -> 2 -> 1\n");
}

TEST(VmrdCli, UnreadableInputExits2WithPosition) {
  testing::TempDir dir;
  testing::write_text(dir / "Annotations/00001.xml", "<annotation>\n  <object>\n    <name>pen");
  const Result r = vmrd("stats " + q(dir.path()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, (dir / "Annotations/00001.xml").string() +
                       ":3:13: XML is not well formed: Start-end tags mismatch\n");
}

TEST(VmrdCli, UsageErrorsExit2WithAHint) {
  Result r = vmrd("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("Run 'vmrd --help' for usage."), std::string::npos) << r.err;
  r = vmrd("stats");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "vmrd stats: ROOT is required\nRun 'vmrd stats --help' for usage.\n");
  r = vmrd("stats " + q(kSample) + " --bogus");
  EXPECT_EQ(r.exit_code, 2);
  r = vmrd("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  r = vmrd("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("stats"), std::string::npos);
  r = vmrd("stats " + q(fs::path("/nonexistent")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/nonexistent: not a dataset: no such folder\n");
}

TEST(VmrdCli, CopyRoundTripsAndRefusesNonEmptyOutput) {
  testing::TempDir dir;
  Result r = vmrd("copy " + q(kSmall) + " -o " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "copied 60 annotations, 60 images, 60 grasp files and 2 split lists to " +
                       (dir / "out").string() + "\n");
  Dataset a = load_dataset(kSmall);
  Dataset b = load_dataset(dir / "out");
  b.root = a.root;
  EXPECT_EQ(a, b);

  r = vmrd("copy " + q(kSmall) + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "out").string() +
                       ": folder exists and is not empty (use --force to write into it)\n");
  r = vmrd("copy " + q(kSmall) + " -o " + q(dir / "out") + " --force --split test");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// A copy of the sample with one error (a box beyond the image) and one warning (a relation
// written on one side).
fs::path broken_sample(const testing::TempDir& dir) {
  const fs::path root = dir / "broken";
  fs::copy(kSample, root, fs::copy_options::recursive);
  std::string xml = read_file(root / "Annotations/00001.xml");
  xml.replace(xml.find("<xmax>380</xmax>"), 16, "<xmax>700</xmax>");
  xml.replace(xml.find("<children><num>3</num></children>"), 33, "<children></children>");
  testing::write_text(root / "Annotations/00001.xml", xml);
  return root;
}

TEST(VmrdCli, ValidateTextAndExitCodes) {
  Result r = vmrd("validate " + q(kSample));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "8 annotations checked: no findings\n");
  testing::TempDir dir;
  const fs::path root = broken_sample(dir);
  r = vmrd("validate " + q(root));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out,
            "Annotations/00001.xml:29:3: error: [box-outside-image] box (120, 140, 700, 330) "
            "reaches beyond the 640x480 image (1-based: 1..640, 1..480)\n"
            "Annotations/00001.xml:21:3: warning: [relation-one-sided] object 3 (pen) rests on 1 "
            "(notebook), but 1 does not list 3 in <children>\n"
            "\n"
            "8 annotations checked: 1 error, 1 warning\n"
            "  error   box-outside-image               1\n"
            "  warning relation-one-sided              1\n");
  r = vmrd("validate " + q(root) + " --split test");
  EXPECT_EQ(r.exit_code, 0);
  r = vmrd("validate " + q(root) + " --no-images --fail-on warning --split trainval");
  EXPECT_EQ(r.exit_code, 1);
  r = vmrd("validate " + q(root) + " --fail-on sometimes");
  EXPECT_EQ(r.exit_code, 2);
  r = vmrd("validate " + q(dir / "nothing"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "nothing").string() + ": not a dataset: no such folder\n");
}

TEST(VmrdCli, ValidateJson) {
  testing::TempDir dir;
  const Result r = vmrd("validate " + q(broken_sample(dir)) + " --json");
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["findings"].size(), 2u);
  EXPECT_EQ(j["findings"][0], nlohmann::json::parse(
                                  R"J({"code": "box-outside-image", "severity": "error",
                     "file": "Annotations/00001.xml", "line": 29, "object": 1,
                     "message": "box (120, 140, 700, 330) reaches beyond the 640x480 image (1-based: 1..640, 1..480)"})J"));
  EXPECT_EQ(j["summary"]["errors"], 1);
  EXPECT_EQ(j["summary"]["warnings"], 1);
  EXPECT_EQ(j["summary"]["annotations"], 8);
  EXPECT_EQ(j["summary"]["by_code"]["relation-one-sided"], 1);
}

TEST(VmrdCli, FixThenValidateIsClean) {
  testing::TempDir dir;
  const fs::path root = broken_sample(dir);
  const std::string before = read_file(root / "Annotations/00001.xml");
  Result r = vmrd("fix " + q(root) + " --in-place --dry-run");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(root / "Annotations/00001.xml"), before);
  EXPECT_NE(r.out.find("(dry run: nothing written)"), std::string::npos) << r.out;
  r = vmrd("fix " + q(root) + " -o " + q(dir / "fixed"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(
      r.out,
      "Annotations/00001.xml: object 1: [box-outside-image] box clamped to the 640x480 image: "
      "(120, 140, 700, 330) -> (120, 140, 640, 330)\n"
      "Annotations/00001.xml: object 1: [relation-one-sided] added 3 to <children>: 3 lists 1 "
      "in <father>\n"
      "2 repairs in 1 file of 8 annotations; fixed copy in " +
          (dir / "fixed").string() + "\n");
  EXPECT_EQ(vmrd("validate " + q(dir / "fixed")).exit_code, 0);
  EXPECT_EQ(read_file(root / "Annotations/00001.xml"), before);
  r = vmrd("fix " + q(root));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(
      r.err,
      "vmrd fix: give exactly one of -o OUT and --in-place\nRun 'vmrd fix --help' for usage.\n");
}

TEST(VmrdCli, SplitIsDeterministicAndRefusesToOverwrite) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  fs::copy(kSmall, root, fs::copy_options::recursive);
  Result r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (root / "ImageSets/Main/trainval.txt").string() +
                       ": exists (use --force to replace the split files)\n");
  r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1 --force --names train,val");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("train          45 images (75.0%)\nval            15 images (25.0%)\n"),
            std::string::npos)
      << r.out;
  const std::string first = read_file(root / "ImageSets/Main/val.txt");
  r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1 --force --names train,val");
  EXPECT_EQ(read_file(root / "ImageSets/Main/val.txt"), first);
  EXPECT_EQ(vmrd("split " + q(root) + " --test-ratio 1.5 --seed 1").exit_code, 2);
  EXPECT_EQ(vmrd("split " + q(root) + " --test-ratio 0.2 --seed 1 --force --names one").exit_code,
            2);
}

TEST(VmrdCli, ProgressOnATerminalOnly) {
  testing::TempDir dir;
  testing::write_random_dataset(dir / "ds", 3000, 5);
  // Not a terminal: no progress at all.
  Result r = vmrd("stats " + q(dir / "ds"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // On a terminal (script(1) gives the program a pseudo-terminal): progress on stderr.
  const std::string cmd = "script -qec \"" + std::string(VMRD_EXE) + " stats " + q(dir / "ds") +
                          "\" /dev/null >" + (dir / "tty").string() + " </dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string tty = read_file(dir / "tty");
  EXPECT_NE(tty.find("reading annotations 3000/3000 (100%)"), std::string::npos) << tty;
  EXPECT_NE(tty.find("images     3000"), std::string::npos) << tty;
}

}  // namespace
}  // namespace vmrd

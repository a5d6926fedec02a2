// The vmrd program, run as a user runs it: output, JSON, exit codes and messages.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "apps/cli_data.hpp"
#include "program.hpp"
#include "support/json_near.hpp"
#include "support/random_annotation.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/image_header.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {
namespace {

using testing::q;
using testing::vmrd;

namespace fs = std::filesystem;

using Result = testing::CommandResult;

using testing::kSample;
using testing::kSmall;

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

// A number option given a value it does not take is refused with what it takes
// (apps/common/cli_checks.hpp), exit 2, before anything is read or written. The folders named do
// not exist (annotate's, which must, is empty), so a check that let the value through would fail
// otherwise.
TEST(VmrdCli, NumberOptionsRefuseWithWhatTheyTake) {
  testing::TempDir dir;
  const std::string none = q(dir / "none");
  for (const auto& [args, message] : {
           std::pair{"synth " + none + " --images 0 --seed 1",
                     "synth: --images: a whole number in [1, 10000000], not '0'"},
           {"synth " + none + " --images 2 --seed 1 --max-objects 31",
            "synth: --max-objects: a whole number in [1, 30], not '31'"},
           {"synth " + none + " --images 2 --seed 1 --min-objects 1.5",
            "synth: --min-objects: a whole number in [1, 30], not '1.5'"},
           {"synth " + none + " --images 2 --seed -1",
            "synth: --seed: a whole number in [0, 18446744073709551615], not '-1'"},
           {"split " + none + " --test-ratio 1.5 --seed 1",
            "split: --test-ratio: a number in (0, 1), not '1.5'"},
           {"split " + none + " --test-ratio nan --seed 1",
            "split: --test-ratio: a number in (0, 1), not 'nan'"},
           {"export-tensors " + q(kSample) + " -o " + q(dir / "t.h5") + " --size 0",
            "export-tensors: --size: a whole number in [1, 4096], not '0'"},
           {"annotate " + q(dir.path()) + " --autosave -1",
            "annotate: --autosave: a number in [0, 86400], not '-1'"},
           {"validate " + none + " --threads -1",
            "validate: --threads: a whole number of at least 0, not '-1'"},
           {"stats " + none + " --threads 1.5",
            "stats: --threads: a whole number of at least 0, not '1.5'"},
       }) {
    const Result r = vmrd(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.rfind("vmrd " + std::string(message) + "\n", 0), 0u) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "none"));
  EXPECT_FALSE(fs::exists(dir / "t.h5"));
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
  EXPECT_EQ(r.out,  // in file order
            "Annotations/00001.xml:21:3: warning: [relation-one-sided] object 3 (pen) rests on 1 "
            "(notebook), but 1 does not list 3 in <children>\n"
            "Annotations/00001.xml:29:3: error: [box-outside-image] box (120, 140, 700, 330) "
            "reaches beyond the 640x480 image (1-based: 1..640, 1..480)\n"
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
  EXPECT_EQ(j["findings"][1], nlohmann::json::parse(
                                  R"J({"code": "box-outside-image", "severity": "error",
                     "file": "Annotations/00001.xml", "line": 29, "column": 3, "object": 1,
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

// --- vmrd eval -------------------------------------------------------------------------------

const fs::path kGolden = testing::fixtures_dir() / "eval-golden";
const fs::path kEvalExample = testing::test_data_dir() / "eval-example";

std::string eval_golden(const std::string& extra) {
  return "eval " + q(kGolden) + " --split test --pred " + q(kGolden / "predictions.json") + " " +
         extra;
}

using testing::expect_near_json;

TEST(VmrdCli, EvalReproducesTheGoldenMetrics) {
  const Result r = vmrd(eval_golden("--json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto actual = nlohmann::json::parse(r.out);
  const auto expected = nlohmann::json::parse(read_file(kGolden / "expected-metrics.json"));
  expect_near_json(actual, expected, "");
  EXPECT_EQ(actual["relation_score_threshold"], 0.5);
  EXPECT_EQ(actual["ap_method"], "voc07");
}

TEST(VmrdCli, EvalTableReadsLikeThePaper) {
  const Result r = vmrd(eval_golden(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("      mAP     Rel.  Obj. Rec.  Obj. Prec.     Img.\n"
                       "    73.35    95.27      65.89       64.54    35.00\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("  screwdriver          46.81             19          1          20\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("        7      13        1     7.69\n"), std::string::npos) << r.out;
}

TEST(VmrdCli, EvalOptions) {
  Result r = vmrd(eval_golden("--json --rel-threshold 0.9"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["relation_score_threshold"], 0.9);
  EXPECT_LT(j["obj_recall"].get<double>(), 0.6589147286821705);   // fewer detections kept
  EXPECT_NEAR(j["mAP"].get<double>(), 0.733543593938509, 1e-12);  // the mAP does not change
  r = vmrd(eval_golden("--json --ap area"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ap_method"], "area");
  EXPECT_NE(j["mAP"].get<double>(), 0.733543593938509);
  EXPECT_NEAR(j["obj_recall"].get<double>(), 0.6589147286821705, 1e-12);
  // A class list of one's own: its order is the matching order and the order of ap_per_class.
  testing::TempDir dir;
  std::string reversed;
  for (auto it = vmrd_classes().rbegin(); it != vmrd_classes().rend(); ++it) {
    reversed += *it + "\n";
  }
  testing::write_text(dir / "classes.txt", reversed);
  r = vmrd(eval_golden("--json --classes " + q(dir / "classes.txt")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ordered = nlohmann::ordered_json::parse(r.out);
  EXPECT_EQ(ordered["ap_per_class"].begin().key(), "watch");
  j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["mAP"].get<double>(), 0.733543593938509, 1e-12);
  r = vmrd(eval_golden("--classes " + q(dir / "missing.txt")));
  EXPECT_EQ(r.exit_code, 2);
}

TEST(VmrdCli, EvalRefusesBadPredictionsNamingTheEntry) {
  testing::TempDir dir;
  auto run = [&](const std::string& text) {
    testing::write_text(dir / "pred.json", text);
    return vmrd("eval " + q(kGolden) + " --split test --pred " + q(dir / "pred.json"));
  };
  const std::string file = (dir / "pred.json").string();
  Result r = run("{\"format\": \"vmrd-predictions\",\n \"version\": 1,\n \"images\": [}");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, file +
                       ":3:13: not valid JSON: syntax error while parsing value - unexpected "
                       "'}'; expected '[', '{', or a literal\n");
  r = run(R"({"format": "vmrd-predictions", "version": 1, "images": [{"id": "00003",
             "detections": [{"label": "cupp", "score": 0.5, "box": [1, 2, 3, 4]}]}]})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, file +
                       ": image \"00003\" (images[0]), detections[0]: unknown class \"cupp\": "
                       "not one of the 31 VMRD classes\n");
  r = run(R"({"format": "vmrd-predictions", "version": 1, "images": [{"id": "99999"}]})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, file + ": image \"99999\" (images[0]): not an image of split \"test\"\n");
  r = run(R"({"format": "vmrd-predictions", "version": 3, "images": []})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, file + ": version 3 is not supported: this reader knows version 1\n");
  r = vmrd("eval " + q(kGolden) + " --split test --pred " + q(dir / "none.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "none.json").string() + ": cannot read"), std::string::npos) << r.err;
  r = vmrd("eval " + q(kGolden) + " --pred " + q(dir / "pred.json"));  // no --split
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--split is required"), std::string::npos) << r.err;
  r = vmrd("eval " + q(kGolden) + " --split nope --pred " + q(kGolden / "predictions.json"));
  EXPECT_EQ(r.exit_code, 2);
}

// docs/evaluation.md shows the output of its worked example: it must be what the program prints.
TEST(VmrdCli, EvalWorkedExampleMatchesTheDocs) {
  const fs::path source = testing::test_data_dir().parent_path().parent_path();
  const std::string page = read_file(source / "docs/evaluation.md");
  const std::string marker =
      "<!-- output of: vmrd eval tests/data/eval-example --split test --pred "
      "tests/data/eval-example/predictions.json -->\n```\n";
  const std::size_t at = page.find(marker);
  ASSERT_NE(at, std::string::npos);
  const std::size_t begin = at + marker.size();
  const std::string shown = page.substr(begin, page.find("```\n", begin) - begin);
  testing::TempDir dir;
  const std::string cmd = "cd " + q(source) + " && " + std::string(VMRD_EXE) +
                          " eval tests/data/eval-example --split test --pred "
                          "tests/data/eval-example/predictions.json >" +
                          (dir / "out").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(read_file(dir / "out"), shown);
}

// --- vmrd render -----------------------------------------------------------------------------

TEST(VmrdCli, RenderWritesAPngOfTheSizeItReportsTheSameEachTime) {
  testing::TempDir dir;
  const fs::path out = dir / "00002.png";
  Result r = vmrd("render " + q(kSample) + " 00002 -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const ImageHeader h = read_image_header(out);
  EXPECT_EQ(h.format, "png");
  EXPECT_GT(h.width, 640);  // the image and the panel beside it
  EXPECT_GE(h.height, 480);
  EXPECT_EQ(r.out, "wrote " + out.string() + " (" + std::to_string(h.width) + "x" +
                       std::to_string(h.height) + ")\n");
  const std::string first = read_file(out);
  r = vmrd("render " + q(kSample) + " 00002 --output " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(out), first);
}

TEST(VmrdCli, RenderDrawsPredictions) {
  testing::TempDir dir;
  Result r = vmrd("render " + q(kEvalExample) + " 00001 -o " + q(dir / "gt.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = vmrd("render " + q(kEvalExample) + " 00001 -o " + q(dir / "pred.png") + " --pred " +
           q(kEvalExample / "predictions.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageHeader gt = read_image_header(dir / "gt.png");
  const ImageHeader pred = read_image_header(dir / "pred.png");
  EXPECT_EQ(r.out, "wrote " + (dir / "pred.png").string() + " (" + std::to_string(pred.width) +
                       "x" + std::to_string(pred.height) + "; predictions with score >= 0.5)\n");
  EXPECT_GT(pred.height, gt.height);  // the predicted tree under the ground truth's
  r = vmrd("render " + q(kEvalExample) + " 00001 -o " + q(dir / "low.png") + " --pred " +
           q(kEvalExample / "predictions.json") + " --rel-threshold 0.25");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("predictions with score >= 0.25)"), std::string::npos) << r.out;
  EXPECT_NE(read_file(dir / "low.png"), read_file(dir / "pred.png"));  // the knife's detection
}

TEST(VmrdCli, RenderAnImageThePredictionsDoNotMentionIsDrawnWithANote) {
  testing::TempDir dir;
  testing::write_text(dir / "pred.json",
                      R"({"format": "vmrd-predictions", "version": 1, "images": [{"id": "7"}]})");
  const Result r = vmrd("render " + q(kSample) + " 00002 -o " + q(dir / "a.png") + " --pred " +
                        q(dir / "pred.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "warning: " + (dir / "pred.json").string() +
                       " has no image \"00002\": no predictions drawn\n");
  EXPECT_TRUE(fs::exists(dir / "a.png"));
}

TEST(VmrdCli, RenderACycleIsAWarningAndStillAPicture) {
  testing::TempDir dir;
  testing::write_text(dir / "ds/Annotations/1.xml",
                      "<annotation><object><name>box</name><bndbox><xmin>100</xmin><ymin>100</ymin>"
                      "<xmax>300</xmax><ymax>300</ymax></bndbox><index>1</index><father><num>2"
                      "</num></father><children><num>2</num></children></object>\n<object><name>"
                      "cup</name><bndbox><xmin>200</xmin><ymin>200</ymin><xmax>400</xmax><ymax>400"
                      "</ymax></bndbox><index>2</index><father><num>1</num></father><children>"
                      "<num>1</num></children></object></annotation>");
  fs::create_directories(dir / "ds/JPEGImages");
  fs::copy_file(kSample / "JPEGImages/00001.jpg", dir / "ds/JPEGImages/1.jpg");
  const Result r = vmrd("render " + q(dir / "ds") + " 1 -o " + q(dir / "a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "warning: the relations form a cycle (each rests on the next): 1 -> 2 -> 1; the "
            "objects on or under it have no pick layer (\"?\")\n");
  EXPECT_EQ(read_image_header(dir / "a.png").format, "png");
}

TEST(VmrdCli, RenderErrorsNameTheFile) {
  testing::TempDir dir;
  // No such annotation.
  Result r = vmrd("render " + q(kSample) + " 99999 -o " + q(dir / "a.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (kSample / "Annotations/99999.xml").string() +
                       ": cannot read: No such file or directory\n");
  // An annotation without its image.
  testing::write_text(dir / "ds/Annotations/1.xml", read_file(kSample / "Annotations/00002.xml"));
  r = vmrd("render " + q(dir / "ds") + " 1 -o " + q(dir / "a.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "ds/JPEGImages/1.jpg").string() +
                       ": cannot read the image: No such file or directory\n");
  // An annotation that does not parse.
  testing::write_text(dir / "ds/Annotations/2.xml", "<annotation><object>");
  r = vmrd("render " + q(dir / "ds") + " 2 -o " + q(dir / "a.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind((dir / "ds/Annotations/2.xml").string() + ":1:", 0), 0u) << r.err;
  // Predictions that cannot be read, or are not JSON.
  r = vmrd("render " + q(kSample) + " 00002 -o " + q(dir / "a.png") + " --pred " +
           q(dir / "none.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind((dir / "none.json").string() + ": cannot read", 0), 0u) << r.err;
  testing::write_text(dir / "bad.json", "{\"format\": \"vmrd-predictions\",\n \"version\": 1,\n}");
  r = vmrd("render " + q(kSample) + " 00002 -o " + q(dir / "a.png") + " --pred " +
           q(dir / "bad.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind((dir / "bad.json").string() + ":3:1: not valid JSON", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  // No -o.
  r = vmrd("render " + q(kSample) + " 00002");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--output is required"), std::string::npos) << r.err;
}

TEST(VmrdCli, RenderRefusesToWriteOverTheInputImage) {
  testing::TempDir dir;
  fs::create_directories(dir / "ds/Annotations");
  fs::create_directories(dir / "ds/JPEGImages");
  fs::copy_file(kSample / "Annotations/00002.xml", dir / "ds/Annotations/00002.xml");
  fs::copy_file(kSample / "JPEGImages/00002.jpg", dir / "ds/JPEGImages/00002.jpg");
  const std::string before = read_file(dir / "ds/JPEGImages/00002.jpg");
  const fs::path image = dir / "ds/JPEGImages/00002.jpg";
  Result r = vmrd("render " + q(dir / "ds") + " 00002 -o " + q(image));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, image.string() + ": refusing to write over the input image\n");
  EXPECT_EQ(read_file(image), before);
  r = vmrd("render " + q(dir / "ds") + " 00002 -o " + q(dir / "a.jpg"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "a.jpg").string() + ": the picture is a PNG file: name it FILE.png\n");
}

// --- vmrd synth ------------------------------------------------------------------------------

TEST(VmrdCli, SynthWritesAValidDatasetAndRefusesToOverwrite) {
  testing::TempDir dir;
  Result r = vmrd("synth " + q(dir / "s") + " --images 12 --seed 4 --max-objects 4 --urdf");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("wrote 12 images to " + (dir / "s").string() + " (", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(", and a URDF scene per image\n"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "s" / "Scenes" / "00012.urdf"));
  EXPECT_EQ(read_image_header(dir / "s" / "JPEGImages" / "00001.jpg").width, 640);
  r = vmrd("validate " + q(dir / "s"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, "12 annotations checked: no findings\n");
  const std::string first = read_file(dir / "s" / "Annotations" / "00007.xml");
  r = vmrd("synth " + q(dir / "s") + " --images 12 --seed 4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "s").string() +
                       ": folder exists and is not empty (use --force to write into it)\n");
  // The same options, another thread count: the same bytes.
  r = vmrd("synth " + q(dir / "t") + " --images 12 --seed 4 --max-objects 4 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "t" / "Annotations" / "00007.xml"), first);
  r = vmrd("synth " + q(dir / "u") + " --images 2 --seed 1 --size 640by480");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "vmrd synth: --size must be WIDTHxHEIGHT, e.g. 640x480, not \"640by480\"\n");
  r = vmrd("synth " + q(dir / "v") + " --images 2 --seed 1 --size 320x240");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_image_header(dir / "v" / "JPEGImages" / "00002.jpg").width, 320);
}

// The models of the classes in the scenes of a synthetic dataset (its --urdf output): class ->
// the model sources seen.
std::map<std::string, std::set<std::string>> scene_models(const fs::path& root) {
  std::map<std::string, std::set<std::string>> out;
  for (const auto& e : fs::directory_iterator(root / "Scenes")) {
    if (e.path().extension() != ".urdf") continue;
    const std::string text = read_file(e.path());
    for (std::size_t at = text.find(" class=\""); at != std::string::npos;
         at = text.find(" class=\"", at + 1)) {
      const std::size_t from = at + 8, to = text.find('"', from);
      const std::size_t source = text.find("source=\"", to) + 8;
      out[text.substr(from, to - from)].insert(
          text.substr(source, text.find('"', source) - source));
    }
  }
  return out;
}

TEST(VmrdCli, SynthWithUserObjects) {
  testing::TempDir dir;
  // A cup of one's own: a plain red cylinder; and a spoon, a class VMRD does not have.
  const std::string body =
      "<visual><geometry><cylinder radius=\"0.04\" length=\"0.1\"/></geometry><material "
      "name=\"red\"><color rgba=\"0.9 0.1 0.1 1\"/></material></visual><inertial>"
      "<mass value=\"0.2\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" "
      "iyz=\"0\" izz=\"1e-4\"/></inertial>";
  testing::write_text(
      dir / "objects" / "red_cup.urdf",
      "<robot name=\"cup\"><link name=\"grasp_body\">" + body + "</link></robot>\n");
  const fs::path cup = dir / "objects" / "red_cup.urdf";

  // replace: every cup in the output is this one.
  Result r = vmrd("synth " + q(dir / "s") + " --images 30 --seed 2 --urdf --objects " +
                  q(dir / "objects") + " --objects-mode replace");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("classes.txt"), std::string::npos) << r.out;  // no new class
  std::map<std::string, std::set<std::string>> seen = scene_models(dir / "s");
  EXPECT_EQ(seen["cup"], std::set<std::string>{cup.string()});
  EXPECT_EQ(read_file(dir / "s" / "classes.txt").size(), 246u);  // the 31 classes

  // add (the default): the builtin cups and their variants stay beside it.
  testing::write_text(dir / "objects" / "spoon.urdf",
                      "<robot name=\"spoon\"><link name=\"bowl\">" + body + "</link></robot>\n");
  r = vmrd("synth " + q(dir / "a") + " --images 60 --seed 2 --urdf --objects " +
           q(dir / "objects"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nclasses.txt: the 31 VMRD classes and 1 more: \"spoon\"\n"),
            std::string::npos)
      << r.out;
  seen = scene_models(dir / "a");
  EXPECT_GE(seen["cup"].size(), 2u);
  for (const std::string& source : seen["cup"]) {
    EXPECT_TRUE(source == cup.string() || source.rfind("builtin:cup", 0) == 0) << source;
  }
  EXPECT_GT(seen["cup"].size(), seen["cup"].count(cup.string()));  // builtin cups too
  EXPECT_EQ(seen["spoon"], std::set<std::string>{(dir / "objects" / "spoon.urdf").string()});
  const std::string classes = read_file(dir / "a" / "classes.txt");
  EXPECT_EQ(classes.substr(classes.size() - 12), "watch\nspoon\n");
  r = vmrd("validate " + q(dir / "a"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, "60 annotations checked: no findings\n");

  // A model that is not one: exit 2 naming the file.
  testing::write_text(dir / "bad" / "spoon.urdf",
                      "<robot name=\"spoon\"><link name=\"a\"/></robot>");
  r = vmrd("synth " + q(dir / "t") + " --images 2 --seed 2 --objects " + q(dir / "bad"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind((dir / "bad" / "spoon.urdf").string() + ": ", 0), 0u) << r.err;
  // The mode: add or replace, and only with --objects.
  r = vmrd("synth " + q(dir / "t") + " --images 2 --seed 2 --objects " + q(dir / "objects") +
           " --objects-mode merge");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--objects-mode"), std::string::npos) << r.err;
  r = vmrd("synth " + q(dir / "t") + " --images 2 --seed 2 --objects-mode replace");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--objects"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "t"));
}

TEST(VmrdCli, ExportTensorsWritesRefusesToOverwriteAndNamesAMissingImage) {
  testing::TempDir dir;
  const fs::path out = dir / "t.h5";
  Result r = vmrd("export-tensors " + q(kSample) + " --split trainval --size 32 -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("wrote 7 images (32x32), ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(" to " + out.string() + " ("), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_regular_file(out));

  r = vmrd("export-tensors " + q(kSample) + " --split trainval --size 32 -o " + q(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, out.string() + ": exists (use --force to replace it)\n");
  r = vmrd("export-tensors " + q(kSample) + " --split test --size 32 -o " + q(out) +
           " --force --compress");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("wrote 1 image (32x32), ", 0), 0u) << r.out;

  const fs::path copy = dir / "ds";
  fs::copy(kSample, copy, fs::copy_options::recursive);
  fs::remove(copy / "JPEGImages" / "00003.jpg");
  r = vmrd("export-tensors " + q(copy) + " --split trainval -o " + q(dir / "u.h5"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (copy / "JPEGImages" / "00003.jpg").string() +
                       ": cannot read the image: No such file or directory\n");
  EXPECT_FALSE(fs::exists(dir / "u.h5"));

  r = vmrd("export-tensors " + q(kSample) + " --split nope -o " + q(dir / "v.h5"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nope.txt"), std::string::npos) << r.err;
}

TEST(VmrdCli, ConvertCocoRoundTrip) {
  testing::TempDir dir;
  Result r = vmrd("convert --from vmrd --to coco " + q(kSample) + " -o " + q(dir / "coco.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(
      r.out.rfind("wrote " + (dir / "coco.json").string() + " (coco): 8 images, 33 objects, ", 0),
      0u)
      << r.out;
  // Grasps ride along (vmrd_grasps): nothing is dropped.
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(read_file(dir / "coco.json"));
  EXPECT_EQ(j["images"].size(), 8u);
  EXPECT_EQ(j["annotations"].size(), 33u);
  EXPECT_FALSE(j["relationships"].empty());
  // An existing file is not replaced without --force.
  r = vmrd("convert --from vmrd --to coco " + q(kSample) + " -o " + q(dir / "coco.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("file exists (use --force to replace it)"), std::string::npos) << r.err;

  r = vmrd("convert --from coco --to vmrd " + q(dir / "coco.json") + " -o " + q(dir / "back"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\ncopied 8 of 8 images\n"), std::string::npos) << r.out;
  Dataset original = load_dataset(kSample);
  Dataset back = load_dataset(dir / "back");
  back.root = original.root;
  EXPECT_EQ(back, original);
  for (const std::string& id : original.ids) {
    EXPECT_EQ(read_grasps(grasp_path(dir / "back", id)), read_grasps(grasp_path(kSample, id)))
        << id;
  }
}

TEST(VmrdCli, ConvertSplitToSceneGraphAndLabelImg) {
  testing::TempDir dir;
  Result r = vmrd("convert --from vmrd --to scene-graph " + q(kSample) + " --split test -o " +
                  q(dir / "sg.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "sg.json"));
  EXPECT_EQ(j.size(), load_dataset(kSample,
                                   [] {
                                     LoadOptions o;
                                     o.split = "test";
                                     return o;
                                   }())
                          .ids.size());
  r = vmrd("convert --from vmrd --to labelimg " + q(kSample) + " -o " + q(dir / "li"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("dropped: 16 relations (LabelImg VOC has no <father>/<children>)\n"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "li" / "00001.xml"));
  r = vmrd("convert --from labelimg --to vmrd " + q(dir / "li") + " -o " + q(dir / "vmrd"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load_dataset(dir / "vmrd").ids.size(), 8u);
}

TEST(VmrdCli, ConvertErrors) {
  testing::TempDir dir;
  testing::write_text(dir / "bad.json", "{\"images\": [\n}");
  Result r = vmrd("convert --from coco --to vmrd " + q(dir / "bad.json") + " -o " + q(dir / "o"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind((dir / "bad.json").string() + ":2:1: not valid JSON: ", 0), 0u) << r.err;
  r = vmrd("convert --from coco --to labelimg " + q(dir / "bad.json") + " -o " + q(dir / "o"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("one of --from and --to must be vmrd"), std::string::npos) << r.err;
  r = vmrd("convert --from vmrd --to pdf " + q(kSample) + " -o " + q(dir / "o"));
  EXPECT_EQ(r.exit_code, 2);
  // A non-empty output folder needs --force.
  testing::write_text(dir / "full" / "x", "x");
  r = vmrd("convert --from coco --to vmrd " +
           q(testing::test_data_dir() / "convert" / "coco" / "instances.json") + " -o " +
           q(dir / "full"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("use --force"), std::string::npos) << r.err;
  r = vmrd("convert --from coco --to vmrd " +
           q(testing::test_data_dir() / "convert" / "coco" / "instances.json") + " -o " +
           q(dir / "full") + " --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Its one polygon is the box: nothing lost, nothing said.
  EXPECT_EQ(r.err.find("segmentation"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir / "full" / "classes.txt"), "notebook\ncup\n");
}

TEST(VmrdCli, ConvertRegradCopiesTheViewsImages) {
  testing::TempDir dir;
  const fs::path input = testing::test_data_dir() / "regrad";
  Result r = vmrd("convert --from regrad --to vmrd " + q(input) + " -o " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + (dir / "out").string() +
                       " (vmrd): 4 images, 12 objects, 8 relations\n"
                       "images: looked for <scene>/<view>/rgb.jpg below " +
                       input.string() +
                       ": found 1 of 4\ncopied 1 image (<scene>/<view>/rgb.jpg) to " +
                       (dir / "out" / "JPEGImages").string() + "\n");
  EXPECT_NE(r.err.find("dropped: 2 relations with an object not visible in the view\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_file(dir / "out" / "JPEGImages" / "00001_2.jpg"),
            read_file(input / "00001" / "2" / "rgb.jpg"));
  EXPECT_EQ(list_annotation_ids(dir / "out"),
            (std::vector<std::string>{"00001_1", "00001_2", "00002_1", "00002_2"}));
  const Annotation a = read_annotation(dir / "out" / "Annotations" / "00001_1.xml");
  EXPECT_EQ(a.find(1)->parents, (std::vector<int>{2, 4}));  // the table rests on two objects
}

TEST(VmrdCli, AnnotateScriptEditsSavesAndReports) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  fs::copy(kSample, root, fs::copy_options::recursive);
  testing::write_text(dir / "s.txt",
                      "open 00002\nbox cup 10 20 60 80\nlink 5 1\nsave\nbox knife 1 1 9 9\n");
  Result r = vmrd("annotate " + q(root) + " --script " + q(dir / "s.txt"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "5\n6\n");
  EXPECT_EQ(r.err, "vmrd annotate: 1 image has unsaved changes, kept in the recovery journal (" +
                       root.string() + "/.vmrd-annotate/journal)\n");
  const Annotation a = read_annotation(root / "Annotations" / "00002.xml");
  ASSERT_NE(a.find(5), nullptr);
  EXPECT_EQ(a.find(5)->box, (Box{10, 20, 60, 80}));
  EXPECT_EQ(a.find(5)->parents, std::vector<int>{1});
  EXPECT_EQ(a.find(6), nullptr);  // not saved

  // The next start reports the journalled edit and runs nothing until told what to do with it.
  testing::write_text(dir / "t.txt", "save\n");
  r = vmrd("annotate " + q(root) + " --script " + q(dir / "t.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "vmrd annotate: the recovery journal (" + root.string() +
                       "/.vmrd-annotate/journal) holds unsaved edits of an earlier session for 1 "
                       "image: 00002\nvmrd annotate: run again with --recover to restore them, or "
                       "--discard-recovery to drop them\n");
  r = vmrd("annotate " + q(root) + " --script " + q(dir / "t.txt") + " --recover");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_annotation(root / "Annotations" / "00002.xml").find(6), nullptr);
  EXPECT_FALSE(fs::exists(root / ".vmrd-annotate" / "journal" / "00002.xml"));
}

TEST(VmrdCli, AnnotateScriptErrors) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  fs::copy(kSample, root, fs::copy_options::recursive);
  // A bad line: nothing runs, exit 2.
  testing::write_text(dir / "bad.txt", "box cup 1 1 5 5\nsave\njump 3\n");
  Result r = vmrd("annotate " + q(root) + " --script " + q(dir / "bad.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "bad.txt").string() + ":3:1: unknown command \"jump\"\n");
  EXPECT_EQ(read_annotation(root / "Annotations" / "00001.xml").objects.size(), 3u);
  // A refused command: exit 1, the rest not run.
  testing::write_text(dir / "refused.txt", "link 1 3\nbox cup 1 1 5 5\nsave\n");
  r = vmrd("annotate " + q(root) + " --script " + q(dir / "refused.txt"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, (dir / "refused.txt").string() +
                       ":1: link 1 3: 1 cannot rest on 3: that would make the cycle 1 -> 3 -> 1\n");
  EXPECT_EQ(read_annotation(root / "Annotations" / "00001.xml").objects.size(), 3u);
  // --keep-going runs the rest; the status stays 1.
  r = vmrd("annotate " + q(root) + " --script " + q(dir / "refused.txt") + " --keep-going");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(read_annotation(root / "Annotations" / "00001.xml").objects.size(), 4u);
  // Without a display and without a script.
  r = testing::run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(VMRD_EXE) +
                           " annotate " + q(root));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "vmrd annotate: no display (DISPLAY is not set): run it on a desktop, or use --script "
            "FILE without one\n");
}

}  // namespace
}  // namespace vmrd

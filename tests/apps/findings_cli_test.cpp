// Output that never breaks: bytes that are not UTF-8 anywhere in a dataset give valid JSON from
// every command (and an invalid-utf8 finding from validate); a duplicate id in a split list is
// one rule for validate and eval.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "apps/cli_data.hpp"
#include "json_output.hpp"
#include "program.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/utf8.hpp"

namespace vmrd {
namespace {

using testing::q;
using testing::vmrd;

namespace fs = std::filesystem;
using Result = testing::CommandResult;
using json = nlohmann::json;

using testing::kSample;

// The sample (8 images; test.txt holds 00008, trainval.txt the others), copied.
fs::path sample_copy(const testing::TempDir& dir) {
  const fs::path root = dir / "ds";
  fs::copy(kSample, root, fs::copy_options::recursive);
  testing::write_text(dir / "pred.json",
                      "{\"format\": \"vmrd-predictions\", \"version\": 1, "
                      "\"images\": []}\n");
  return root;
}

void replace_once(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = read_file(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  testing::write_text(file, text);
}

// Parses `text` as JSON (nlohmann refuses strings that are not UTF-8), or fails the test.
json parsed(const std::string& text, const std::string& what) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    ADD_FAILURE() << what << ": not valid JSON: " << e.what() << "\n" << text.substr(0, 2000);
    return nullptr;
  }
}

struct Corruption {
  const char* what;
  std::function<void(const fs::path& root)> apply;
  // The invalid-utf8 finding validate must give: its file, and its line (0: none).
  std::string file;
  int line;
  std::string split = "test";      // the split eval is given
  std::string order_id = "00001";  // the image order is given
  bool eval_refuses = false;       // the data cannot be evaluated (exit 2, message escaped)
};

TEST(FindingsCli, BytesThatAreNotUtf8GiveValidJsonEverywhere) {
  const std::string ff = "\xFF";
  const std::vector<Corruption> cases = {
      {"a <name>",
       [&](const fs::path& root) {
         replace_once(root / "Annotations/00001.xml", "<name>pen</name>",
                      "<name>pe" + ff + "n</name>");
       },
       "Annotations/00001.xml", 10, "trainval", "00001", true},
      {"another element's text",
       [&](const fs::path& root) {
         replace_once(root / "Annotations/00008.xml", "Unspecified", "Unspec" + ff + "ified");
       },
       "Annotations/00008.xml", 11, "test", "00008"},
      {"an id (the file names and the split list)",
       [&](const fs::path& root) {
         for (const char* sub :
              {"Annotations/00008.xml", "JPEGImages/00008.jpg", "Grasps/00008.txt"}) {
           std::string to =
               std::string(sub).replace(std::string(sub).find("00008"), 5, "0" + ff + "8");
           fs::rename(root / sub, root / to);
         }
         testing::write_text(root / "ImageSets/Main/test.txt", "0" + ff + "8\n");
       },
       "ImageSets/Main/test.txt", 1, "test", "0" + ff + "8"},
      {"classes.txt",
       [&](const fs::path& root) {
         std::string text;
         for (const std::string& c : vmrd_classes()) text += c + "\n";
         testing::write_text(root / "classes.txt", text + "g" + ff + "lass\n");
       },
       "classes.txt", 32},
      {"a split list's name",
       [&](const fs::path& root) {
         fs::rename(root / "ImageSets/Main/test.txt", root / ("ImageSets/Main/te" + ff + "st.txt"));
       },
       "ImageSets/Main/te" + ff + "st.txt", 0, "te" + ff + "st"},
      {"a split list's line",
       [&](const fs::path& root) {
         replace_once(root / "ImageSets/Main/trainval.txt", "00002\n", "00002\n0" + ff + "9\n");
       },
       "ImageSets/Main/trainval.txt", 3, "trainval", "00002", true},
  };
  for (const Corruption& c : cases) {
    SCOPED_TRACE(c.what);
    testing::TempDir dir;
    const fs::path root = sample_copy(dir);
    c.apply(root);

    // validate --json: the finding, escaped, and exit 1 (an error under --fail-on error).
    Result r = vmrd("validate " + q(root) + " --json");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, "");
    json j = parsed(r.out, "validate --json");
    const std::string file = escape_invalid_utf8(c.file);
    bool found = false;
    for (const json& f : j["findings"]) {
      if (f["code"] == "invalid-utf8" && f["file"] == file &&
          f["line"] == (c.line ? json(c.line) : json(nullptr))) {
        found = true;
        EXPECT_EQ(f["severity"], "error");
      }
    }
    EXPECT_TRUE(found) << r.out;
    EXPECT_GE(j["summary"]["by_code"]["invalid-utf8"].get<int>(), 1);
    // The text output, escaped as well.
    r = vmrd("validate " + q(root));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(is_valid_utf8(r.out)) << r.out;
    EXPECT_NE(r.out.find(file + (c.line ? ":" + std::to_string(c.line) + ":" : ": ")),
              std::string::npos)
        << r.out;

    // stats --json: valid, exit 0.
    r = vmrd("stats " + q(root) + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    j = parsed(r.out, "stats --json");
    EXPECT_EQ(j["images"], 8);
    r = vmrd("stats " + q(root));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(is_valid_utf8(r.out)) << r.out;

    // order --json.
    r = vmrd("order " + q(root) + " " + q(c.order_id) + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    parsed(r.out, "order --json");

    // eval --json: valid JSON, or a refusal (exit 2) whose message is escaped.
    r = vmrd("eval " + q(root) + " --split " + q(c.split) + " --pred " + q(dir / "pred.json") +
             " --json");
    if (c.eval_refuses) {
      EXPECT_EQ(r.exit_code, 2) << r.out;
      EXPECT_EQ(r.out, "");
      EXPECT_TRUE(is_valid_utf8(r.err)) << r.err;
      EXPECT_NE(r.err.find("\\xFF"), std::string::npos) << r.err;
    } else {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      j = parsed(r.out, "eval --json");
      EXPECT_EQ(j["images"], c.split == "trainval" ? 7 : 1);
    }
  }
}

TEST(FindingsCli, EscapedStringsSayWhichBytesTheyWere) {
  testing::TempDir dir;
  const fs::path root = sample_copy(dir);
  std::string text;
  for (const std::string& c : vmrd_classes()) text += c + "\n";
  testing::write_text(root / "classes.txt", text + "g\xFFlass\n");
  replace_once(root / "Annotations/00001.xml", "<name>pen</name>", "<name>pe\xFEn</name>");

  Result r = vmrd("validate " + q(root) + " --json");
  const json v = parsed(r.out, "validate --json");
  ASSERT_GE(v["findings"].size(), 3u) << r.out;
  const json class_list_byte = json::parse(R"js({"code": "invalid-utf8", "severity": "error",
      "file": "classes.txt", "line": 32, "column": 2, "object": null,
      "message": "byte \\xFF is not UTF-8 (the file must be UTF-8)"})js");
  EXPECT_EQ(v["findings"][0], class_list_byte);
  const json unknown_class = json::parse(R"js({"code": "unknown-class", "severity": "error",
      "file": "Annotations/00001.xml", "line": 10, "column": 3, "object": 3,
      "message": "class 'pe\\xFEn' is not in the class list"})js");
  EXPECT_EQ(v["findings"][1], unknown_class);
  EXPECT_EQ(v["findings"][2]["code"], "invalid-utf8");
  EXPECT_EQ(v["findings"][2]["column"], 11);

  r = vmrd("stats " + q(root) + " --json");
  const json s = parsed(r.out, "stats --json");
  EXPECT_EQ(s["objects_per_class"]["g\\xFFlass"], 0);
  EXPECT_EQ(s["objects_per_class"]["pe\\xFEn"], 1);  // the unknown class, by its key

  replace_once(root / "Annotations/00001.xml", "<name>pe\xFEn</name>", "<name>pen</name>");
  r = vmrd("eval " + q(root) + " --split test --pred " + q(dir / "pred.json") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json e = parsed(r.out, "eval --json");
  EXPECT_TRUE(e["ap_per_class"].contains("g\\xFFlass")) << r.out;
  EXPECT_TRUE(e["counts"]["per_class"].contains("g\\xFFlass")) << r.out;
  r = vmrd("eval " + q(root) + " --split test --pred " + q(dir / "pred.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_valid_utf8(r.out));
}

TEST(FindingsCli, DumpJsonEscapesEveryStringAndKey) {
  nlohmann::ordered_json j;
  j["a\xFF"] = "b\xFE";
  j["list"] = {"ok", "c\xC3(", 3, nullptr};
  j["nested"]["k\xE9y"] = {{"x", "\xF0\x9F\x8D"}};
  j["valid"] = "caf\xC3\xA9";
  EXPECT_THROW(j.dump(), nlohmann::json::type_error);  // what nlohmann does alone
  const std::string text = cli::dump_json(j);
  EXPECT_EQ(text,
            "{\"a\\\\xFF\":\"b\\\\xFE\",\"list\":[\"ok\",\"c\\\\xC3(\",3,null],"
            "\"nested\":{\"k\\\\xE9y\":{\"x\":\"\\\\xF0\\\\x9F\\\\x8D\"}},"
            "\"valid\":\"caf\xC3\xA9\"}");
  EXPECT_EQ(json::parse(text)["a\\xFF"], "b\\xFE");
}

// One rule for an id given twice in a split list: an error, named by its list and line, for
// validate as for eval.
TEST(FindingsCli, DuplicateSplitIdIsOneErrorForValidateAndEval) {
  testing::TempDir dir;
  const fs::path root = sample_copy(dir);
  testing::write_text(root / "ImageSets/Main/test.txt", "00008\n00008\n");
  Result r = vmrd("validate " + q(root) + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json v = parsed(r.out, "validate --json");
  ASSERT_EQ(v["findings"].size(), 1u) << r.out;
  const json duplicate = json::parse(R"js({"code": "split-duplicate-id", "severity": "error",
      "file": "ImageSets/Main/test.txt", "line": 2, "column": 1, "object": null,
      "message": "id '00008' is already at line 1"})js");
  EXPECT_EQ(v["findings"][0], duplicate);
  r = vmrd("eval " + q(root) + " --split test --pred " + q(dir / "pred.json") + " --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, (root / "ImageSets/Main/test.txt").string() +
                       ":2:1: id '00008' is already at line 1\n");
  for (const std::string& command :
       {"stats " + q(root) + " --split test",
        "export-tensors " + q(root) + " --split test -o " + q(dir / "t.h5")}) {
    r = vmrd(command);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_EQ(r.err, (root / "ImageSets/Main/test.txt").string() +
                         ":2:1: id '00008' is already at line 1\n")
        << command;
  }
  EXPECT_FALSE(fs::exists(dir / "t.h5"));
}

}  // namespace
}  // namespace vmrd

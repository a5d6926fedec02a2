// `vmrd split`, run as a user runs it: what it refuses (exit 2, nothing written, a message naming
// what is wrong), what it does with the lists of an earlier split, and what it writes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <string>

#include "apps/cli_data.hpp"
#include "program.hpp"
#include "support/random_annotation.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_sets.hpp"

namespace vmrd {
namespace {

using testing::q;
using testing::vmrd;

namespace fs = std::filesystem;

using Result = testing::CommandResult;

using testing::kSmall;

// Every file under `dir` (relative path -> content), to show that a refusal wrote nothing.
std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(e.path(), dir).string();
    files[name] = e.is_regular_file() ? read_file(e.path()) : "<folder>";
  }
  return files;
}

// A dataset of `images` random annotations with no split lists.
fs::path dataset_without_lists(const testing::TempDir& dir, int images) {
  const fs::path root = dir / "ds";
  testing::write_random_dataset(root, images, 3);
  fs::remove_all(root / "ImageSets");
  return root;
}

TEST(SplitCli, RefusesNamesThatAreNotTwoPlainNames) {
  testing::TempDir dir;
  const fs::path root = dataset_without_lists(dir, 10);
  const std::string hint = "\nRun 'vmrd split --help' for usage.\n";
  const std::string plain =
      " is not a plain name (letters, digits, _, - and .; not starting with ., without .., at most "
      "200 characters)";
  const auto before = files_under(dir.path());
  for (const auto& [names, message] : {
           std::pair<std::string, std::string>{"../../../escaped,test",
                                               "--names: '../../../escaped'" + plain},
           {"trainval,../test", "--names: '../test'" + plain},
           {"a/b,test", "--names: 'a/b'" + plain},
           {"..,test", "--names: '..'" + plain},
           {".hidden,test", "--names: '.hidden'" + plain},
           {"train..old,test", "--names: 'train..old'" + plain},
           {"'tr ain,test'", "--names: 'tr ain'" + plain},
           {"train,t\\\\est", "--names: 't\\est'" + plain},
           {"train,caf\xc3\xa9", "--names: 'caf\xc3\xa9'" + plain},
           {std::string(201, 'a') + ",test", "--names: '" + std::string(201, 'a') + "'" + plain},
           {"train,", "--names takes two names, like trainval,test"},
           {",test", "--names takes two names, like trainval,test"},
           {"train", "--names takes two names, like trainval,test"},
           {"a,b,c", "--names takes two names, like trainval,test"},
           {"''", "--names takes two names, like trainval,test"},
           {"test,test", "--names needs two different names, not 'test' and 'test'"},
           {"Test,test",
            "--names needs two different names, not 'Test' and 'test' (one file where letter "
            "case does not count)"},
       }) {
    const Result r =
        vmrd("split " + q(root) + " --test-ratio 0.3 --seed 1 --force --names " + names);
    EXPECT_EQ(r.exit_code, 2) << names;
    EXPECT_EQ(r.err, "vmrd split: " + message + hint) << names;
    EXPECT_EQ(r.out, "") << names;
  }
  EXPECT_EQ(files_under(dir.path()), before);
  // Letters, digits, _, - and . are fine.
  const Result r =
      vmrd("split " + q(root) + " --test-ratio 0.3 --seed 1 --names v2.train_A,v2-test");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(root / "ImageSets/Main/v2.train_A.txt"));
  EXPECT_TRUE(fs::exists(root / "ImageSets/Main/v2-test.txt"));
}

TEST(SplitCli, RefusesAnEmptyDataset) {
  testing::TempDir dir;
  const fs::path root = dir / "empty";
  fs::create_directories(root / "Annotations");
  const auto before = files_under(dir.path());
  const Result r = vmrd("split " + q(root) + " --test-ratio 0.3 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "vmrd split: " + root.string() + ": no annotations to split (" +
                       (root / "Annotations").string() + " has no .xml files)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(files_under(dir.path()), before);
}

TEST(SplitCli, RefusesARatioThatLeavesASplitEmpty) {
  testing::TempDir dir;
  const fs::path root = dataset_without_lists(dir, 10);
  const auto before = files_under(dir.path());
  const std::string range = "; with 10 images, a ratio in [0.05, 0.95) leaves neither empty\n";
  for (const auto& [ratio, message] : {
           std::pair<std::string, std::string>{"0.01", "gives test 0 of 10 images and trainval 10"},
           {"0.0499", "gives test 0 of 10 images and trainval 10"},
           {"0.95", "gives test 10 of 10 images and trainval 0"},
           {"0.99", "gives test 10 of 10 images and trainval 0"},
       }) {
    const Result r = vmrd("split " + q(root) + " --test-ratio " + ratio + " --seed 1");
    EXPECT_EQ(r.exit_code, 2) << ratio;
    EXPECT_EQ(r.err, "vmrd split: --test-ratio " + ratio + " " + message + range) << ratio;
    EXPECT_EQ(r.out, "") << ratio;
  }
  EXPECT_EQ(files_under(dir.path()), before);
  // The ends of the range: one image in test, one in trainval.
  Result r = vmrd("split " + q(root) + " --test-ratio 0.05 --seed 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_image_set(root / "ImageSets/Main/test.txt").size(), 1u);
  r = vmrd("split " + q(root) + " --test-ratio 0.9499 --seed 1 --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_image_set(root / "ImageSets/Main/trainval.txt").size(), 1u);
  // Open bounds: 0 and 1 are refused by the option check, with what it takes.
  for (const std::string ratio : {"0", "1", "-0.5"}) {
    r = vmrd("split " + q(root) + " --test-ratio " + ratio + " --seed 1 --force");
    EXPECT_EQ(r.exit_code, 2) << ratio;
    EXPECT_EQ(r.err.rfind("vmrd split: --test-ratio: a number in (0, 1), not '" + ratio + "'\n", 0),
              0u)
        << r.err;
  }
}

TEST(SplitCli, RefusesASingleImage) {
  testing::TempDir dir;
  const fs::path root = dataset_without_lists(dir, 1);
  const Result r = vmrd("split " + q(root) + " --test-ratio 0.5 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "vmrd split: " + root.string() +
                       " has 1 image; two splits need at least 2 (one in each)\n");
  EXPECT_FALSE(fs::exists(root / "ImageSets"));
}

TEST(SplitCli, RefusesOneGroup) {
  testing::TempDir dir;
  const fs::path root = dataset_without_lists(dir, 10);
  const Result r = vmrd("split " + q(root) + " --test-ratio 0.5 --seed 1 --group '^(0)'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "vmrd split: --group '^(0)' puts all 10 images in one group; two splits need two\n");
  EXPECT_FALSE(fs::exists(root / "ImageSets"));
  // A bad regex names the option.
  const Result bad = vmrd("split " + q(root) + " --test-ratio 0.5 --seed 1 --group '^(0'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("vmrd split: --group '^(0' is not a valid regex: ", 0), 0u) << bad.err;
}

TEST(SplitCli, SeedIsAWholeNumberFromZero) {
  testing::TempDir dir;
  const fs::path root = dataset_without_lists(dir, 10);
  for (const std::string seed : {"-1", "-18446744073709551615", "18446744073709551616", "1.5"}) {
    const Result r = vmrd("split " + q(root) + " --test-ratio 0.3 --seed " + seed);
    EXPECT_EQ(r.exit_code, 2) << seed;
    EXPECT_EQ(r.err.rfind("vmrd split: --seed: a whole number in [0, 18446744073709551615], not '" +
                              seed + "'\n",
                          0),
              0u)
        << r.err;
  }
  EXPECT_FALSE(fs::exists(root / "ImageSets"));
  const Result r = vmrd("split " + q(root) + " --test-ratio 0.3 --seed 18446744073709551615");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(SplitCli, HelpSaysTheRanges) {
  const Result r = vmrd("split --help");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("NUMBER in (0, 1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("INTEGER in [0, 18446744073709551615]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("letters, digits, _, - and ."), std::string::npos) << r.out;
}

// A dataset with trainval/test lists split again as train,val: without --force the old lists
// are named and nothing is written; with it they are removed (and said so), and validate finds
// no overlap the user never made.
TEST(SplitCli, OldListsOfOtherNamesAreReportedAndRemovedOnlyWithForce) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  fs::copy(kSmall, root, fs::copy_options::recursive);
  const fs::path lists = root / "ImageSets/Main";
  const auto before = files_under(dir.path());
  Result r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1 --names train,val");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (lists / "test.txt").string() +
                       ": a list of another split; its ids would overlap the new lists (use "
                       "--force to remove it)\n" +
                       (lists / "trainval.txt").string() +
                       ": a list of another split; its ids would overlap the new lists (use "
                       "--force to remove it)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(files_under(dir.path()), before);

  r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1 --names train,val --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + (lists / "train.txt").string() + " and " +
                       (lists / "val.txt").string() + "\nremoved " + (lists / "test.txt").string() +
                       " and " + (lists / "trainval.txt").string() + " (lists of another split)\n"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(lists / "trainval.txt"));
  EXPECT_FALSE(fs::exists(lists / "test.txt"));
  r = vmrd("validate " + q(root) + " --json --no-images");
  const auto report = nlohmann::json::parse(r.out);
  for (const auto& f : report["findings"]) EXPECT_NE(f["code"], "split-overlap") << f.dump();
  EXPECT_EQ(read_image_set(lists / "train.txt").size() + read_image_set(lists / "val.txt").size(),
            60u);

  // Only regular *.txt files are lists (as validate reads them); a folder in the way of a list
  // to write is refused, before anything is written.
  fs::create_directories(lists / "notes");
  write_file_atomic(lists / "README", "not a list\n");
  fs::create_directories(lists / "test.txt");
  const auto now = files_under(dir.path());
  r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1 --force");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (lists / "test.txt").string() + ": not a file; cannot write the list there\n");
  EXPECT_EQ(files_under(dir.path()), now);
}

TEST(SplitCli, IsDeterministicAndRefusesToOverwrite) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  fs::copy(kSmall, root, fs::copy_options::recursive);
  Result r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (root / "ImageSets/Main/test.txt").string() +
                       ": exists (use --force to replace the split files)\n" +
                       (root / "ImageSets/Main/trainval.txt").string() +
                       ": exists (use --force to replace the split files)\n");
  r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1 --force --names train,val");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("train          45 images (75.0%)\nval            15 images (25.0%)\n", 0),
            0u)
      << r.out;
  const std::string first = read_file(root / "ImageSets/Main/val.txt");
  r = vmrd("split " + q(root) + " --test-ratio 0.25 --seed 1 --force --names train,val");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("removed"), std::string::npos) << r.out;
  EXPECT_EQ(read_file(root / "ImageSets/Main/val.txt"), first);
}

}  // namespace
}  // namespace vmrd

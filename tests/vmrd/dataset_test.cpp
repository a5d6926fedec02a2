#include "vmrd/dataset.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "support/big_annotation.hpp"
#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/copy.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;

std::string load_error_of(const fs::path& root, const LoadOptions& options = {}) {
  try {
    load_dataset(root, options);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Dataset, LoadsSharedFixture) {
  const fs::path root = testing::fixtures_dir() / "vmrd-small";
  const Dataset ds = load_dataset(root);
  EXPECT_EQ(ds.root, root);
  ASSERT_EQ(ds.ids.size(), 60u);
  EXPECT_EQ(ds.ids.front(), "00001");
  EXPECT_EQ(ds.ids.back(), "00060");
  ASSERT_EQ(ds.annotations.size(), 60u);
  EXPECT_EQ(ds.classes, vmrd_classes());
  EXPECT_FALSE(ds.has_class_file);
  EXPECT_EQ(ds.splits.size(), 2u);
  EXPECT_EQ(ds.splits.at("trainval").size(), 54u);
  EXPECT_EQ(ds.splits.at("test").size(), 6u);
  // The same file read on its own gives the same annotation: the threads put each in its place.
  for (std::size_t k = 0; k < ds.ids.size(); ++k) {
    EXPECT_EQ(ds.annotations[k], read_annotation(annotation_path(root, ds.ids[k]))) << ds.ids[k];
  }
  EXPECT_EQ(ds.annotations[0].objects[0].name, "wrist developer");
  EXPECT_EQ(ds.annotations[0].objects[0].index, 3);
}

TEST(Dataset, LoadsOneSplitInFileOrder) {
  testing::TempDir dir;
  testing::write_random_dataset(dir.path(), 30, 3);
  testing::write_text(dir / "ImageSets/Main/odd.txt", "00007\n00002\n\n00030\n");
  LoadOptions options;
  options.split = "odd";
  const Dataset ds = load_dataset(dir.path(), options);
  EXPECT_EQ(ds.ids, (std::vector<std::string>{"00007", "00002", "00030"}));
  EXPECT_EQ(ds.annotations[1], read_annotation(annotation_path(dir.path(), "00002")));
  EXPECT_EQ(ds.splits.size(), 3u);
}

TEST(Dataset, ThreadCountsGiveTheSameResult) {
  testing::TempDir dir;
  testing::write_random_dataset(dir.path(), 500, 11);
  LoadOptions one;
  one.threads = 1;
  LoadOptions many;
  many.threads = 7;
  EXPECT_EQ(load_dataset(dir.path(), one), load_dataset(dir.path(), many));
}

TEST(Dataset, ReportsProgressOnTheCallingThread) {
  testing::TempDir dir;
  testing::write_random_dataset(dir.path(), 1200, 12);
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  const auto caller = std::this_thread::get_id();
  LoadOptions options;
  options.threads = 2;
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    calls.emplace_back(done, total);
  };
  load_dataset(dir.path(), options);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back(), (std::pair<std::size_t, std::size_t>{1200, 1200}));
  for (std::size_t k = 1; k < calls.size(); ++k) EXPECT_LE(calls[k - 1].first, calls[k].first);
}

TEST(Dataset, ReportsTheFirstUnreadableFileInIdOrder) {
  testing::TempDir dir;
  testing::write_random_dataset(dir.path(), 400, 13);
  testing::write_text(dir / "Annotations/00350.xml", "<annotation>\n  <object>\n</annotation>");
  testing::write_text(dir / "Annotations/00123.xml", "<annotation>\n\n  <object/>\n</annotation>");
  for (unsigned threads : {1u, 2u, 4u}) {
    LoadOptions options;
    options.threads = threads;
    EXPECT_EQ(load_error_of(dir.path(), options),
              (dir / "Annotations/00123.xml").string() + ":3:3: <object> has no <name>");
  }
}

TEST(Dataset, LoadsAndCopiesAChainOf100000Objects) {
  // One 32 MB annotation: read into the model as written, and copied byte for byte.
  testing::TempDir dir;
  const Annotation chain = testing::chain_annotation(100000);
  const fs::path file = testing::write_single_image_dataset(dir / "ds", chain);
  EXPECT_GT(fs::file_size(file), 30000000u);
  const Dataset ds = load_dataset(dir / "ds");
  ASSERT_EQ(ds.annotations.size(), 1u);
  EXPECT_EQ(ds.annotations[0], chain);
  const CopyResult r = copy_dataset(ds, dir / "copy");
  EXPECT_EQ(r.annotations, 1u);
  EXPECT_EQ(r.image_sets, 2u);
  EXPECT_TRUE(read_file(annotation_path(dir / "copy", "00001")) == read_file(file));
}

TEST(Dataset, NotADataset) {
  testing::TempDir dir;
  EXPECT_EQ(load_error_of(dir / "missing"),
            (dir / "missing").string() + ": not a dataset: no such folder");
  EXPECT_EQ(load_error_of(dir.path()),
            dir.path().string() + ": not a VMRD dataset: it has no Annotations folder");
}

TEST(Dataset, SplitErrors) {
  testing::TempDir dir;
  testing::write_random_dataset(dir.path(), 5, 1);
  LoadOptions options;
  options.split = "val";
  EXPECT_EQ(load_error_of(dir.path(), options),
            (dir / "ImageSets/Main/val.txt").string() +
                ": no split named 'val' (the file does not exist)");
  testing::write_text(dir / "ImageSets/Main/val.txt", "00001\n\n00009\n");
  EXPECT_EQ(load_error_of(dir.path(), options), (dir / "ImageSets/Main/val.txt").string() +
                                                    ":3:1: image '00009' has no annotation (" +
                                                    (dir / "Annotations/00009.xml").string() + ")");
}

TEST(Dataset, ClassFile) {
  testing::TempDir dir;
  testing::write_random_dataset(dir.path(), 3, 1);
  testing::write_text(dir / "classes.txt", "mug\nPlate \n");
  const Dataset ds = load_dataset(dir.path());
  EXPECT_TRUE(ds.has_class_file);
  EXPECT_EQ(ds.classes, (std::vector<std::string>{"mug", "Plate"}));
}

TEST(Dataset, Paths) {
  EXPECT_EQ(annotation_path("r", "00001"), fs::path("r/Annotations/00001.xml"));
  EXPECT_EQ(image_path("r", "00001"), fs::path("r/JPEGImages/00001.jpg"));
  EXPECT_EQ(grasp_path("r", "00001"), fs::path("r/Grasps/00001.txt"));
  EXPECT_EQ(image_set_path("r", "test"), fs::path("r/ImageSets/Main/test.txt"));
}

}  // namespace
}  // namespace vmrd

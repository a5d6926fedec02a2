#include "vmrd/file_io.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "support/temp_dir.hpp"
#include "vmrd/error.hpp"

namespace vmrd {
namespace {

TEST(FileIo, ReadsWholeFiles) {
  testing::TempDir dir;
  std::string big(100000, 'x');
  big[54321] = '\n';
  testing::write_text(dir / "big", big);
  EXPECT_EQ(read_file(dir / "big"), big);
  testing::write_text(dir / "empty", "");
  EXPECT_EQ(read_file(dir / "empty"), "");
  EXPECT_THROW(read_file(dir.path()), ParseError);
}

TEST(FileIo, AtomicWriteReplacesAndKeepsMode) {
  testing::TempDir dir;
  const auto path = dir / "f.txt";
  write_file_atomic(path, "one");
  EXPECT_EQ(read_file(path), "one");
  ::chmod(path.c_str(), 0640);
  write_file_atomic(path, "two", /*durable=*/false);
  EXPECT_EQ(read_file(path), "two");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(FileIo, FailedWriteLeavesTheOldFileAndNoTemporary) {
  testing::TempDir dir;
  const auto path = dir / "f.txt";
  write_file_atomic(path, "old");
  // A target that is a non-empty folder cannot be replaced by rename: the write fails.
  const auto folder = dir / "folder";
  std::filesystem::create_directories(folder / "inside");
  try {
    write_file_atomic(folder, "new");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(folder.string() + ": cannot write: "), std::string::npos);
  }
  EXPECT_EQ(read_file(path), "old");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2);  // f.txt and folder: no temporary left behind
  EXPECT_THROW(write_file_atomic(dir / "no/such/dir/f", "x"), std::runtime_error);
}

}  // namespace
}  // namespace vmrd

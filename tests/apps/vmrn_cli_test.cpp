// The vmrn program: `vmrn train` on the bundled sample's tensors, its files, resume and refusals.
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "vmrd/tensors.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code;
  std::string out;
  std::string err;
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Result vmrn(const std::string& args) {
  testing::TempDir dir;
  const std::string cmd = std::string(VMRN_EXE) + " " + args + " >" + (dir / "out").string() +
                          " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(dir / "out"),
          read_file(dir / "err")};
}

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::size_t lines(const fs::path& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

TEST(VmrnCli, TrainWritesTheRunAndResumes) {
  testing::TempDir dir;
  TensorExportOptions options;
  options.size = 64;
  export_tensors(testing::test_data_dir() / "sample", dir / "t.h5", options);
  const std::string common =
      "train --data " + q(dir / "t.h5") + " --out " + q(dir / "run") + " --batch 2 --threads 1";
  const Result first = vmrn(common + " --iters 2 --seed 3");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out.rfind("trained to iteration 2 in ", 0), 0u) << first.out;
  EXPECT_EQ(first.err, "");  // no progress lines when not on a terminal
  EXPECT_TRUE(fs::exists(dir / "run" / "checkpoint.pt"));
  EXPECT_TRUE(fs::exists(dir / "run" / "train.json"));
  EXPECT_EQ(lines(dir / "run" / "metrics.jsonl"), 2u);

  const Result again = vmrn(common + " --iters 2");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.err,
            (dir / "run").string() + ": holds a run already (use --resume, or another folder)\n");

  const Result resumed = vmrn(common + " --iters 3 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.out.rfind("trained to iteration 3 in ", 0), 0u) << resumed.out;
  EXPECT_EQ(lines(dir / "run" / "metrics.jsonl"), 3u);
}

TEST(VmrnCli, UsageErrorsExitWithTwo) {
  testing::TempDir dir;
  testing::write_text(dir / "t.h5", "not hdf5\n");
  const std::string base = "train --data " + q(dir / "t.h5") + " --out " + q(dir / "run");
  Result r = vmrn(base);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--iters or --minutes is required"), std::string::npos) << r.err;
  r = vmrn(base + " --iters 2 --minutes 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
  r = vmrn(base + " --iters 2 --config resnet");
  EXPECT_EQ(r.exit_code, 2);
  r = vmrn(base + " --iters 2 --rel-data sometimes");
  EXPECT_EQ(r.exit_code, 2);
  r = vmrn(base + " --iters 1");  // parses, but the file is not a tensor file
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("t.h5"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vmrd

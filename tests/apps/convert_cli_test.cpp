// The writers of new dataset folders through the program: `vmrd synth` and `vmrd convert --to
// vmrd` leave a whole dataset or nothing (a failure, SIGINT, SIGTERM), and COCO and Label Studio
// tasks written anywhere convert back with their images and grasps.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <thread>

#include "program.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {
namespace {

using testing::folder_bytes;
using testing::names_in;

using testing::q;
using testing::vmrd;

namespace fs = std::filesystem;

using Result = testing::CommandResult;

// --- vmrd synth: whole or nothing ------------------------------------------------------------

TEST(SynthCli, AFailedRunLeavesNothing) {
  testing::TempDir dir;
  // Eight objects in 64x64 pixels: some images cannot be made, others can (the writer used to
  // leave those behind, without split lists or classes.txt).
  const Result r = vmrd("synth " + q(dir / "out") +
                        " --images 5 --seed 1 --min-objects 8 --max-objects 8 --size 64x64 "
                        "--threads 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "synth: image 2: no scene of 8 objects with every object visible after 40 tries\n");
  EXPECT_TRUE(names_in(dir.path()).empty());
}

// Starts `vmrd synth` with stderr to `err`; returns its process id.
pid_t start_synth(const fs::path& out, const fs::path& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(fd, 2);
    const std::string out_arg = out.string();
    ::execl(VMRD_EXE, VMRD_EXE, "synth", out_arg.c_str(), "--images", "5000", "--seed", "1",
            "--size", "160x120", "--threads", "2", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

TEST(SynthCli, SigintAndSigtermLeaveNothing) {
  for (const int sig : {SIGINT, SIGTERM}) {
    testing::TempDir dir;
    fs::create_directory(dir / "empty");  // an existing empty OUT stays empty
    for (const fs::path& out : {dir / "new", dir / "empty"}) {
      const pid_t pid = start_synth(out, dir / "err.txt");
      ASSERT_GT(pid, 0);
      // Whatever fails below, the run does not outlive the test.
      struct Reaper {
        pid_t pid;
        bool reaped = false;
        ~Reaper() {
          if (reaped) return;
          ::kill(pid, SIGKILL);
          ::waitpid(pid, nullptr, 0);
        }
      } reaper{pid};
      // Wait until the run is well under way: its temporary holds a few annotations.
      bool started = false;
      for (int tries = 0; tries < 6000 && !started; ++tries) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(out.parent_path(), ec)) {
          const std::string name = e.path().filename().string();
          if (name.rfind("." + out.filename().string() + ".synth-tmp.", 0) != 0) continue;
          std::size_t n = 0;
          for (auto it = fs::directory_iterator(e.path() / "Annotations", ec);
               !ec && it != fs::directory_iterator(); it.increment(ec)) {
            ++n;
          }
          started = n >= 3;
        }
        if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      ASSERT_TRUE(started);
      ASSERT_EQ(::kill(pid, sig), 0);
      int status = 0;
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
      reaper.reaped = true;
      // The program ends as the signal ends it (so that a shell loop stops too), and says so.
      ASSERT_TRUE(WIFSIGNALED(status)) << status;
      EXPECT_EQ(WTERMSIG(status), sig);
      EXPECT_EQ(read_file(dir / "err.txt"),
                "vmrd synth: interrupted: " + out.string() + " left as it was\n");
      fs::remove(dir / "err.txt");
      EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"empty"}) << sig;
      EXPECT_TRUE(fs::is_empty(dir / "empty"));
    }
  }
}

// --- vmrd convert: COCO anywhere, with its images and grasps --------------------------------

TEST(ConvertCli, CocoWrittenElsewhereComesBackWholeWithImagesAndGrasps) {
  testing::TempDir dir;
  Result r = vmrd("synth " + q(dir / "ds") + " --images 12 --seed 4 --size 320x240");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::create_directory(dir / "elsewhere");
  r = vmrd("convert --from vmrd --to coco " + q(dir / "ds") + " -o " +
           q(dir / "elsewhere" / "instances.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // nothing dropped: the grasps ride along
  const auto j = nlohmann::json::parse(read_file(dir / "elsewhere" / "instances.json"));
  EXPECT_EQ(j["images"][0]["file_name"], "../ds/JPEGImages/00001.jpg");
  r = vmrd("convert --from coco --to vmrd " + q(dir / "elsewhere" / "instances.json") + " -o " +
           q(dir / "ds2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + (dir / "ds2").string() + " (vmrd): 12 images, " +
                       std::to_string(j["annotations"].size()) + " objects, " +
                       std::to_string(j["relationships"].size()) +
                       " relations\ncopied 12 of 12 images\n");
  EXPECT_EQ(r.err, "");
  // Annotations, images, grasp files, split lists and classes.txt: the same bytes.
  EXPECT_TRUE(folder_bytes(dir / "ds2") == folder_bytes(dir / "ds"));
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"ds", "ds2", "elsewhere"}));
}

// --- vmrd convert: Label Studio tasks and their labeling config, and back -----------------

TEST(ConvertCli, LabelStudioTasksComeBackWholeWithImagesAndGrasps) {
  testing::TempDir dir;
  Result r = vmrd("synth " + q(dir / "ds") + " --images 12 --seed 4 --size 320x240");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::create_directory(dir / "ls");
  const fs::path tasks = dir / "ls" / "tasks.json";
  const std::string to_ls =
      "convert --from vmrd --to labelstudio " + q(dir / "ds") + " -o " + q(tasks);
  r = vmrd(to_ls);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // nothing dropped: the grasps ride along in the tasks' data
  const auto j = nlohmann::json::parse(read_file(tasks));
  ASSERT_EQ(j.size(), 12u);
  EXPECT_EQ(j[0]["data"]["image"], "../ds/JPEGImages/00001.jpg");
  std::size_t objects = 0, relations = 0;
  for (const auto& task : j) {
    for (const auto& result : task["annotations"][0]["result"]) {
      ++(result["type"] == "relation" ? relations : objects);
    }
  }
  const std::string counts = "12 images, " + std::to_string(objects) + " objects, " +
                             std::to_string(relations) + " relations\n";
  EXPECT_EQ(r.out, "wrote " + tasks.string() + " (labelstudio): " + counts +
                       "labeling config: " + (dir / "ls" / "tasks.labeling.xml").string() + "\n");
  EXPECT_EQ(names_in(dir / "ls"), (std::vector<std::string>{"tasks.json", "tasks.labeling.xml"}));
  EXPECT_NE(read_file(dir / "ls" / "tasks.labeling.xml").find("<Relation value=\"rests on\"/>"),
            std::string::npos);
  // Neither file is replaced without --force; the check comes before anything is written.
  r = vmrd(to_ls);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, tasks.string() + ": file exists (use --force to replace it)\n");
  fs::remove(tasks);
  r = vmrd(to_ls);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "ls" / "tasks.labeling.xml").string() +
                       ": file exists (use --force to replace it)\n");
  EXPECT_FALSE(fs::exists(tasks));
  r = vmrd(to_ls + " --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = vmrd("convert --from labelstudio --to vmrd " + q(tasks) + " -o " + q(dir / "ds2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "wrote " + (dir / "ds2").string() + " (vmrd): " + counts + "copied 12 of 12 images\n");
  EXPECT_EQ(r.err, "");
  // Annotations, images, grasp files, split lists and classes.txt: the same bytes.
  EXPECT_TRUE(folder_bytes(dir / "ds2") == folder_bytes(dir / "ds"));
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"ds", "ds2", "ls"}));
}

TEST(ConvertCli, FolderOutputsAreStagedAndLeftoversCleared) {
  testing::TempDir dir;
  Result r = vmrd("synth " + q(dir / "ds") + " --images 3 --seed 4 --size 160x120");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // LabelImg folders are written through a temporary folder too.
  r = vmrd("convert --from vmrd --to labelimg " + q(dir / "ds") + " -o " + q(dir / "li"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"ds", "li"}));
  EXPECT_EQ(names_in(dir / "li").size(), 6u);  // 3 XML files and their images
  // A temporary that a killed conversion left: removed, and said.
  testing::write_text(dir / ".back.convert-tmp.AAAAAA" / "Annotations" / "00001.xml", "half");
  r = vmrd("convert --from labelimg --to vmrd " + q(dir / "li") + " -o " + q(dir / "back"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nremoved " + (dir / ".back.convert-tmp.AAAAAA").string() +
                       ", left by a run that did not finish\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"back", "ds", "li"}));
  // A refused output leaves no temporary either.
  r = vmrd("convert --from vmrd --to labelimg " + q(dir / "ds") + " -o " + q(dir / "li"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "li").string() +
                       ": folder exists and is not empty (use --force to write into it)\n");
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"back", "ds", "li"}));
}

}  // namespace
}  // namespace vmrd

// `vmrd annotate` with two people on one dataset, as two real vmrd processes: the first saves
// over and over while a second is started again and again (with the first frozen by SIGSTOP at
// random moments, often in the middle of a save); the second is refused, exit 2, naming the
// first's pid, and changes nothing; the first's saves all succeed. A killed session's lock does
// not block the next. And the images the annotator offers are those the toolkit reads.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <thread>

#include "program.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/xml_io.hpp"

extern char** environ;

namespace vmrd {
namespace {

using testing::q;
using testing::vmrd;

namespace fs = std::filesystem;
using namespace std::chrono_literals;

fs::path copy_sample(const testing::TempDir& dir) {
  const fs::path root = dir / "ds";
  fs::copy(testing::test_data_dir() / "sample", root, fs::copy_options::recursive);
  return root;
}

// Every file under `root` (its path relative to root) and its bytes (for an image, a hash of
// them, to keep a failure's message short), the lock aside.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(e.path(), root).string();
    if (name == ".vmrd-annotate/lock") continue;
    if (!e.is_regular_file()) {
      out[name] = "(folder)";
    } else if (e.path().extension() == ".jpg") {
      out[name] = "(image " + std::to_string(std::hash<std::string>()(read_file(e.path()))) + ")";
    } else {
      out[name] = read_file(e.path());
    }
  }
  return out;
}

// `vmrd annotate ARGS...` started in the background, its stdout and stderr into files.
class Background {
 public:
  Background(const std::vector<std::string>& args, const fs::path& out, const fs::path& err)
      : out_(out), err_(err) {
    std::vector<std::string> argv = {VMRD_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> raw;
    for (std::string& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = ::posix_spawn(&pid_, raw[0], &actions, nullptr, raw.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) pid_ = -1;
  }
  ~Background() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }

  // Freezes it; false when it had ended already (then exit_code() is known).
  bool stop() {
    ::kill(pid_, SIGSTOP);
    int status = 0;
    if (::waitpid(pid_, &status, WUNTRACED) != pid_) return false;
    if (WIFSTOPPED(status)) return true;
    finish(status);
    return false;
  }
  void resume() { ::kill(pid_, SIGCONT); }
  void kill() { ::kill(pid_, SIGKILL); }

  // Waits for the end: the exit code, -1 when killed by a signal.
  int wait() {
    if (!done_) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      finish(status);
    }
    return exit_code_;
  }
  std::string out() const { return read_file(out_); }
  std::string err() const { return read_file(err_); }

 private:
  void finish(int status) {
    done_ = true;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path out_, err_;
  pid_t pid_ = -1;
  bool done_ = false;
  int exit_code_ = -1;
};

// Waits (at most 20 s) until the session has saved ROOT/Annotations/00001.xml once: it is at work.
bool saving(const fs::path& root) {
  const std::string original = read_file(testing::test_data_dir() / "sample/Annotations/00001.xml");
  for (auto until = std::chrono::steady_clock::now() + 20s;
       std::chrono::steady_clock::now() < until; std::this_thread::sleep_for(1ms)) {
    if (read_file(annotation_path(root, "00001")) != original) return true;
  }
  return false;
}

// The first session's script: object 1 of 00001 (a notebook, [120 140 380 330]) moved right and
// back, saved after every move, `pairs` times; then moved 3 pixels and saved.
std::string saving_script(int pairs) {
  std::string s = "open 00001\n";
  for (int k = 0; k < pairs; ++k) s += "move 1 1 0\nsave\nmove 1 -1 0\nsave\n";
  return s + "move 1 3 0\nsave\n";
}

void two_sessions(bool journal) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  // Another program's write in progress (vmrd fix --in-place): no session may remove it.
  testing::write_text(root / "Annotations" / ".00002.xml.tmp.Fix123", "<annotation");
  const std::map<std::string, std::string> before = snapshot(root);
  testing::write_text(dir / "first.txt", saving_script(60));
  testing::write_text(dir / "second.txt", "open 00003\nmove 1 1 1\nsave\n");
  const std::vector<std::string> no_journal =
      journal ? std::vector<std::string>{} : std::vector<std::string>{"--no-journal"};

  std::vector<std::string> args = {"annotate", root.string(), "--script",
                                   (dir / "first.txt").string()};
  args.insert(args.end(), no_journal.begin(), no_journal.end());
  Background first(args, dir / "first.out", dir / "first.err");
  ASSERT_GT(first.pid(), 0);
  ASSERT_TRUE(saving(root)) << first.err();

  const std::string second = "annotate " + q(root) + " --script " + q(dir / "second.txt") +
                             (journal ? "" : " --no-journal");
  std::mt19937 rng(37);
  std::uniform_int_distribution<int> pause_us(0, 3000);
  int refused = 0;
  int mid_save = 0;  // stops that found a save's file in the making
  for (int k = 0; k < 5 && first.stop(); ++k) {
    for (const auto& e : fs::directory_iterator(root / "Annotations")) {
      mid_save += e.path().filename().string().find("vmrd-annotate") != std::string::npos;
    }
    const testing::CommandResult r = vmrd(second);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, root.string() + ": another vmrd annotate session (pid " +
                         std::to_string(first.pid()) + ") has this dataset open\n");
    EXPECT_EQ(r.out, "");
    ++refused;
    first.resume();
    std::this_thread::sleep_for(std::chrono::microseconds(pause_us(rng)));
  }
  EXPECT_EQ(first.wait(), 0) << first.err();
  EXPECT_EQ(first.err(), "");
  EXPECT_GE(refused, 1);
  std::cout << "[          ] " << refused << " second sessions refused, " << mid_save
            << " while the first was in the middle of a save\n";

  // The first session's work, and nothing of the second's.
  std::map<std::string, std::string> after = snapshot(root);
  Annotation expected = read_annotation(testing::test_data_dir() / "sample/Annotations/00001.xml");
  expected.find(1)->box.xmin += 3;
  expected.find(1)->box.xmax += 3;
  EXPECT_EQ(read_annotation(annotation_path(root, "00001")), expected);
  EXPECT_EQ(after["Annotations/00001.xml"], format_annotation(expected));
  after.erase("Annotations/00001.xml");
  std::map<std::string, std::string> unchanged = before;
  unchanged.erase("Annotations/00001.xml");
  // The session's own folder (the lock, an empty journal) is the only thing it adds.
  for (auto it = after.begin(); it != after.end();) {
    it = it->first.rfind(".vmrd-annotate", 0) == 0 ? after.erase(it) : std::next(it);
  }
  EXPECT_EQ(after, unchanged);
}

TEST(AnnotateCli, ASecondSessionIsRefusedAndTheFirstSavesEveryTime) {
  two_sessions(true);
}

TEST(AnnotateCli, ASecondSessionIsRefusedWithoutAJournalToo) {
  two_sessions(false);
}

TEST(AnnotateCli, AKilledSessionDoesNotBlockTheNext) {
  for (const bool journal : {true, false}) {
    testing::TempDir dir;
    const fs::path root = copy_sample(dir);
    testing::write_text(dir / "first.txt", saving_script(2000));
    std::vector<std::string> args = {
        "annotate", root.string(), "--script", (dir / "first.txt").string(), "--autosave", "0"};
    if (!journal) args.push_back("--no-journal");
    Background first(args, dir / "first.out", dir / "first.err");
    ASSERT_TRUE(saving(root)) << first.err();
    std::this_thread::sleep_for(3ms);  // among its saves
    first.kill();
    EXPECT_EQ(first.wait(), -1);

    testing::write_text(dir / "next.txt", "open 00003\nmove 1 1 1\nsave\n");
    const testing::CommandResult r =
        vmrd("annotate " + q(root) + " --script " + q(dir / "next.txt") + " --discard-recovery" +
             (journal ? "" : " --no-journal"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("another vmrd annotate session"), std::string::npos) << r.err;
    // Whatever the killed session left of a save in progress is gone; the files are whole.
    for (const auto& e : fs::directory_iterator(root / "Annotations")) {
      const std::string name = e.path().filename().string();
      EXPECT_NE(name[0], '.') << name;
      EXPECT_NO_THROW(read_annotation(e.path())) << name;
    }
  }
}

TEST(AnnotateCli, OffersOnlyTheImagesTheToolkitReads) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  for (const char* name : {"00009.png", "00010.jpeg", "00011.JPG"}) {
    fs::copy_file(root / "JPEGImages/00001.jpg", root / "JPEGImages" / name);
  }
  fs::copy_file(root / "JPEGImages/00001.jpg", root / "JPEGImages/00012.jpg");
  // A script that visits 00012 (offered: an image without an annotation yet) and tries 00009.
  testing::write_text(dir / "s.txt", "open 00012\nbox apple 1 1 10 10\nsave\nopen 00009\n");
  const testing::CommandResult r = vmrd("annotate " + q(root) + " --script " + q(dir / "s.txt"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "1\n");
  EXPECT_EQ(r.err,
            "vmrd annotate: 3 images skipped: only JPEGImages/<id>.jpg are read (00009.png, "
            "00010.jpeg, 00011.JPG)\n" +
                (dir / "s.txt").string() + ":4: open 00009: no image has the id \"00009\"\n");
  EXPECT_TRUE(fs::exists(annotation_path(root, "00012")));
  // What the annotator wrote, the rest of the toolkit reads.
  const testing::CommandResult v = vmrd("validate " + q(root) + " --json");
  EXPECT_EQ(v.out.find("00009"), std::string::npos) << v.out;
  EXPECT_EQ(v.out.find("image-missing"), std::string::npos) << v.out;
}

// --review: the findings of `vmrd validate --json` as the session's queue (00005's object 9 made
// to reach past the image's edge); a findings file that is not one is a usage error.
TEST(AnnotateCli, ReviewsTheValidatorsFindings) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  std::string xml = read_file(root / "Annotations/00005.xml");
  xml.replace(xml.find("<xmax>280</xmax>"), 16, "<xmax>700</xmax>");
  testing::write_text(root / "Annotations/00005.xml", xml);
  const testing::CommandResult v = vmrd("validate " + q(root) + " --json");
  ASSERT_EQ(v.exit_code, 1) << v.err;
  testing::write_text(dir / "f.json", v.out);
  testing::write_text(dir / "s.txt", "findings\nresize 9 120 200 600 270\nsave\nfindings\n");
  const testing::CommandResult r = vmrd("annotate " + q(root) + " --script " + q(dir / "s.txt") +
                                        " --review " + q(dir / "f.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string finding =
      "box-outside-image object 9: box (120, 200, 700, 270) reaches beyond the 640x480 image "
      "(1-based: 1..640, 1..480)\n";
  EXPECT_EQ(r.out, "00005: 1 finding, 1 open\n  open: " + finding +
                       "00005: 1 finding, 0 open\n  resolved: " + finding);
  EXPECT_EQ(r.err,
            "vmrd annotate: review: 1 open finding in 1 image, 0 resolved\n"
            "vmrd annotate: review: 0 open findings in 0 images, 1 resolved\n");

  testing::write_text(dir / "bad.json", "{\"findings\": [{\"code\": 1}]}");
  const testing::CommandResult bad = vmrd("annotate " + q(root) + " --script " + q(dir / "s.txt") +
                                          " --review " + q(dir / "bad.json"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, (dir / "bad.json").string() + ": findings[0]: \"code\" is not a string\n");
}

// --pred: the proposals in a script, exactly; a bad predictions file refused (exit 2) with the
// predictions reader's message, before the dataset is touched, for --pred and --review-pred.
TEST(AnnotateCli, ProposesAModelsDetectionsAndRelations) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  testing::write_text(
      dir / "p.json",
      "{\"format\": \"vmrd-predictions\", \"version\": 1, \"images\": [{\"id\": \"00001\", "
      "\"detections\": [{\"label\": \"notebook\", \"score\": 0.95, \"box\": [121, 141, 380, "
      "330]}, {\"label\": \"cup\", \"score\": 0.9, \"box\": [20, 20, 100, 100]}, {\"label\": "
      "\"cup\", \"score\": 0.4, \"box\": [400, 20, 500, 100]}], \"relations\": [{\"subject\": "
      "1, \"object\": 0, \"label\": \"child\"}]}]}");
  testing::write_text(dir / "s.txt", "proposals\naccept 1\nproposals\naccept r1\n");
  const testing::CommandResult r = vmrd("annotate " + q(root) + " --script " + q(dir / "s.txt") +
                                        " --pred " + q(dir / "p.json") + " --no-journal");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "1 box cup 0.9 20 20 100 100\nr1 rel box 1 rests on 1 1\n4\nr1 rel 4 rests on 1 1\n"
            "4 rests on 1\n");
  const testing::CommandResult low =
      vmrd("annotate " + q(root) + " --script " + q(dir / "s.txt") + " --pred " +
           q(dir / "p.json") + " --min-score 0.3 --no-journal");
  EXPECT_EQ(low.out.rfind("1 box cup 0.9 20 20 100 100\n2 box cup 0.4 400 20 500 100\n", 0), 0u)
      << low.out;

  testing::write_text(dir / "bad.json",
                      "{\"format\": \"vmrd-predictions\", \"version\": 1, \"images\": [{\"id\": "
                      "\"00001\", \"detections\": [{\"label\": \"cup\", \"score\": \"high\", "
                      "\"box\": [1, 2, 3, 4]}], \"relations\": []}]}");
  const std::string why = (dir / "bad.json").string() +
                          ": image \"00001\" (images[0]), detections[0]: \"score\" must be a "
                          "number, not a string (\"high\")\n";
  fs::remove_all(root / ".vmrd-annotate");
  for (const std::string flag : {" --pred ", " --review-pred "}) {
    const testing::CommandResult bad =
        vmrd("annotate " + q(root) + " --script " + q(dir / "s.txt") + flag + q(dir / "bad.json"));
    EXPECT_EQ(bad.exit_code, 2) << flag;
    EXPECT_EQ(bad.err, why) << flag;
  }
  EXPECT_FALSE(fs::exists(root / ".vmrd-annotate"));
}

// --classes-hotlist: checked against the class list (exit 2 naming the class), remembered in
// ROOT/.vmrd-annotate/hotlist.txt, kept when the flag is not given.
TEST(AnnotateCli, RemembersTheClassesHotlist) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  testing::write_text(dir / "s.txt", "open 00002\n");
  const std::string run = "annotate " + q(root) + " --script " + q(dir / "s.txt");
  const fs::path file = root / ".vmrd-annotate" / "hotlist.txt";
  testing::CommandResult r = vmrd(run + " --classes-hotlist 'pen, CUP,apple'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(file), "pen\ncup\napple\n");
  r = vmrd(run);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(file), "pen\ncup\napple\n");
  r = vmrd(run + " --classes-hotlist pen,spork");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "vmrd annotate: --classes-hotlist: the hotlist's class \"spork\" is not in the class "
            "list\n");
  r = vmrd(run + " --classes-hotlist a,b,c,d,e,f,g,h,i,j");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_file(file), "pen\ncup\napple\n");  // the refused ones changed nothing
}

}  // namespace
}  // namespace vmrd

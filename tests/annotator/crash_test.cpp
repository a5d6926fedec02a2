// The annotator never loses work: a session process is killed with SIGKILL at random moments,
// many times, often in the middle of saving (it saves every other edit, each save flushed to
// disk). After each kill no annotation file is truncated or lost, every file holds a state the
// session had saved, and recovery gives back the last journalled edits.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <map>
#include <random>
#include <thread>

#include "support/temp_dir.hpp"
#include "vmrd/annotator/session.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::annotator {
namespace {

namespace fs = std::filesystem;

const std::array<std::string, 3> kEdited = {"00001", "00002", "00003"};

// Step k (1, 2, ...) of the edit sequence: on image k % 3, toggle "2 rests on 1" every fourth
// step, else move object 1 by one pixel (back and forth); save after every even step.
void step(Session& s, int k) {
  s.go_to(kEdited[static_cast<std::size_t>(k % 3)]);
  if (k % 4 == 0) {
    const Object* two = s.annotation().find(2);
    const bool linked =
        std::find(two->parents.begin(), two->parents.end(), 1) != two->parents.end();
    if (linked) {
      s.unlink(2, 1);
    } else {
      s.link(2, 1);
    }
  } else {
    s.move(1, (k / 4) % 2 == 0 ? 1 : -1, 0);
  }
  if (k % 2 == 0) s.save();
}

[[noreturn]] void child(const fs::path& root, int ack_fd) {
  try {
    SessionOptions o;
    o.autosave_interval = std::chrono::milliseconds(0);  // journal after every edit
    Session s(root, o);
    for (int k = 1;; ++k) {
      step(s, k);
      if (::write(ack_fd, &k, sizeof k) != sizeof k) ::_exit(4);
    }
  } catch (...) {
    ::_exit(3);
  }
}

struct Expected {
  std::map<std::string, Annotation> current, saved;
};

// The states after each step, computed by running the same steps in this process on a copy
// (no journal).
class Replay {
 public:
  explicit Replay(const fs::path& root) : root_(root) {
    SessionOptions o;
    o.journal = false;
    session_ = std::make_unique<Session>(root, o);
    states_.push_back(snapshot());
  }
  const Expected& at(int k) {
    while (static_cast<int>(states_.size()) <= k) {
      step(*session_, static_cast<int>(states_.size()));
      states_.push_back(snapshot());
    }
    return states_[static_cast<std::size_t>(k)];
  }

 private:
  Expected snapshot() {
    Expected e;
    const std::size_t here = session_->position();
    for (const std::string& id : kEdited) {
      session_->go_to(id);
      e.current[id] = session_->annotation();
      e.saved[id] = read_annotation(annotation_path(root_, id));
    }
    session_->go_to(here);
    return e;
  }
  fs::path root_;
  std::unique_ptr<Session> session_;
  std::vector<Expected> states_;
};

TEST(Crash, KilledWhileSavingNeverLosesOrTruncatesAnnotations) {
  testing::TempDir dir;
  const fs::path sample = testing::test_data_dir() / "sample";
  const std::vector<std::string> ids = list_annotation_ids(sample);
  fs::copy(sample, dir / "replay", fs::copy_options::recursive);
  Replay replay(dir / "replay");
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> delay_us(1000, 40000);
  int kills_mid_write = 0, recovered_edits = 0, max_steps = 0;
  const int kIterations = 40;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    const fs::path root = dir / ("run" + std::to_string(iteration));
    fs::copy(sample, root, fs::copy_options::recursive);
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(fds[0]);
      child(root, fds[1]);
    }
    ::close(fds[1]);
    // Kill at a random moment once the session has done its first step (however loaded the
    // machine is, the kill lands while it works).
    int k = 0, ack = 0;
    ASSERT_EQ(::read(fds[0], &k, sizeof k), static_cast<ssize_t>(sizeof k));
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "the session process ended by itself (status " << status << ")";
    while (::read(fds[0], &ack, sizeof ack) == sizeof ack) k = ack;
    ::close(fds[0]);
    max_steps = std::max(max_steps, k);

    // Every annotation file is there, whole, and holds a state that was saved: the one after
    // step k, or after step k + 1 when the kill came during or after that step's save but before
    // the step was acknowledged (a save writes file after file, each atomically).
    EXPECT_EQ(list_annotation_ids(root), ids) << "iteration " << iteration;
    for (const std::string& id : ids) {
      ASSERT_NO_THROW(read_annotation(annotation_path(root, id))) << id << " in " << root;
    }
    // Temporaries left by a write the kill interrupted.
    for (const fs::path& folder : {root / "Annotations", root / ".vmrd-annotate" / "journal"}) {
      for (const auto& e : fs::directory_iterator(folder)) {
        kills_mid_write += e.path().filename().string()[0] == '.';
      }
    }
    const Expected before = replay.at(k);
    const Expected after = replay.at(k + 1);
    for (const std::string& id : kEdited) {
      const Annotation file = read_annotation(annotation_path(root, id));
      EXPECT_TRUE(file == before.saved.at(id) || file == after.saved.at(id))
          << id << ", iteration " << iteration << ", step " << k;
    }

    // Recovery restores the last journalled edits.
    Session s(root);
    recovered_edits += static_cast<int>(s.recovery().size());
    s.restore();
    for (const std::string& id : kEdited) {
      s.go_to(id);
      EXPECT_TRUE(s.annotation() == before.current.at(id) || s.annotation() == after.current.at(id))
          << id << ", iteration " << iteration << ", step " << k;
    }
    // No temporaries are left behind once a session has opened the folder.
    for (const auto& e : fs::directory_iterator(root / "Annotations")) {
      EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
    }
    s.close(true);
    fs::remove_all(root);
  }
  // Some kills left unsaved edits to recover (about half of the steps are not followed by a save).
  EXPECT_GT(recovered_edits, 0);
  std::cout << "[          ] " << kIterations << " kills, up to " << max_steps
            << " steps before a kill, " << kills_mid_write << " in the middle of a write, "
            << recovered_edits << " images recovered\n";
}

}  // namespace
}  // namespace vmrd::annotator

#include "journal.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "vmrd/classes.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::annotator {

namespace fs = std::filesystem;

namespace {

constexpr const char* kClassesFile = "classes.txt";

bool is_stale_temporary(const std::string& name) {
  // "." + target + ".tmp." + six characters of mkstemp.
  const std::string marker = ".tmp.";
  if (name.size() < 1 + 1 + marker.size() + 6 || name[0] != '.') return false;
  const std::size_t at = name.size() - 6 - marker.size();
  return name.compare(at, marker.size(), marker) == 0;
}

}  // namespace

std::size_t remove_stale_temporaries(const fs::path& folder) {
  std::size_t removed = 0;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return 0;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!is_stale_temporary(name) || !entry.is_regular_file(ec)) continue;
    if (fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

Journal::Journal(const fs::path& root, bool enabled)
    : enabled_(enabled), folder_(root / ".vmrd-annotate" / "journal") {
  remove_stale_temporaries(root / "Annotations");
  if (!enabled_) return;
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) {
    throw std::runtime_error(folder_.string() +
                             ": cannot create the recovery journal: " + ec.message());
  }
  const fs::path lock = folder_.parent_path() / "lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) {
    throw std::runtime_error(lock.string() + ": cannot open: " + std::strerror(errno));
  }
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (why == EWOULDBLOCK) {
      throw std::runtime_error(root.string() +
                               ": another vmrd annotate session has this dataset open");
    }
    throw std::runtime_error(lock.string() + ": cannot lock: " + std::strerror(why));
  }
  remove_stale_temporaries(folder_);
}

Journal::~Journal() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

std::vector<std::string> Journal::ids() const {
  std::vector<std::string> out;
  if (!enabled_) return out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder_, ec)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".xml" || p.filename().string()[0] == '.') continue;
    out.push_back(p.stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

fs::path Journal::file(const std::string& id) const {
  return folder_ / (id + ".xml");
}

bool Journal::has(const std::string& id) const {
  std::error_code ec;
  return enabled_ && fs::exists(file(id), ec);
}

Annotation Journal::read(const std::string& id) const {
  return read_annotation(file(id));
}

void Journal::write(const std::string& id, const Annotation& annotation) {
  if (enabled_) write_annotation(file(id), annotation);
}

void Journal::remove(const std::string& id) {
  if (!enabled_) return;
  std::error_code ec;
  fs::remove(file(id), ec);
}

bool Journal::has_classes() const {
  std::error_code ec;
  return enabled_ && fs::exists(folder_ / kClassesFile, ec);
}

std::vector<std::string> Journal::read_classes() const {
  return read_class_file(folder_ / kClassesFile);
}

void Journal::write_classes(const std::vector<std::string>& classes) {
  if (!enabled_) return;
  std::string text;
  for (const std::string& c : classes) text += c + "\n";
  write_file_atomic(folder_ / kClassesFile, text);
}

void Journal::remove_classes() {
  if (!enabled_) return;
  std::error_code ec;
  fs::remove(folder_ / kClassesFile, ec);
}

}  // namespace vmrd::annotator

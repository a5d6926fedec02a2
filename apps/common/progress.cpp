#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace vmrd::cli {

Progress::Progress(std::string label, std::size_t min_total)
    : label_(std::move(label)),
      min_total_(min_total),
      enabled_(::isatty(STDOUT_FILENO) == 1 && ::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() {
  if (shown_) std::fprintf(stderr, "\r\033[K");
}

std::function<void(std::size_t, std::size_t)> Progress::callback() {
  if (!enabled_) return {};
  return [this](std::size_t done, std::size_t total) { update(done, total); };
}

void Progress::update(std::size_t done, std::size_t total) {
  if (total < min_total_) return;
  std::fprintf(stderr, "\r%s %zu/%zu (%zu%%)", label_.c_str(), done, total,
               total == 0 ? 100 : done * 100 / total);
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace vmrd::cli

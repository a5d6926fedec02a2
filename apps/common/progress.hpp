// Progress on a terminal: shown on stderr only when both stdout and stderr are terminals.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace vmrd::cli {

class Progress {
 public:
  // `min_total`: smaller jobs finish too fast to be worth a progress line.
  explicit Progress(std::string label, std::size_t min_total = 2000);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // A callback for LoadOptions::progress / CopyOptions::progress.
  std::function<void(std::size_t, std::size_t)> callback();

 private:
  void update(std::size_t done, std::size_t total);
  std::string label_;
  std::size_t min_total_;
  bool enabled_;
  bool shown_ = false;
};

}  // namespace vmrd::cli

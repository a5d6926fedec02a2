#include "vmrd/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace vmrd {

void parallel_for(std::size_t total, unsigned threads, const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // A thread is worth starting for 64 items or more.
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(total / 64 + 1)));
  constexpr std::size_t kChunk = 16;
  constexpr std::size_t kReportEvery = 512;
  std::atomic<std::size_t> next{0}, done{0};
  auto work = [&](bool report) {
    std::size_t last_report = 0;
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= total) break;
      const std::size_t end = std::min(total, begin + kChunk);
      for (std::size_t k = begin; k < end; ++k) body(k);
      const std::size_t now = done.fetch_add(end - begin) + (end - begin);
      if (report && progress && now - last_report >= kReportEvery) {
        progress(now, total);
        last_report = now;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, false);
  work(true);
  for (std::thread& t : pool) t.join();
  if (progress) progress(total, total);
}

}  // namespace vmrd

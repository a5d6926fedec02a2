// Small helpers shared by the benchmark programs: timing, medians, and the peak memory of a
// child process.
#pragma once

#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace vmrd::bench {

// prefix followed by n. (Not `"literal" + std::to_string(n)`: GCC 12 at -O2 and above warns
// about that with a false -Wrestrict, an error under VMRD_WERROR.)
inline std::string numbered(const char* prefix, long long n) {
  std::string s = prefix;
  s += std::to_string(n);
  return s;
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// User + system CPU time of this process, all its threads, in seconds.
inline double cpu_seconds() {
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// Forks a child that runs `job` (or nothing) and exits; returns the child's peak RSS in MB
// (10^6 bytes). Throws when the child fails; the child prints its error prefixed by `program`.
template <typename Job>
double child_peak_rss_mb(const char* program, Job&& job) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    int code = 0;
    try {
      job();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: child: %s\n", program, e.what());
      code = 2;
    }
    std::fflush(nullptr);
    ::_exit(code);  // no destructors: the peak has been reached
  }
  int status = 0;
  struct rusage usage {};
  while (::wait4(pid, &status, 0, &usage) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("wait4: ") + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("a child process failed (its error is above)");
  }
  return static_cast<double>(usage.ru_maxrss) * 1024.0 / 1e6;  // ru_maxrss is in KiB
}

}  // namespace vmrd::bench

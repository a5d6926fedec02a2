// The vmrd subcommands: each takes its options as a plain struct (filled by main.cpp's parser)
// and returns the process exit code. Output goes to `out`, errors to `err`.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace vmrd::app {

// Exit codes (docs/cli.md).
constexpr int kExitOk = 0;
constexpr int kExitFindings = 1;
constexpr int kExitUsage = 2;  // usage errors and unreadable input

struct StatsCommand {
  std::filesystem::path root;
  std::string split;
  bool json = false;
  unsigned threads = 0;
};
int run_stats(const StatsCommand& cmd, std::ostream& out, std::ostream& err);

struct OrderCommand {
  std::filesystem::path root;
  std::string id;
  std::optional<int> target;
  bool json = false;
};
int run_order(const OrderCommand& cmd, std::ostream& out, std::ostream& err);

struct CopyCommand {
  std::filesystem::path root;
  std::filesystem::path out;
  std::string split;
  bool force = false;
  unsigned threads = 0;
};
int run_copy(const CopyCommand& cmd, std::ostream& out, std::ostream& err);

}  // namespace vmrd::app

// Runs a shell command line for the command-line tests: its exit code, stdout and stderr.
#pragma once

#include <string>

namespace vmrd::testing {

struct CommandResult {
  int exit_code;  // -1 when the command did not exit normally (killed by a signal)
  std::string out;
  std::string err;
};

// Runs `command_line` with /bin/sh, stdin from /dev/null, stdout and stderr captured.
CommandResult run_command(const std::string& command_line);

}  // namespace vmrd::testing

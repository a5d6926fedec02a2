#include "support/run_command.hpp"

#include <sys/wait.h>

#include <cstdlib>

#include "support/temp_dir.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd::testing {

CommandResult run_command(const std::string& command_line) {
  TempDir dir;
  const std::string cmd =
      command_line + " >" + (dir / "out").string() + " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(dir / "out"),
          read_file(dir / "err")};
}

}  // namespace vmrd::testing

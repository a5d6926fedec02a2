// What the vmrd and vmrn programs share around their subcommands: the exit codes, the runner of
// a command body, and main's loop (parse, map errors to exit codes, run the chosen subcommand).
#pragma once

#include <CLI/CLI.hpp>

#include <exception>
#include <functional>
#include <ostream>

#include "vmrd/utf8.hpp"

namespace vmrd::cli {

// Exit codes (docs/cli.md).
constexpr int kExitOk = 0;
constexpr int kExitFindings = 1;
constexpr int kExitUsage = 2;  // usage errors and unreadable input

// Runs a subcommand once its options are parsed; returns the exit code.
using Runner = std::function<int()>;
// Declares one subcommand's options on `app` and sets `run` to what runs it.
using AddCommand = CLI::App* (*)(CLI::App& app, Runner& run);

// Runs a command body; an exception (bad input: the message names file, line and column) becomes
// exit code 2 with its message on `err`, bytes that are not UTF-8 written `\xFF` (utf8.hpp).
template <typename F>
int guarded(std::ostream& err, F&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    err << escape_invalid_utf8(e.what()) << "\n";
  }
  return kExitUsage;
}

// main's body: declares every subcommand on `app` (which requires one), parses the arguments and
// runs the one given. --help and --version print and exit 0; an unknown subcommand or option and
// a bad value print a usage error with the nearest spellings (suggest.hpp) and return kExitUsage.
int run_program(CLI::App& app, std::initializer_list<AddCommand> commands, int argc, char** argv);

}  // namespace vmrd::cli

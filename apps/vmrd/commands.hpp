// The vmrd subcommands. Each takes its options as a plain struct and returns the process exit
// code, writing output to `out` and errors to `err`; each also has an add_*_command that
// declares its options on the parser and sets `run` to call it. main.cpp only wires them up.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <ostream>
#include <string>

#include "program.hpp"
#include "progress.hpp"
#include "vmrd/number.hpp"
#include "vmrd/types.hpp"
#include "vmrd/utf8.hpp"

namespace vmrd::app {

using cli::guarded;
using cli::kExitFindings;
using cli::kExitOk;
using cli::kExitUsage;
using cli::Progress;
using cli::Runner;

// load_dataset with progress on a terminal.
Dataset load_with_progress(const std::filesystem::path& root, const std::string& split,
                           unsigned threads);

using vmrd::plural;

struct StatsCommand {
  std::filesystem::path root;
  std::string split;
  bool json = false;
  std::filesystem::path plot;
  unsigned threads = 0;
};
int run_stats(const StatsCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_stats_command(CLI::App& app, Runner& run);

struct OrderCommand {
  std::filesystem::path root;
  std::string id;
  std::optional<int> target;
  bool json = false;
};
int run_order(const OrderCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_order_command(CLI::App& app, Runner& run);

struct CopyCommand {
  std::filesystem::path root;
  std::filesystem::path out;
  std::string split;
  bool force = false;
  unsigned threads = 0;
};
int run_copy(const CopyCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_copy_command(CLI::App& app, Runner& run);

struct ValidateCommand {
  std::filesystem::path root;
  bool json = false;
  std::string fail_on = "error";
  std::string split;
  std::filesystem::path classes;
  bool no_images = false;
  unsigned threads = 0;
  std::size_t max_per_code = 20;  // 0: every finding
};
int run_validate(const ValidateCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_validate_command(CLI::App& app, Runner& run);

struct FixCommand {
  std::filesystem::path root;
  std::filesystem::path out;
  bool in_place = false;
  bool dry_run = false;
  bool force = false;
  std::size_t max_per_code = 20;  // 0: every repair listed
  std::filesystem::path classes;
};
int run_fix(const FixCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_fix_command(CLI::App& app, Runner& run);

struct SplitCommand {
  std::filesystem::path root;
  double test_ratio = 0.1;
  std::uint64_t seed = 0;
  std::string stratify = "objects";
  std::string group;
  std::string names = "trainval,test";
  bool force = false;
};
int run_split(const SplitCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_split_command(CLI::App& app, Runner& run);

struct EvalCommand {
  std::filesystem::path root;
  std::string split;
  std::filesystem::path pred;
  bool json = false;
  std::optional<double> rel_threshold;
  std::filesystem::path classes;
  std::string ap = "voc07";
  unsigned threads = 0;
};
int run_eval(const EvalCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_eval_command(CLI::App& app, Runner& run);

struct SynthCommand {
  std::filesystem::path out;
  int images = 0;
  std::uint64_t seed = 0;
  std::filesystem::path objects;
  std::string objects_mode = "add";  // add, replace
  int min_objects = 2;
  int max_objects = 5;
  std::string size = "640x480";
  unsigned threads = 0;
  bool urdf = false;
  bool force = false;
};
int run_synth(const SynthCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_synth_command(CLI::App& app, Runner& run);

struct RenderCommand {
  std::filesystem::path root;
  std::string id;
  std::filesystem::path output;
  std::filesystem::path pred;
  std::optional<double> rel_threshold;
};
int run_render(const RenderCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_render_command(CLI::App& app, Runner& run);

// vmrd convert (convert_command.cpp).
struct ConvertCommand {
  std::string from;  // vmrd, coco, labelimg, regrad
  std::string to;    // vmrd, coco, labelimg, scene-graph
  std::filesystem::path input;
  std::filesystem::path output;
  std::string split;
  bool force = false;
  unsigned threads = 0;
};
int run_convert(const ConvertCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_convert_command(CLI::App& app, Runner& run);

struct ExportTensorsCommand {
  std::filesystem::path root;
  std::string split;
  int size = 300;
  std::filesystem::path output;
  bool compress = false;
  bool force = false;
};
int run_export_tensors(const ExportTensorsCommand& cmd, std::ostream& out, std::ostream& err);

// vmrd export-tensors (export_tensors_command.cpp).
CLI::App* add_export_tensors_command(CLI::App& app, Runner& run);

struct AnnotateCommand {
  std::filesystem::path root;
  std::filesystem::path script;  // empty: the window
  bool keep_going = false;
  bool recover = false;           // restore the recovered edits of an earlier session
  bool discard_recovery = false;  // drop them
  double autosave = 30;           // seconds; 0: journal after every change
  bool no_journal = false;
};
int run_annotate(const AnnotateCommand& cmd, std::ostream& out, std::ostream& err);

// vmrd annotate (annotate_command.cpp).
CLI::App* add_annotate_command(CLI::App& app, Runner& run);

}  // namespace vmrd::app

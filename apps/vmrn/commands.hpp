// The vmrn subcommands: each parses its options into a plain struct and calls the library
// (vmrn::net, vmrn::report); main.cpp only lists them. Without libtorch, train, predict and bench
// are declared by no_torch_commands.cpp. Exit codes as vmrd's (docs/cli.md): 0 done, 2 usage
// errors and unreadable input.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "program.hpp"

namespace vmrn::app {

using vmrd::cli::kExitOk;
using vmrd::cli::kExitUsage;
using vmrd::cli::Runner;

// The help of --scores (predict, pick): NetConfig::detection_scores.
inline const char* scores_help() {
  return "How detections are scored: class (per class, NMS per class; the run's unless it says "
         "otherwise) or objectness (objectness x P(class | object), NMS over all classes)";
}

struct PredictCommand {
  std::filesystem::path model;   // run folder
  std::filesystem::path data;    // dataset folder, or
  std::filesystem::path images;  // a folder of plain pictures
  std::string split;
  std::filesystem::path output;
  std::filesystem::path pictures;  // a folder for the pictures of the predicted scenes, or empty
  double relation_threshold = 0.5;
  std::string weights = "best";  // best, trained or averaged (vmrn::Weights)
  bool flip = false;             // PredictOptions::flip
  std::string scores;            // NetConfig::detection_scores, or empty: the run's
  int threads = 0;
  std::string device = "auto";
};
int run_predict(const PredictCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_predict_command(CLI::App& app, Runner& run);

struct PickCommand {
  std::filesystem::path model;  // run folder
  std::filesystem::path image;  // the picture
  std::string target;           // an object's number or a class name, or empty
  bool json = false;
  std::filesystem::path picture;  // FILE.png, or empty
  double threshold = 0.5;
  std::string weights = "best";
  std::string scores;  // NetConfig::detection_scores, or empty: the run's
  int threads = 0;
  std::string device = "auto";
};
int run_pick(const PickCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_pick_command(CLI::App& app, Runner& run);

struct BenchCommand {
  std::filesystem::path model;  // run folder, or empty for an untrained `config`
  std::string config = "compact";
  std::filesystem::path data;  // tensor file, or empty
  std::vector<int> objects = {2, 5, 10};
  int runs = 20;
  bool flip = false;  // BenchOptions::flip
  int threads = 0;
  std::string device = "auto";
};
int run_bench(const BenchCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_bench_command(CLI::App& app, Runner& run);

struct ReportCommand {
  std::filesystem::path run, data;
  std::string split;
  std::filesystem::path predictions;
  std::size_t images = 6;
  std::optional<double> relation_threshold;
};
int run_report(const ReportCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_report_command(CLI::App& app, Runner& run);

struct CompareCommand {
  std::vector<std::filesystem::path> runs;  // run folders
  std::filesystem::path output;             // FILE.png
  std::string axis = "iteration";           // or "minutes" (vmrn::CompareAxis)
};
int run_compare(const CompareCommand& cmd, std::ostream& out, std::ostream& err);
CLI::App* add_compare_command(CLI::App& app, Runner& run);

// vmrn train: the options map one to one onto vmrn::TrainOptions (train_command.cpp).
CLI::App* add_train_command(CLI::App& app, Runner& run);

}  // namespace vmrn::app

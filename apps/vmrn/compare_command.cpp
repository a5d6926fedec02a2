// vmrn compare: several runs' training curves in one picture (vmrn/curves.hpp), and a table of
// their last validations.
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "vmrd/pictures/png.hpp"
#include "vmrn/report/curves.hpp"

namespace vmrn::app {

namespace fs = std::filesystem;

int run_compare(const CompareCommand& cmd, std::ostream& out, std::ostream& err) {
  try {
    vmrd::check_png_name(cmd.output);
    const std::vector<std::string> names = run_names(cmd.runs);
    std::vector<NamedLog> runs;
    for (std::size_t k = 0; k < cmd.runs.size(); ++k) {
      std::error_code ec;
      if (!fs::is_directory(cmd.runs[k], ec))
        throw std::invalid_argument(cmd.runs[k].string() + ": no such run folder");
      runs.push_back({names[k], read_training_log(cmd.runs[k])});
    }
    const CompareAxis axis = cmd.axis == "minutes" ? CompareAxis::minutes : CompareAxis::iteration;
    vmrd::write_png(cmd.output, plot_run_comparison(runs, axis));
    out << comparison_table(runs) << "wrote " << cmd.output.string() << " (" << runs.size()
        << (runs.size() == 1 ? " run" : " runs") << ", by " << cmd.axis << ")\n";
    return kExitOk;
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return kExitUsage;
  }
}

CLI::App* add_compare_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<CompareCommand>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Several runs' training curves in one picture, and their last validations");
  sub->add_option("runs", cmd->runs, "Run folders of vmrn train (at most 7)")->required();
  sub->add_option("-o,--output", cmd->output, "The picture (FILE.png), written atomically")
      ->required();
  sub->add_option("--x", cmd->axis,
                  "The horizontal axis: iteration (the default) or minutes since the run began")
      ->check(CLI::IsMember({"iteration", "minutes"}));
  run = [cmd] { return run_compare(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrn::app

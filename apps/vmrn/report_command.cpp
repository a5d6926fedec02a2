// vmrn report: the Markdown report of a run on a dataset split (vmrn/report.hpp): the metrics
// table laid out like the paper's, the training summary and curves, and test images drawn with
// their predictions.
#include <iostream>
#include <memory>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrn/report/report.hpp"

namespace vmrn::app {

namespace cli = vmrd::cli;

int run_report(const ReportCommand& cmd, std::ostream& out, std::ostream& err) {
  try {
    ReportOptions o;
    o.run = cmd.run;
    o.data = cmd.data;
    o.split = cmd.split;
    o.predictions = cmd.predictions;
    o.images = cmd.images;
    o.relation_threshold = cmd.relation_threshold;
    const ReportResult r = write_report(o);
    out << "wrote " << r.report.string() << " (" << r.metrics.images << " images scored, "
        << r.pictures.size() << " pictured)\n";
    return kExitOk;
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return kExitUsage;
  }
}

CLI::App* add_report_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<ReportCommand>();
  CLI::App* sub = app.add_subcommand(
      "report", "A run's report: metrics table, training curves, test images with predictions");
  sub->add_option("--run", cmd->run, "Run folder of vmrn train (report.md is written there)")
      ->required();
  sub->add_option("--data", cmd->data, "Dataset folder")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--split", cmd->split, "Split (ImageSets/Main/NAME.txt); default: every image");
  sub->add_option("--pred", cmd->predictions, "Predictions file of vmrn predict on that split")
      ->required();
  sub->add_option("--images", cmd->images, "Test images to draw (default 6)")
      ->check(cli::whole_number_at_least(0));
  sub->add_option("--rel-threshold", cmd->relation_threshold,
                  "Overrides the predictions file's relation score threshold")
      ->check(cli::number_in(0, 1));
  run = [cmd] { return run_report(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrn::app

// vmrd export-tensors: a split as training tensors in one HDF5 file (docs/tensors.md).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "vmrd/tensors/tensors.hpp"

namespace vmrd::app {

int run_export_tensors(const ExportTensorsCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    TensorExportOptions options;
    options.split = cmd.split;
    options.size = cmd.size;
    options.compress = cmd.compress;
    options.force = cmd.force;
    Progress progress("exporting", 500);
    options.progress = progress.callback();
    const auto start = std::chrono::steady_clock::now();
    const TensorExportSummary s = export_tensors(cmd.root, cmd.output, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.1f s", seconds);
    out << "wrote " << plural(s.images, "image", "images") << " (" << cmd.size << "x" << cmd.size
        << "), " << plural(s.objects, "object", "objects") << ", "
        << plural(s.grasps, "grasp", "grasps") << " to " << cmd.output.string() << " (" << rate
        << ")\n";
    return kExitOk;
  });
}

CLI::App* add_export_tensors_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<ExportTensorsCommand>();
  CLI::App* sub = app.add_subcommand(
      "export-tensors", "Training tensors (images, boxes, relations, grasps) in one HDF5 file");
  sub->add_option("ROOT", cmd->root, "Dataset folder")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--split", cmd->split,
                  "Split to export (ImageSets/Main/NAME.txt); default: every annotation");
  sub->add_option("--size", cmd->size, "Images are resized to SIZE x SIZE (default 300)")
      ->check(cli::whole_number_in(1, 4096));
  sub->add_option("-o,--output", cmd->output, "Output file (.h5)")->required();
  sub->add_flag("--compress", cmd->compress, "Deflate (level 4, with shuffle) every chunk");
  sub->add_flag("--force", cmd->force, "Replace an existing output file");
  run = [cmd] { return run_export_tensors(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app

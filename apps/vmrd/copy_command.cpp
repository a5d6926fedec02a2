// vmrd copy: a copy of a dataset, every annotation rewritten by the library.
#include <iostream>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "vmrd/copy.hpp"

namespace vmrd::app {

int run_copy(const CopyCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const Dataset ds = load_with_progress(cmd.root, cmd.split, cmd.threads);
    Progress progress("writing");
    CopyOptions options;
    options.force = cmd.force;
    options.progress = progress.callback();
    const CopyResult r = copy_dataset(ds, cmd.out, options);
    out << "copied " << plural(r.annotations, "annotation", "annotations") << ", "
        << plural(r.images, "image", "images") << ", "
        << plural(r.grasp_files, "grasp file", "grasp files") << " and "
        << plural(r.image_sets, "split list", "split lists") << " to " << cmd.out.string() << "\n";
    for (const std::string& note : r.notes) out << note << "\n";
    return kExitOk;
  });
}

CLI::App* add_copy_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<CopyCommand>();
  CLI::App* sub =
      app.add_subcommand("copy", "Copy a dataset, every annotation rewritten by the library");
  sub->add_option("ROOT", cmd->root, "Dataset folder")->required();
  sub->add_option("-o,--output", cmd->out, "Output folder")->required();
  sub->add_option("--split", cmd->split, "Only the images of this split");
  sub->add_flag("--force", cmd->force, "Write into an existing non-empty folder");
  sub->add_option("--threads", cmd->threads, "Threads for reading (default: one per core)")
      ->check(cli::whole_number_at_least(0));
  run = [cmd] { return run_copy(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app

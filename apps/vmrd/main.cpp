// vmrd: the command-line front end. Each subcommand declares its options and its runner in its
// own file (commands.hpp); main only lists them (apps/common/program.hpp runs the one given).
#include "commands.hpp"
#include "program.hpp"

int main(int argc, char** argv) {
  using namespace vmrd::app;
  CLI::App app{"vmrd: read, check, convert and evaluate VMRD datasets", "vmrd"};
  app.set_version_flag("--version", "vmrd 0.1.0");
  return vmrd::cli::run_program(
      app,
      {add_validate_command, add_fix_command, add_split_command, add_stats_command,
       add_order_command, add_copy_command, add_eval_command, add_render_command, add_synth_command,
       add_convert_command, add_export_tensors_command, add_annotate_command},
      argc, argv);
}

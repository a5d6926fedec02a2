// vmrn: the network's command line. Each subcommand declares its options and its runner in its
// own file (commands.hpp); main only lists them (apps/common/program.hpp runs the one given).
// A build without libtorch has report and compare; train, predict, pick and bench then say that
// they need a build with libtorch (no_torch_commands.cpp).
#include "commands.hpp"
#include "program.hpp"
#if VMRN_WITH_TORCH
#include "vmrn/net/device.hpp"
#endif

int main(int argc, char** argv) {
  using namespace vmrn::app;
#if VMRN_WITH_TORCH
  // Before libtorch allocates anything: freed tensors stay in the process (device.hpp).
  vmrn::keep_freed_memory();
#endif
  CLI::App app{"vmrn: train and run the Visual Manipulation Relationship Network", "vmrn"};
  app.set_version_flag("--version", "vmrn 0.1.0");
  return vmrd::cli::run_program(app,
                                {add_train_command, add_predict_command, add_pick_command,
                                 add_bench_command, add_report_command, add_compare_command},
                                argc, argv);
}

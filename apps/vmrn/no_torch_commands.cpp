// train, predict, pick and bench in a build without libtorch (VMRD_WITH_TORCH=OFF): each is
// declared, takes any arguments, and says that it needs a build with libtorch (exit 2). report and
// compare need no libtorch and are there in every build.
#include <iostream>
#include <string>

#include "commands.hpp"

namespace vmrn::app {

namespace {

CLI::App* add_needs_torch(CLI::App& app, Runner& run, const std::string& name,
                          const std::string& description) {
  CLI::App* sub = app.add_subcommand(name, description + " (needs a build with libtorch)");
  sub->allow_extras();
  run = [name] {
    std::cerr << "vmrn " << name
              << ": this vmrn was built without libtorch (VMRD_WITH_TORCH=OFF); train, predict, "
                 "pick and bench need a build with libtorch\n";
    return kExitUsage;
  };
  return sub;
}

}  // namespace

CLI::App* add_train_command(CLI::App& app, Runner& run) {
  return add_needs_torch(app, run, "train", "Train (or resume) VMRN on training tensors");
}

CLI::App* add_predict_command(CLI::App& app, Runner& run) {
  return add_needs_torch(app, run, "predict",
                         "Detections and relations of a trained run on a dataset split");
}

CLI::App* add_pick_command(CLI::App& app, Runner& run) {
  return add_needs_torch(app, run, "pick", "What to pick first in a picture");
}

CLI::App* add_bench_command(CLI::App& app, Runner& run) {
  return add_needs_torch(app, run, "bench", "Latency per image and peak memory");
}

}  // namespace vmrn::app

// vmrn bench: per-image latency at batch 1 (feature extractor, detector, OP2L + relation head) for
// several object counts, and peak memory, of a trained run or of an untrained config.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/bench.hpp"
#include "vmrn/net/checkpoint.hpp"
#include "vmrn/net/device.hpp"
#include "vmrn/net/net_config.hpp"

namespace vmrn::app {

namespace cli = vmrd::cli;

int run_bench(const BenchCommand& cmd, std::ostream& out, std::ostream& err) {
  try {
    set_threads(cmd.threads);
    const c10::Device device = resolve_device(cmd.device);
    std::optional<vmrd::TensorFile> images;
    if (!cmd.data.empty()) images.emplace(cmd.data);
    NetConfig config;
    if (!cmd.model.empty()) {
      config = read_checkpoint_config(cmd.model / "checkpoint.pt");
    } else {
      const int classes = images ? static_cast<int>(images->classes().size()) : 31;
      config = make_config(cmd.config, classes, images ? images->image_size() : 300);
    }
    Vmrn net(config);
    if (!cmd.model.empty()) load_weights(cmd.model / "checkpoint.pt", *net);
    net->to(device);
    BenchOptions options;
    options.objects = cmd.objects;
    options.runs = cmd.runs;
    options.flip = cmd.flip;
    const BenchResult r = bench(*net, options, images ? &*images : nullptr);
    out << (cmd.model.empty() ? "untrained " + config.name
                              : cmd.model.string() + " (" + config.name + ")")
        << " at " << config.image_size << "x" << config.image_size << "\n"
        << format_bench(r);
    for (const BenchRow& row : r.rows)
      if (row.objects == 5) {
        char line[200];
        std::snprintf(line, sizeof line,
                      "at 5 objects: %.2f ms per image (%.2f x the 60 ms target), OP2L + relation "
                      "head %.1f%% of it (target <= 25%%)\n",
                      row.total_ms(), row.total_ms() / 60.0, 100 * row.relation_share());
        out << line;
      }
    return kExitOk;
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return kExitUsage;
  }
}

CLI::App* add_bench_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<BenchCommand>();
  CLI::App* sub = app.add_subcommand(
      "bench", "Latency per image (features, detector, OP2L + relation head) and peak memory");
  auto* model = sub->add_option("--model", cmd->model, "Run folder of vmrn train (checkpoint.pt)")
                    ->check(CLI::ExistingDirectory);
  auto* config =
      sub->add_option("--config", cmd->config, "Or an untrained network: compact or vgg16")
          ->check(CLI::IsMember(config_names()));
  model->excludes(config);
  sub->add_option("--data", cmd->data,
                  "Tensor file whose first image is used (default: a pseudo-random image)")
      ->check(CLI::ExistingFile);
  sub->add_option("--objects", cmd->objects, "Object counts (default 2,5,10)")
      ->delimiter(',')
      ->check(cli::whole_number_in(2, 100));
  sub->add_option("--runs", cmd->runs, "Timed runs per part; the median is shown (default 20)")
      ->check(cli::whole_number_at_least(1));
  sub->add_flag("--flip", cmd->flip,
                "Time vmrn predict --flip: each part also on the image flipped left to right");
  sub->add_option("--threads", cmd->threads, "libtorch threads (default: all cores)")
      ->check(cli::whole_number_at_least(1));
  sub->add_option("--device", cmd->device, device_help());
  sub->callback([sub] {
    if (sub->count("--model") == 0 && sub->count("--config") == 0)
      throw CLI::ValidationError("--model or --config is required");
  });
  run = [cmd] { return run_bench(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrn::app

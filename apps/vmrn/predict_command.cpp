// vmrn predict: the predictions file (docs/evaluation.md) of a trained run on a dataset split.
// The split's images go through vmrd::export_tensors first (into a temporary file), so they are
// decoded and resized exactly as the training tensors were.
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/checkpoint.hpp"
#include "vmrn/net/device.hpp"
#include "vmrn/net/predictor.hpp"

namespace vmrn::app {

namespace cli = vmrd::cli;

int run_predict(const PredictCommand& cmd, std::ostream& out, std::ostream& err) {
  const std::filesystem::path tensors =
      std::filesystem::temp_directory_path() / ("vmrn-predict-" + std::to_string(getpid()) + ".h5");
  try {
    set_threads(cmd.threads);
    const c10::Device device = resolve_device(cmd.device);
    const std::filesystem::path checkpoint = cmd.model / "checkpoint.pt";
    Vmrn net(read_checkpoint_config(checkpoint));
    load_weights(checkpoint, *net,
                 cmd.weights == "trained"    ? Weights::trained
                 : cmd.weights == "averaged" ? Weights::averaged
                                             : Weights::best);
    net->to(device);
    vmrd::TensorExportOptions options;
    options.split = cmd.split;
    options.size = net->config().image_size;
    options.force = true;
    vmrd::export_tensors(cmd.data, tensors, options);
    const vmrd::TensorFile file(tensors);
    if (file.classes().size() != static_cast<std::size_t>(net->config().num_classes))
      throw std::runtime_error(cmd.data.string() + ": " + std::to_string(file.classes().size()) +
                               " classes, but the model was trained on " +
                               std::to_string(net->config().num_classes));
    PredictOptions predict_options;
    predict_options.relation_threshold = cmd.relation_threshold;
    predict_options.flip = cmd.flip;
    const Predictions predictions = predict(*net, file, predict_options);
    write_predictions(cmd.output, predictions);
    std::filesystem::remove(tensors);
    out << "predicted " << predictions.images.size() << " images to " << cmd.output.string()
        << "\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(tensors, ignored);
    err << e.what() << "\n";
    return kExitUsage;
  }
}

CLI::App* add_predict_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<PredictCommand>();
  CLI::App* sub =
      app.add_subcommand("predict", "Detections and relations of a trained run on a dataset split");
  sub->add_option("--model", cmd->model, "Run folder of vmrn train (its checkpoint.pt)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--data", cmd->data, "Dataset folder")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--split", cmd->split, "Split (ImageSets/Main/NAME.txt); default: every image");
  sub->add_option("-o,--output", cmd->output, "Predictions file (.json)")->required();
  sub->add_option("--rel-threshold", cmd->relation_threshold,
                  "Relations among detections of at least this score (default 0.5)")
      ->check(cli::number_in(0, 1));
  sub->add_option("--weights", cmd->weights,
                  "best (the run's moving average of the weights when it kept one, vmrn train "
                  "--ema; else the trained weights; the default), trained (the last step's) or "
                  "averaged")
      ->check(CLI::IsMember({"best", "trained", "averaged"}));
  sub->add_flag("--flip", cmd->flip,
                "Also run every image flipped left to right and average the two passes' "
                "detections (per default box, before NMS) and relation scores (twice the time)");
  sub->add_option("--threads", cmd->threads, "libtorch threads (default: all cores)")
      ->check(cli::whole_number_at_least(1));
  sub->add_option("--device", cmd->device, device_help());
  run = [cmd] { return run_predict(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrn::app

// vmrn predict: the predictions file (docs/evaluation.md) of a trained run on a dataset split, or
// on a folder of plain pictures. A split's images go through vmrd::export_tensors first (into a
// temporary file), so they are decoded and resized exactly as the training tensors were; plain
// pictures go through vmrd::tensor_image, the same conversion.
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrd/utf8.hpp"
#include "vmrn/metrics/pick.hpp"
#include "vmrn/net/checkpoint.hpp"
#include "vmrn/net/device.hpp"
#include "vmrn/net/predictor.hpp"
#include "vmrn/net/trainer.hpp"
#include "vmrn/report/prediction_picture.hpp"

namespace vmrn::app {

namespace cli = vmrd::cli;

namespace {

// OUT/ID.png for each image: its predicted scene (write_predicted_scene_picture).
void write_pictures(const std::filesystem::path& folder, const Predictions& predictions,
                    const std::vector<std::filesystem::path>& images, double threshold) {
  std::filesystem::create_directories(folder);
  for (std::size_t k = 0; k < predictions.images.size(); ++k) {
    const ImagePredictions& image = predictions.images[k];
    write_predicted_scene_picture(folder / (image.id + ".png"), images[k],
                                  predicted_scene(image, threshold), image.id);
  }
}

// The split's images through the tensor file's conversion: the predictions, with gt_relations.
Predictions predict_split(Vmrn& net, const PredictCommand& cmd, const PredictOptions& options) {
  const std::filesystem::path tensors =
      std::filesystem::temp_directory_path() / ("vmrn-predict-" + std::to_string(getpid()) + ".h5");
  struct Remove {
    std::filesystem::path path;
    ~Remove() {
      std::error_code ignored;
      std::filesystem::remove(path, ignored);
    }
  } remove{tensors};
  vmrd::TensorExportOptions export_options;
  export_options.split = cmd.split;
  export_options.size = net->config().image_size;
  export_options.force = true;
  vmrd::export_tensors(cmd.data, tensors, export_options);
  const vmrd::TensorFile file(tensors);
  if (file.classes().size() != static_cast<std::size_t>(net->config().num_classes))
    throw std::runtime_error(cmd.data.string() + ": " + std::to_string(file.classes().size()) +
                             " classes, but the model was trained on " +
                             std::to_string(net->config().num_classes));
  return predict(*net, file, options);
}

}  // namespace

int run_predict(const PredictCommand& cmd, std::ostream& out, std::ostream& err) {
  return cli::guarded(err, [&] {
    set_threads(cmd.threads);
    Vmrn net = load_run_network(cmd.model, weights_named(cmd.weights), resolve_device(cmd.device));
    if (!cmd.scores.empty()) net->set_detection_scores(cmd.scores);
    PredictOptions options;
    options.relation_threshold = cmd.relation_threshold;
    options.flip = cmd.flip;
    if (!cmd.images.empty()) {
      const PicturePredictions result =
          predict_pictures(*net, run_classes(cmd.model), picture_files(cmd.images), options);
      for (const PictureFailure& f : result.failures)
        err << "vmrn predict: " << vmrd::escape_invalid_utf8(f.path.string()) << ": " << f.reason
            << "\n";
      if (result.predictions.images.empty())
        throw std::runtime_error(cmd.images.string() + ": no picture could be read" +
                                 (result.failures.empty() ? " (no .jpg, .jpeg or .png file)" : ""));
      write_predictions(cmd.output, result.predictions);
      if (!cmd.pictures.empty())
        write_pictures(cmd.pictures, result.predictions, result.paths, cmd.relation_threshold);
      out << "predicted " << result.predictions.images.size() << " pictures to "
          << cmd.output.string();
      if (!result.failures.empty()) out << " (" << result.failures.size() << " not read)";
      out << "\n";
      return result.failures.empty() ? kExitOk : vmrd::cli::kExitFindings;
    }
    const Predictions predictions = predict_split(net, cmd, options);
    write_predictions(cmd.output, predictions);
    if (!cmd.pictures.empty()) {
      std::vector<std::filesystem::path> images;
      for (const ImagePredictions& image : predictions.images)
        images.push_back(vmrd::image_path(cmd.data, image.id));
      write_pictures(cmd.pictures, predictions, images, cmd.relation_threshold);
    }
    out << "predicted " << predictions.images.size() << " images to " << cmd.output.string()
        << "\n";
    return kExitOk;
  });
}

CLI::App* add_predict_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<PredictCommand>();
  CLI::App* sub = app.add_subcommand(
      "predict", "Detections and relations of a trained run on a dataset split or on pictures");
  sub->add_option("--model", cmd->model, "Run folder of vmrn train (its checkpoint.pt)")
      ->required()
      ->check(CLI::ExistingDirectory);
  CLI::Option* data =
      sub->add_option("--data", cmd->data, "Dataset folder")->check(CLI::ExistingDirectory);
  CLI::Option* images = sub->add_option("--images", cmd->images,
                                        "Folder of plain pictures (.jpg, .jpeg, .png; any size, no "
                                        "annotations) instead of a dataset")
                            ->check(CLI::ExistingDirectory);
  data->excludes(images);
  sub->add_option("--split", cmd->split, "Split (ImageSets/Main/NAME.txt); default: every image")
      ->needs(data);
  sub->add_option("-o,--output", cmd->output, "Predictions file (.json)")->required();
  sub->add_option("--pictures", cmd->pictures,
                  "Also draw each image's predicted objects, tree and pick order into this "
                  "folder (ID.png)");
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
  sub->add_option("--scores", cmd->scores, scores_help())
      ->check(CLI::IsMember({"class", "objectness"}));
  sub->add_option("--threads", cmd->threads, "libtorch threads (default: all cores)")
      ->check(cli::whole_number_at_least(1));
  sub->add_option("--device", cmd->device, device_help());
  sub->callback([data, images] {
    if (data->count() == 0 && images->count() == 0)
      throw CLI::ValidationError("--data or --images is required");
  });
  run = [cmd] { return run_predict(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrn::app

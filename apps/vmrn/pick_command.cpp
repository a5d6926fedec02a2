// vmrn pick: from one picture to what the robot picks first. The run's network predicts the
// objects and relations (vmrn::predict_pictures), vmrn::predicted_scene makes the acyclic tree,
// vmrd::pick_layers and vmrd::pick_sequence the order; printed as text or JSON, and drawn with
// --picture.
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/number.hpp"
#include "vmrd/pictures/png.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/utf8.hpp"
#include "vmrn/metrics/pick.hpp"
#include "vmrn/net/checkpoint.hpp"
#include "vmrn/net/device.hpp"
#include "vmrn/net/predictor.hpp"
#include "vmrn/net/trainer.hpp"
#include "vmrn/report/prediction_picture.hpp"

namespace vmrn::app {

namespace cli = vmrd::cli;
using ordered_json = nlohmann::ordered_json;

namespace {

// The object --target names: an <index> of the scene, or a class name (the most confident
// detection of that class). Throws std::invalid_argument when none is.
int target_index(const PredictedScene& scene, const std::string& target) {
  const auto& objects = scene.annotation.objects;
  if (const std::optional<long long> n = cli::parse_whole_number(target)) {
    if (*n >= 1 && static_cast<std::size_t>(*n) <= objects.size()) return static_cast<int>(*n);
    throw std::invalid_argument("--target " + target + ": the picture has " +
                                std::to_string(objects.size()) + " objects (1 to " +
                                std::to_string(objects.size()) + ")");
  }
  for (const vmrd::Object& o : objects)  // best first
    if (vmrd::class_key(o.name) == vmrd::class_key(target)) return o.index;
  throw std::invalid_argument("--target " + target + ": no " + target + " was detected");
}

std::string box_text(const vmrd::Box& b) {
  return "[" + vmrd::format_printf("%.0f", b.xmin) + ", " + vmrd::format_printf("%.0f", b.ymin) +
         ", " + vmrd::format_printf("%.0f", b.xmax) + ", " + vmrd::format_printf("%.0f", b.ymax) +
         "]";
}

void print_text(std::ostream& out, const std::string& name, const PredictedScene& scene,
                double threshold, const std::vector<std::vector<int>>& layers,
                const std::vector<int>& sequence, std::optional<int> target) {
  const auto label = [&](int index) { return scene_object_label(scene, index); };
  const std::size_t n = scene.annotation.objects.size();
  out << vmrd::escape_invalid_utf8(name) << ": " << n << (n == 1 ? " object" : " objects")
      << " (detections of score >= " << vmrd::format_printf("%g", threshold) << ")\n";
  for (std::size_t k = 0; k < n; ++k)
    out << "  " << label(static_cast<int>(k) + 1) << "  score "
        << vmrd::format_printf("%.2f", scene.scores[k]) << "  box "
        << box_text(scene.annotation.objects[k].box) << "\n";
  out << "what rests on what:" << (scene.supports.empty() ? " nothing" : "") << "\n";
  for (const PredictedSupport& s : scene.supports)
    out << "  " << label(s.child) << " rests on " << label(s.parent) << "  "
        << vmrd::format_printf("%.2f", s.confidence)
        << (s.kept ? "" : "  (left out: it would close a cycle with the more confident ones)")
        << "\n";
  out << "pick order (the objects of a layer in any order):\n";
  for (std::size_t k = 0; k < layers.size(); ++k) {
    out << "  layer " << k + 1 << ":";
    for (std::size_t m = 0; m < layers[k].size(); ++m)
      out << (m == 0 ? " " : ", ") << label(layers[k][m]);
    out << (k == 0 ? "   <- free to pick now" : "") << "\n";
  }
  if (!sequence.empty() && !target) out << "pick first: " << label(sequence.front()) << "\n";
  if (target) {
    out << "to pick " << label(*target) << ": ";
    if (sequence.size() == 1) {
      out << "nothing rests on it, pick it now\n";
    } else {
      out << "first pick";
      for (std::size_t m = 0; m + 1 < sequence.size(); ++m)
        out << (m == 0 ? " " : ", ") << label(sequence[m]);
      out << "\n";
    }
  }
}

ordered_json scene_json(const std::string& name, const PredictedScene& scene,
                        const std::vector<std::vector<int>>& layers,
                        const std::vector<int>& sequence, std::optional<int> target) {
  ordered_json j;
  j["picture"] = vmrd::escape_invalid_utf8(name);
  j["objects"] = ordered_json::array();
  for (std::size_t k = 0; k < scene.annotation.objects.size(); ++k) {
    const vmrd::Object& o = scene.annotation.objects[k];
    j["objects"].push_back({{"index", o.index},
                            {"label", vmrd::escape_invalid_utf8(o.name)},
                            {"score", scene.scores[k]},
                            {"box", {o.box.xmin, o.box.ymin, o.box.xmax, o.box.ymax}}});
  }
  j["supports"] = ordered_json::array();
  for (const PredictedSupport& s : scene.supports)
    j["supports"].push_back(
        {{"child", s.child}, {"parent", s.parent}, {"confidence", s.confidence}, {"kept", s.kept}});
  j["layers"] = layers;
  if (target) {
    j["target"] = *target;
  } else if (!sequence.empty()) {
    j["first"] = sequence.front();
  }
  j["sequence"] = sequence;
  return j;
}

}  // namespace

int run_pick(const PickCommand& cmd, std::ostream& out, std::ostream& err) {
  return cli::guarded(err, [&] {
    if (!cmd.picture.empty()) vmrd::check_png_name(cmd.picture);
    set_threads(cmd.threads);
    Vmrn net = load_run_network(cmd.model, weights_named(cmd.weights), resolve_device(cmd.device));
    if (!cmd.scores.empty()) net->set_detection_scores(cmd.scores);
    PredictOptions options;
    options.relation_threshold = cmd.threshold;
    const PicturePredictions result =
        predict_pictures(*net, run_classes(cmd.model), {cmd.image}, options);
    if (!result.failures.empty())
      throw std::runtime_error(cmd.image.string() + ": " + result.failures.front().reason);
    const PredictedScene scene = predicted_scene(result.predictions.images.front(), cmd.threshold);
    std::optional<int> target;
    if (!cmd.target.empty()) target = target_index(scene, cmd.target);
    const std::vector<std::vector<int>> layers = vmrd::pick_layers(scene.annotation);
    const std::vector<int> sequence = vmrd::pick_sequence(scene.annotation, target);
    const std::string name = cmd.image.filename().string();
    if (cmd.json) {
      out << cli::dump_json(scene_json(name, scene, layers, sequence, target)) << "\n";
    } else {
      print_text(out, name, scene, cmd.threshold, layers, sequence, target);
    }
    if (!cmd.picture.empty()) {
      write_predicted_scene_picture(cmd.picture, cmd.image, scene, name);
      if (!cmd.json) out << "wrote " << cmd.picture.string() << "\n";
    }
    return kExitOk;
  });
}

CLI::App* add_pick_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<PickCommand>();
  CLI::App* sub = app.add_subcommand(
      "pick", "What to pick first in a picture: the objects, what rests on what, the pick order");
  sub->add_option("--model", cmd->model, "Run folder of vmrn train (its checkpoint.pt)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("image", cmd->image, "The picture (JPEG or PNG, any size)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--target", cmd->target,
                  "Also say what must be picked before this object: its number in the output, "
                  "or a class name (the most confident detection of it)");
  sub->add_flag("--json", cmd->json, "Print JSON instead of text");
  sub->add_option("--picture", cmd->picture,
                  "Draw the objects, the tree and the pick order into this .png file");
  sub->add_option("--threshold", cmd->threshold,
                  "Objects are the detections of at least this score (default 0.5)")
      ->check(cli::number_in(0, 1));
  sub->add_option("--weights", cmd->weights, "best (the default), trained or averaged")
      ->check(CLI::IsMember({"best", "trained", "averaged"}));
  sub->add_option("--scores", cmd->scores, scores_help())
      ->check(CLI::IsMember({"class", "objectness"}));
  sub->add_option("--threads", cmd->threads, "libtorch threads (default: all cores)")
      ->check(cli::whole_number_at_least(1));
  sub->add_option("--device", cmd->device, device_help());
  run = [cmd] { return run_pick(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrn::app

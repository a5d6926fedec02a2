// vmrd synth: a synthetic VMRD dataset from URDF object models (docs/synthetic-data.md).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <regex>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "stop_signals.hpp"
#include "vmrd/scene/synth.hpp"
#include "vmrd/staged_folder.hpp"

namespace vmrd::app {

int run_synth(const SynthCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    SynthOptions options;
    options.images = cmd.images;
    options.seed = cmd.seed;
    options.objects = cmd.objects;
    options.objects_mode = cmd.objects_mode == "replace" ? ObjectsMode::replace : ObjectsMode::add;
    options.scene.min_objects = cmd.min_objects;
    options.scene.max_objects = cmd.max_objects;
    const std::regex size_pattern("([0-9]{2,5})x([0-9]{2,5})");
    std::smatch m;
    if (!std::regex_match(cmd.size, m, size_pattern)) {
      err << "vmrd synth: --size must be WIDTHxHEIGHT, e.g. 640x480, not \"" << cmd.size << "\"\n";
      return kExitUsage;
    }
    options.width = std::stoi(m[1]);
    options.height = std::stoi(m[2]);
    options.threads = cmd.threads;
    options.urdf = cmd.urdf;
    options.force = cmd.force;
    Progress progress("rendering", 200);
    options.progress = progress.callback();
    // Ctrl-C and SIGTERM stop the run at the next image; the temporary folder is removed and the
    // program then ends as the signal would have ended it.
    StopSignals stop;
    options.cancelled = stop.callback();
    const auto start = std::chrono::steady_clock::now();
    SynthSummary s;
    try {
      s = synthesize_dataset(cmd.out, options);
    } catch (const Cancelled&) {
      err << "vmrd synth: interrupted: " << cmd.out.string() << " left as it was\n";
      return stop.end_as_signalled();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.1f s, %.1f images/s", seconds, s.images / seconds);
    out << "wrote " << plural(s.images, "image", "images") << " to " << cmd.out.string() << " ("
        << rate << "): " << plural(s.objects, "object", "objects") << " (" << s.difficult
        << " difficult), " << plural(s.relations, "relation", "relations") << ", "
        << plural(s.grasps, "grasp", "grasps") << (cmd.urdf ? ", and a URDF scene per image" : "")
        << "\n";
    if (!s.new_classes.empty()) {
      out << "classes.txt: the 31 VMRD classes and " << s.new_classes.size() << " more:";
      for (std::size_t k = 0; k < s.new_classes.size(); ++k) {
        out << (k == 0 ? " " : ", ") << '"' << s.new_classes[k] << '"';
      }
      out << "\n";
    }
    const std::size_t redrawn = s.redrawn + s.unsettled + s.fell_off;
    if (redrawn > 0) {
      out << plural(redrawn, "scene", "scenes") << " drawn again: " << s.unsettled
          << " did not settle, " << s.fell_off << " lost an object off the table, " << s.redrawn
          << " showed an object too little from every camera\n";
    }
    for (const std::string& note : s.notes) out << note << "\n";
    out.flush();
    if (stop.received() != 0) return stop.end_as_signalled();  // came after the last image
    return kExitOk;
  });
}

CLI::App* add_synth_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<SynthCommand>();
  CLI::App* sub = app.add_subcommand(
      "synth", "A synthetic VMRD dataset: table-top scenes of URDF object models, rendered");
  sub->add_option("OUT", cmd->out, "Output folder (new, or empty; see --force)")->required();
  sub->add_option("--images", cmd->images, "Number of images")
      ->required()
      ->check(cli::whole_number_in(1, 10000000));
  sub->add_option("--seed", cmd->seed, "Random seed: equal options give identical output")
      ->required()
      ->check(cli::seed_number());
  CLI::Option* objects =
      sub->add_option("--objects", cmd->objects,
                      "A folder of URDF object models, beside or instead of the builtin ones; a "
                      "model of a class VMRD does not have adds that class")
          ->check(CLI::ExistingDirectory);
  sub->add_option("--objects-mode", cmd->objects_mode,
                  "add: the models of --objects join the builtin ones of their class; replace: "
                  "they replace them (default add)")
      ->check(CLI::IsMember({"add", "replace"}))
      ->needs(objects);
  sub->add_option("--min-objects", cmd->min_objects, "Fewest objects per image (default 2)")
      ->check(cli::whole_number_in(1, 30));
  sub->add_option("--max-objects", cmd->max_objects, "Most objects per image (default 5)")
      ->check(cli::whole_number_in(1, 30));
  sub->add_option("--size", cmd->size, "Image size WIDTHxHEIGHT (default 640x480)");
  sub->add_option("--threads", cmd->threads, "Threads (default: one per core)")
      ->check(cli::whole_number_at_least(0));
  sub->add_flag("--urdf", cmd->urdf, "Also Scenes/<id>.urdf and Scenes/<id>.camera.json");
  sub->add_flag("--force", cmd->force, "Write into a non-empty OUT");
  run = [cmd] { return run_synth(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app

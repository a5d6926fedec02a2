// vmrd stats: counts of images, objects, classes and relations.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/pictures/plot.hpp"
#include "vmrd/pictures/png.hpp"
#include "vmrd/stats.hpp"
#include "vmrd/utf8.hpp"

namespace vmrd::app {

int run_stats(const StatsCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const Dataset ds = load_with_progress(cmd.root, cmd.split, cmd.threads);
    const DatasetStats s = compute_stats(ds);
    if (!cmd.plot.empty()) {
      // The folder's own name, also for "ds/" or ".".
      const std::string name = std::filesystem::weakly_canonical(cmd.root).filename().string();
      write_png(cmd.plot,
                plot_dataset_stats(s, name + (cmd.split.empty() ? "" : " (" + cmd.split + ")")));
    }
    if (cmd.json) {
      out << format_stats_json(ds, s, cmd.root.string(), cmd.split) << "\n";
      return kExitOk;
    }
    // Names from the data (the root, splits, classes) are written with \xFF escapes for bytes
    // that are not UTF-8, as in the JSON.
    out << "dataset    " << escape_invalid_utf8(cmd.root.string())
        << (cmd.split.empty() ? "" : " (split " + escape_invalid_utf8(cmd.split) + ")") << "\n";
    out << "images     " << s.images << "\n";
    out << "objects    " << s.objects << " (" << s.difficult << " difficult)\n";
    out << "relations  " << s.relations << " (distinct parent -> child pairs)\n";
    if (s.images_with_cycles > 0) {
      out << "cycles     " << plural(s.images_with_cycles, "image has", "images have")
          << " relations that form a cycle\n";
    }
    if (!ds.splits.empty()) {
      out << "splits    ";
      for (const auto& [name, ids] : ds.splits) {
        out << " " << escape_invalid_utf8(name) << " " << ids.size();
      }
      out << "\n";
    }
    out << "\nobjects per image\n";
    for (auto [objects, images] : s.objects_per_image) {
      out << "  " << std::setw(3) << objects << "  " << std::setw(6) << images << "  "
          << std::string(
                 std::min<std::size_t>(50, images * 50 / std::max<std::size_t>(1, s.images)), '#')
          << "\n";
    }
    out << "\npick layers per image (1 = everything can be picked at once)\n";
    for (auto [count, images] : s.pick_layers) {
      out << "  " << std::setw(3) << count << "  " << std::setw(6) << images << "\n";
    }
    out << "\nobjects per class\n";
    std::size_t empty = 0;
    for (const auto& [name, count] : s.objects_per_class) {
      if (count == 0) {
        ++empty;
        continue;
      }
      bool known = class_position(ds.classes, name) >= 0;
      out << "  " << std::left << std::setw(20) << escape_invalid_utf8(name) << std::right
          << std::setw(7) << count << (known ? "" : "  (not in the class list)") << "\n";
    }
    if (empty > 0) out << "  (" << plural(empty, "class has", "classes have") << " no objects)\n";
    return kExitOk;
  });
}

CLI::App* add_stats_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<StatsCommand>();
  CLI::App* sub = app.add_subcommand("stats", "Counts of images, objects, classes and relations");
  sub->add_option("ROOT", cmd->root, "Dataset folder")->required();
  sub->add_option("--split", cmd->split, "Only the images of this split (ImageSets/Main)");
  sub->add_flag("--json", cmd->json, "One JSON object on stdout");
  sub->add_option("--plot", cmd->plot,
                  "Also draw the category distribution and relation statistics into this PNG");
  sub->add_option("--threads", cmd->threads, "Threads for reading (default: one per core)")
      ->check(cli::whole_number_at_least(0));
  run = [cmd] { return run_stats(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app

// vmrd: the command-line front end. Parses options into the command structs of commands.hpp and
// runs them; everything else lives in the libraries.
#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace vmrd::app;
  CLI::App app{"vmrd: read, check, convert and evaluate VMRD datasets", "vmrd"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "vmrd 0.1.0");

  StatsCommand stats;
  CLI::App* stats_app =
      app.add_subcommand("stats", "Counts of images, objects, classes and relations");
  stats_app->add_option("ROOT", stats.root, "Dataset folder")->required();
  stats_app->add_option("--split", stats.split, "Only the images of this split (ImageSets/Main)");
  stats_app->add_flag("--json", stats.json, "One JSON object on stdout");
  stats_app->add_option("--threads", stats.threads, "Threads for reading (default: one per core)");

  OrderCommand order;
  int target = 0;
  CLI::App* order_app = app.add_subcommand("order", "The pick order of one image");
  order_app->add_option("ROOT", order.root, "Dataset folder")->required();
  order_app->add_option("ID", order.id, "Image id (Annotations/ID.xml)")->required();
  CLI::Option* target_opt =
      order_app->add_option("--target", target, "Only what must be picked to reach this <index>");
  order_app->add_flag("--json", order.json, "{\"layers\": [...], \"sequence\": [...]} on stdout");

  CopyCommand copy;
  CLI::App* copy_app =
      app.add_subcommand("copy", "Copy a dataset, every annotation rewritten by the library");
  copy_app->add_option("ROOT", copy.root, "Dataset folder")->required();
  copy_app->add_option("-o,--output", copy.out, "Output folder")->required();
  copy_app->add_option("--split", copy.split, "Only the images of this split");
  copy_app->add_flag("--force", copy.force, "Write into an existing non-empty folder");
  copy_app->add_option("--threads", copy.threads, "Threads for reading (default: one per core)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string where =
        app.get_subcommands().empty() ? "" : " " + app.get_subcommands()[0]->get_name();
    std::cerr << "vmrd" << where << ": " << e.what() << "\nRun 'vmrd" << where
              << " --help' for usage.\n";
    return kExitUsage;
  }

  if (stats_app->parsed()) return run_stats(stats, std::cout, std::cerr);
  if (order_app->parsed()) {
    if (target_opt->count() > 0) order.target = target;
    return run_order(order, std::cout, std::cerr);
  }
  if (copy_app->parsed()) return run_copy(copy, std::cout, std::cerr);
  return kExitUsage;
}

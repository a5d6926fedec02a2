// vmrd split: two split lists, deterministic for a seed.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <set>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/validators/split.hpp"

namespace vmrd::app {

int run_split(const SplitCommand& cmd, std::ostream& out, std::ostream& err) {
  const auto comma = cmd.names.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == cmd.names.size() ||
      cmd.names.find(',', comma + 1) != std::string::npos) {
    err << "vmrd split: --names takes two names, like trainval,test\n"
           "Run 'vmrd split --help' for usage.\n";
    return kExitUsage;
  }
  const std::string train_name = cmd.names.substr(0, comma),
                    test_name = cmd.names.substr(comma + 1);
  if (train_name == test_name) {
    err << "vmrd split: --names needs two different names\nRun 'vmrd split --help' for usage.\n";
    return kExitUsage;
  }
  return guarded(err, [&] {
    const Dataset ds = load_with_progress(cmd.root, "", 0);
    validators::SplitOptions options;
    options.test_ratio = cmd.test_ratio;
    options.seed = cmd.seed;
    options.stratify = cmd.stratify == "none"      ? validators::Stratify::none
                       : cmd.stratify == "classes" ? validators::Stratify::classes
                                                   : validators::Stratify::objects;
    options.group = cmd.group;
    const std::filesystem::path train_file = image_set_path(cmd.root, train_name);
    const std::filesystem::path test_file = image_set_path(cmd.root, test_name);
    for (const auto& f : {train_file, test_file}) {
      std::error_code ec;
      if (std::filesystem::exists(f, ec) && !cmd.force) {
        err << f.string() << ": exists (use --force to replace the split files)\n";
        return kExitUsage;
      }
    }
    const validators::SplitResult r = validators::make_split(ds, options);

    const auto train = validators::describe_split(ds, r.train);
    const auto test = validators::describe_split(ds, r.test);
    const double n = static_cast<double>(ds.ids.size());
    char line[160];
    std::snprintf(line, sizeof line, "%-10s %6zu images (%.1f%%)\n%-10s %6zu images (%.1f%%)\n",
                  train_name.c_str(), r.train.size(), 100.0 * double(r.train.size()) / n,
                  test_name.c_str(), r.test.size(), 100.0 * double(r.test.size()) / n);
    out << line << "\nobjects per image  " << std::setw(10) << train_name << std::setw(10)
        << test_name << "\n";
    std::set<std::size_t> counts;
    for (auto [k, v] : train.objects_per_image) counts.insert(k);
    for (auto [k, v] : test.objects_per_image) counts.insert(k);
    auto share = [](const std::map<std::size_t, std::size_t>& m, std::size_t k, std::size_t total) {
      auto it = m.find(k);
      const std::size_t c = it == m.end() ? 0 : it->second;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%5.1f%%", total ? 100.0 * double(c) / double(total) : 0.0);
      return std::string(buf);
    };
    for (std::size_t k : counts) {
      out << "  " << std::setw(3) << k << "              " << std::setw(10)
          << share(train.objects_per_image, k, r.train.size()) << std::setw(10)
          << share(test.objects_per_image, k, r.test.size()) << "\n";
    }
    std::size_t both = 0, eligible = 0;
    std::map<std::string, std::size_t> all;
    for (auto& [c, v] : train.images_per_class) all[c] += v;
    for (auto& [c, v] : test.images_per_class) all[c] += v;
    std::string missing;
    for (auto& [c, v] : all) {
      if (v < 2) continue;
      ++eligible;
      if (train.images_per_class.count(c) && test.images_per_class.count(c)) {
        ++both;
      } else {
        missing += (missing.empty() ? "" : ", ") + c;
      }
    }
    out << "\nclasses in both splits: " << both << " of " << eligible
        << " (classes in at least 2 images)" << (missing.empty() ? "" : "; not in both: " + missing)
        << "\n";
    std::filesystem::create_directories(train_file.parent_path());
    write_image_set(train_file, r.train);
    write_image_set(test_file, r.test);
    out << "wrote " << train_file.string() << " and " << test_file.string() << "\n";
    return kExitOk;
  });
}

CLI::App* add_split_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<SplitCommand>();
  CLI::App* sub = app.add_subcommand("split", "Write two split lists, deterministic for a seed");
  sub->add_option("ROOT", cmd->root, "Dataset folder")->required();
  sub->add_option("--test-ratio", cmd->test_ratio, "Share of images in the second split")
      ->required()
      ->check(cli::number_in(0, 1));
  sub->add_option("--seed", cmd->seed, "Random seed")->required();
  sub->add_option("--stratify", cmd->stratify, "objects (default), classes or none")
      ->check(CLI::IsMember({"objects", "classes", "none"}));
  sub->add_option("--group", cmd->group,
                  "Regex; ids sharing its first capture group stay in one split");
  sub->add_option("--names", cmd->names, "The two split names (default trainval,test)");
  sub->add_flag("--force", cmd->force, "Replace existing split files");
  run = [cmd] { return run_split(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app

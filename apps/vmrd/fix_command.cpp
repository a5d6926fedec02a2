// vmrd fix: the repairs with one right answer, listed with file and object.
#include <iostream>

#include "commands.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/validators/fix.hpp"

namespace vmrd::app {

int run_fix(const FixCommand& cmd, std::ostream& out, std::ostream& err) {
  if (cmd.in_place == !cmd.out.empty()) {
    err << "vmrd fix: give exactly one of -o OUT and --in-place\nRun 'vmrd fix --help' for "
           "usage.\n";
    return kExitUsage;
  }
  return guarded(err, [&] {
    validators::FixOptions options;
    options.out = cmd.out;
    options.in_place = cmd.in_place;
    options.dry_run = cmd.dry_run;
    options.force = cmd.force;
    if (!cmd.classes.empty()) options.classes = read_class_file(cmd.classes);
    const validators::FixReport report = validators::fix_dataset(cmd.root, options);
    for (const validators::Repair& r : report.repairs) {
      out << r.file << ": ";
      if (r.object) out << "object " << *r.object << ": ";
      out << "[" << r.code << "] " << (cmd.dry_run ? "would be: " : "") << r.message << "\n";
    }
    for (const auto& [file, problem] : report.not_fixed) {
      out << file << ": not fixed, it does not parse (" << problem << ")\n";
    }
    out << plural(report.repairs.size(), "repair", "repairs") << " in "
        << plural(report.files_changed, "file", "files") << " of "
        << plural(report.annotations, "annotation", "annotations");
    if (cmd.dry_run) {
      out << " (dry run: nothing written)";
    } else if (cmd.in_place) {
      out << ", rewritten in place";
    } else {
      out << "; fixed copy in " << cmd.out.string();
    }
    out << "\n";
    if (!report.not_fixed.empty()) {
      out << plural(report.not_fixed.size(), "file needs", "files need")
          << " a person: run vmrd validate\n";
    }
    return kExitOk;
  });
}

CLI::App* add_fix_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<FixCommand>();
  CLI::App* sub =
      app.add_subcommand("fix", "Repair what has one right answer (docs/validation.md)");
  sub->add_option("ROOT", cmd->root, "Dataset folder")->required();
  sub->add_option("-o,--output", cmd->out, "Write a fixed copy of the dataset here");
  sub->add_flag("--in-place", cmd->in_place, "Rewrite the dataset's own annotation files");
  sub->add_flag("--dry-run", cmd->dry_run, "Write nothing; say what would change");
  sub->add_flag("--force", cmd->force, "Write into an existing non-empty output folder");
  sub->add_option("--classes", cmd->classes, "Class list, one name per line")
      ->check(CLI::ExistingFile);
  run = [cmd] { return run_fix(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app

// vmrd validate: every check of docs/validation.md, compiler-style or as JSON.
#include <iomanip>
#include <iostream>
#include <map>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/validators/validate.hpp"

namespace vmrd::app {

int run_validate(const ValidateCommand& cmd, std::ostream& out, std::ostream& err) {
  if (cmd.fail_on != "error" && cmd.fail_on != "warning") {
    err << "vmrd validate: --fail-on must be 'error' or 'warning', not '" << cmd.fail_on
        << "'\nRun 'vmrd validate --help' for usage.\n";
    return kExitUsage;
  }
  return guarded(err, [&] {
    validators::ValidateOptions options;
    options.split = cmd.split;
    options.threads = cmd.threads;
    options.check_images = !cmd.no_images;
    options.max_per_code = cmd.max_per_code;
    if (!cmd.classes.empty()) options.classes = read_class_file(cmd.classes);
    Progress progress("validating");
    options.progress = progress.callback();
    const validators::ValidationReport report = validators::validate_dataset(cmd.root, options);

    // Every finding counts, those not shown included.
    const std::map<std::string, std::size_t> by_code = report.by_code();
    const std::size_t errors = report.errors(), warnings = report.warnings();
    const bool fail = cmd.fail_on == "warning" ? errors + warnings > 0 : errors > 0;

    if (cmd.json) {
      out << validators::format_report_json(report) << "\n";
      return fail ? kExitFindings : kExitOk;
    }
    // Each "... and N more" right after the last finding shown of its code and file.
    auto next = report.suppressed.begin();
    for (std::size_t k = 0; k < report.findings.size(); ++k) {
      out << validators::format_finding(report.findings[k]) << "\n";
      for (; next != report.suppressed.end() && next->after == k; ++next) {
        out << validators::format_suppressed(*next) << "\n";
      }
    }
    if (errors + warnings == 0) {
      out << plural(report.annotations, "annotation", "annotations") << " checked: no findings\n";
      return kExitOk;
    }
    out << "\n"
        << plural(report.annotations, "annotation", "annotations")
        << " checked: " << plural(errors, "error", "errors") << ", "
        << plural(warnings, "warning", "warnings") << "\n";
    for (const auto& [code, count] : by_code) {
      out << "  " << std::left << std::setw(8)
          << validators::to_string(validators::check_info(code).severity) << std::setw(26) << code
          << std::right << std::setw(7) << count << "\n";
    }
    if (!report.suppressed.empty()) {
      const std::size_t shown = report.findings.size();
      out << plural(errors + warnings - shown, "finding", "findings") << " not shown (at most "
          << cmd.max_per_code << " of one code in one file; --max-per-code 0 shows every one)\n";
    }
    return fail ? kExitFindings : kExitOk;
  });
}

CLI::App* add_validate_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<ValidateCommand>();
  CLI::App* sub = app.add_subcommand(
      "validate", "Check annotations, images, grasps and splits; report every finding");
  sub->add_option("ROOT", cmd->root, "Dataset folder")->required();
  sub->add_flag("--json", cmd->json,
                "{\"findings\": [...], \"suppressed\": [...], \"summary\": {...}} on stdout");
  sub->add_option("--fail-on", cmd->fail_on, "Exit 1 when a finding reaches this severity")
      ->check(CLI::IsMember({"error", "warning"}));
  sub->add_option("--split", cmd->split, "Only the annotations of this split");
  sub->add_option("--classes", cmd->classes, "Class list, one name per line")
      ->check(CLI::ExistingFile);
  sub->add_flag("--no-images", cmd->no_images, "Skip the image checks (missing, unreadable, size)");
  sub->add_option("--threads", cmd->threads, "Threads (default: one per core)")
      ->check(cli::whole_number_at_least(0));
  sub->add_option("--max-per-code", cmd->max_per_code,
                  "Findings shown of one code in one file before '... and N more' (default 20; 0: "
                  "every one)")
      ->check(cli::whole_number_at_least(0));
  run = [cmd] { return run_validate(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app

#include "program.hpp"

#include <iostream>
#include <utility>
#include <vector>

#include "suggest.hpp"

namespace vmrd::cli {

int run_program(CLI::App& app, std::initializer_list<AddCommand> commands, int argc, char** argv) {
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, Runner>> declared;
  for (AddCommand add : commands) {
    Runner run;
    CLI::App* sub = add(app, run);
    declared.emplace_back(sub, std::move(run));
  }
  if (auto message = unknown_subcommand_message(app, argc, argv)) {
    std::cerr << *message;
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << usage_error_message(app, e);
    return kExitUsage;
  }
  for (auto& [sub, run] : declared) {
    if (sub->parsed()) return run();
  }
  return kExitUsage;
}

}  // namespace vmrd::cli

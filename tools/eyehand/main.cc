// eyehand: the command-line program. Thin: every subcommand is one cmd_*.cc file
// that uses the libraries' public headers only.
#include "tools/eyehand/command.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <iostream>

namespace eyehand::cli {

std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}

std::string default_rig_path() {
  if (const char* env = std::getenv("EYEHAND_RIG")) return env;
  return std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml";
}

}  // namespace eyehand::cli

int main(int argc, char** argv) {
  using eyehand::cli::command_registry;
  CLI::App app{"eyehand: simulator and learning platform for hand-eye coordination"};
  app.set_version_flag("--version", EYEHAND_VERSION);
  app.require_subcommand(1);

  auto& commands = command_registry();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
  for (const auto& command : commands) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    runners.emplace_back(sub, command.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
  } catch (const std::exception& e) {
    std::cerr << "eyehand: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}

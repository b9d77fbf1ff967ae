// eyehand: the command-line program. Thin: every subcommand is one cmd_*.cc file
// that uses the libraries' public headers only.
#include "tools/eyehand/command.h"

#include "model/input_file.h"
#include "rig/edit_distance.h"
#include "tools/eyehand/stop_on_signal.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <string>
#include <vector>

namespace eyehand::cli {

std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}

// An installed program finds its assets beside itself (bin/../share/eyehand/assets),
// so an installed tree or an unpacked .deb works wherever it is; a program in the build
// tree uses the source tree's assets it was configured with.
std::string assets_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "eyehand" / "assets";
    if (std::filesystem::is_directory(installed, ec)) return installed.lexically_normal().string();
  }
  return EYEHAND_ASSETS_DIR;
}

std::string unknown_command_message(const std::string& word) {
  std::string nearest, all;
  std::size_t best = std::string::npos;
  for (const auto& c : command_registry()) {
    all += (all.empty() ? "" : ", ") + c.name;
    const std::size_t d = rig::edit_distance(word, c.name);
    if (d < best) best = d, nearest = c.name;
  }
  std::string msg = "unknown command '" + word + "'";
  if (best <= std::max<std::size_t>(2, word.size() / 3)) msg += " (did you mean '" + nearest + "'?)";
  return msg + "; the commands are: " + all;
}

namespace {

// The subcommand the leading words of the command line name ("pointing collect").
CLI::App* named_subcommand(CLI::App& app, int argc, char** argv, int& next) {
  CLI::App* current = &app;
  next = 1;
  while (next < argc && argv[next][0] != '-') {
    const std::string word = argv[next];
    const auto found = current->get_subcommands([&](CLI::App* a) { return a->get_name() == word; });
    if (found.empty()) break;
    current = found.front();
    ++next;
  }
  return current;
}

}  // namespace

// CLI11 reports a misspelt option as an unexpected argument and names nothing it might
// have meant; this finds the nearest option of the command, or returns "".
std::string unknown_option_message(CLI::App& app, int argc, char** argv) {
  int next = 1;
  CLI::App* command = named_subcommand(app, argc, argv, next);
  if (command == &app) return "";
  for (int i = next; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) continue;
    const std::string name = arg.substr(0, arg.find('='));
    if (command->get_option_no_throw(name) || app.get_option_no_throw(name)) continue;
    std::string nearest;
    std::size_t best = std::string::npos;
    for (const CLI::Option* option : command->get_options()) {
      for (const std::string& long_name : option->get_lnames()) {
        const std::size_t d = rig::edit_distance(name.substr(2), long_name);
        if (d < best) best = d, nearest = "--" + long_name;
      }
    }
    std::string msg = "unknown option '" + model::quote_for_message(name) + "' for '" + command->get_name() + "'";
    if (best <= std::max<std::size_t>(2, name.size() / 3)) msg += " (did you mean '" + nearest + "'?)";
    return msg + "; `eyehand " + command->get_name() + " --help` lists its options";
  }
  return "";
}

std::string default_rig_path() {
  if (const char* env = std::getenv("EYEHAND_RIG")) return env;
  return assets_dir() + "/rigs/sim.yaml";
}

}  // namespace eyehand::cli

namespace eyehand::cli {

int run_command_line(int argc, char** argv) {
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

  // CLI11 reports a mistyped command as a missing one; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    const bool known = std::any_of(commands.begin(), commands.end(), [&](const auto& c) { return c.name == word; });
    if (!known) {
      std::cerr << "eyehand: error: " << unknown_command_message(word) << "\n";
      return 2;
    }
  }
  if (const std::string msg = eyehand::cli::unknown_option_message(app, argc, argv); !msg.empty()) {
    std::cerr << "eyehand: error: " << msg << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& [sub, run] : runners) {
      if (!sub->parsed()) continue;
      const int code = run();
      if (eyehand::cli::StopOnSignal::signal_received()) eyehand::cli::exit_after_signal(eyehand::cli::exit_code_after_signals(code));
      return code;
    }
  } catch (const std::exception& e) {
    std::cerr << "eyehand: error: " << e.what() << std::endl;
    if (eyehand::cli::StopOnSignal::signal_received()) eyehand::cli::exit_after_signal(eyehand::cli::exit_code_after_signals(1));
    return 1;
  }
  return 1;
}

int run_command_line(const std::vector<std::string>& args) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  return run_command_line(static_cast<int>(copy.size()), argv.data());
}

}  // namespace eyehand::cli

int main(int argc, char** argv) { return eyehand::cli::run_command_line(argc, argv); }

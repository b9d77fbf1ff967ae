// The eyehand program's subcommands register themselves here, one file each
// (cmd_<name>.cc), so adding a command never touches main.cc.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace eyehand::cli {

// A subcommand: `setup` adds its options to the CLI11 subcommand and returns the
// function that runs it (exit code). Options live in the closure's captures.
struct Command {
  std::string name;
  std::string description;
  std::function<std::function<int()>(CLI::App&)> setup;
};

std::vector<Command>& command_registry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command) { command_registry().push_back(std::move(command)); }
};

// "unknown command 'infos' (did you mean 'info'?); the commands are: ...".
std::string unknown_command_message(const std::string& word);
// "unknown option '--rgi' for 'dump' (did you mean '--rig'?); ...", for the first option
// of the command line that its command does not have; "" when every option is known.
std::string unknown_option_message(CLI::App& app, int argc, char** argv);

// The --force flag of every command that writes a folder (rig/output_folder.h).
inline void add_force_flag(CLI::App& app, bool& force) {
  app.add_flag("--force", force, "empty a non-empty output folder first (without it, a non-empty folder is refused)");
}

// Parses `argv` (argv[0] the program) and runs the subcommand it names, as the program's
// main does: the exit code, CLI11's for a parse error, 1 (after "eyehand: error: ...")
// when the command throws. A sweep worker runs its points through this, one after another.
int run_command_line(int argc, char** argv);
int run_command_line(const std::vector<std::string>& argv);

// Default rig description, shipped in assets/.
std::string default_rig_path();

}  // namespace eyehand::cli

#define EYEHAND_CONCAT_INNER(a, b) a##b
#define EYEHAND_CONCAT(a, b) EYEHAND_CONCAT_INNER(a, b)
// __COUNTER__, not __LINE__: two command files of the program can share a unity translation
// unit, and two registrations on the same line of different files then had the same name.
#define EYEHAND_REGISTER_COMMAND(...) \
  static ::eyehand::cli::CommandRegistrar EYEHAND_CONCAT(eyehand_command_, __COUNTER__){::eyehand::cli::Command{__VA_ARGS__}}

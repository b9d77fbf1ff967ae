// eyehand backends: the rig backends this program has built in and every plugin on
// the search path (--rig's plugin_path, then EYEHAND_PLUGIN_PATH), with its status.
// Listing opens every libeyehand_*_plugin.so found; a rig opens only those it names.
#include "tools/eyehand/command.h"

#include "rig/backend_registry.h"
#include "rig/load.h"
#include "rig/plugin_api.h"
#include "rig/plugin_loader.h"

#include <filesystem>
#include <iostream>
#include <sstream>

namespace {

int run_backends(const std::string& rig_arg, const std::vector<std::string>& extra_dirs) {
  using namespace eyehand::rig;
  std::vector<std::filesystem::path> configured(extra_dirs.begin(), extra_dirs.end());
  if (!rig_arg.empty()) {
    const RigConfig cfg = rig_config_for(rig_arg);
    configured.insert(configured.end(), cfg.plugin_path.begin(), cfg.plugin_path.end());
  }
  const auto search_path = plugin_search_path(configured);
  const BackendRegistry registry(search_path);

  std::cout << "built-in backends:\n";
  for (const auto& e : registry.entries()) {
    if (e.origin == "built-in") std::cout << "  " << e.name << "  " << e.description << "\n";
  }
  std::cout << "plugin search path (--plugin-path and the rig's plugin_path, then EYEHAND_PLUGIN_PATH, then the\n"
               "lib folder beside this program):\n";
  if (search_path.empty()) std::cout << "  (empty)\n";
  for (const auto& dir : search_path) {
    std::error_code ec;
    std::cout << "  " << dir.string() << (std::filesystem::is_directory(dir, ec) ? "" : "  (not a folder)") << "\n";
  }
  std::cout << "build fingerprint (a plugin loads only when built the same way):\n";
  std::istringstream fingerprint(describe_fingerprint(program_build_fingerprint()));
  for (std::string line; std::getline(fingerprint, line);) std::cout << "  " << line << "\n";
  std::cout << "plugins (rig plugin ABI version " << kRigPluginAbiVersion
            << "; a rig opens only libeyehand_<backend>_plugin.so of the backends it names):\n";
  if (registry.plugin_reports().empty()) std::cout << "  none found (files named libeyehand_*_plugin.so)\n";
  for (const auto& r : registry.plugin_reports()) {
    if (r.loaded) {
      std::cout << "  " << r.name << "  ok  " << r.file.string() << "\n      " << r.description << "\n";
    } else {
      std::cout << "  " << r.file.filename().string() << "  NOT LOADED\n      " << r.error << "\n";
    }
  }
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "backends", "List the built-in rig backends and the plugins found on the search path",
    [](CLI::App& app) -> std::function<int()> {
      auto rig = std::make_shared<std::string>();
      auto dirs = std::make_shared<std::vector<std::string>>();
      app.add_option("--rig", *rig, "Also search this rig description's plugin_path");
      app.add_option("--plugin-path", *dirs, "Extra folders to search (before EYEHAND_PLUGIN_PATH)");
      return [rig, dirs] { return run_backends(*rig, *dirs); };
    });

// eyehand contract --rig FILE: runs the contract checks a rig backend must pass
// (rig/contract/contract.h) against the rig, as a vendor checks a driver. Prints one line
// per check and a summary; exits 1 when a check failed.
#include "tools/eyehand/command.h"

#include "rig/contract/contract.h"
#include "rig/load.h"

#include <iostream>
#include <memory>

namespace {

using namespace eyehand::rig;

int run_contract_command(const std::string& rig_arg, const contract::ContractOptions& options) {
  const contract::ContractReport report = contract::run_contract(rig_config_for(rig_arg), options);
  std::cout << "contract of rig " << rig_arg << "\n" << report.text();
  return report.passed() ? 0 : 1;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "contract", "Check a rig's backends against the rig contract (limits, reads, stamps, commands, lifecycle, camera)",
    [](CLI::App& app) -> std::function<int()> {
      auto rig = std::make_shared<std::string>();
      auto options = std::make_shared<contract::ContractOptions>();
      auto no_camera = std::make_shared<bool>(false);
      auto no_target = std::make_shared<bool>(false);
      app.add_option("--rig", *rig, "Rig description (YAML)")->required();
      app.add_option("--latency", options->latency_s, "how old a sample may be when read, s (its stamp says when it was measured)")
          ->check(CLI::Range(0.0, 60.0));
      app.add_option("--drop-rate", options->drop_rate, "fraction of reads that may bring no new sample")->check(CLI::Range(0.0, 1.0));
      app.add_option("--clock-offset", options->clock_offset_s, "how far a stamp may lie from the rig's clock besides the latency, s")
          ->check(CLI::Range(0.0, 3600.0));
      app.add_option("--group", options->moving_group, "the joint group the motion checks command (default: the first)");
      app.add_option("--ticks", options->ticks, "ticks each check runs")->check(CLI::Range(5, 10000));
      app.add_flag("--no-camera", *no_camera, "the rig has no stereo camera: skip the camera checks");
      app.add_flag("--no-target", *no_target, "skip the target check (only simulators place a target)");
      return [rig, options, no_camera, no_target] {
        options->camera = !*no_camera;
        options->target = !*no_target;
        return run_contract_command(*rig, *options);
      };
    });

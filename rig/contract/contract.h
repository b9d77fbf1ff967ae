// The contract a rig backend must keep, as checks a vendor runs against their own rig file
// (`eyehand contract --rig FILE`, or run_contract() from eyehand::contract). Each check
// opens the rig afresh, drives it through the public rig interface only, and says what it
// saw: a failure carries the status text the rig returned. The checks take the rig as it
// declares itself (its groups, its camera, its clock) and the device's legitimate
// behaviour as declared in ContractOptions (latency, dropped reads, a clock of its own).
#pragma once

#include "rig/rig_config.h"

#include <string>
#include <vector>

namespace eyehand::rig::contract {

struct ContractOptions {
  // How old a sample may be when read (s): its stamp may lie this far before the tick
  // it is read at, and a commanded motion may show that much later in its stamps.
  double latency_s = 0.0;
  // The fraction of reads (joint groups and camera) that may bring no new sample
  // (kNoData, or kStale: the previous sample again), in [0, 1].
  double drop_rate = 0.0;
  // How far a stamp on the rig's clock may lie from the tick it is read at besides the
  // latency, either way (s): a device that stamps on the host with an offset of its own.
  double clock_offset_s = 0.0;
  bool camera = true;  // false: the rig has no stereo camera, its checks are skipped
  bool target = true;  // false: the target check is skipped (only simulators place one)
  std::string moving_group;  // the group the motion checks command; "" for the first
  int ticks = 20;            // ticks each check runs
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

enum class Outcome { kPass, kFail, kSkip };
const char* outcome_name(Outcome outcome);

struct CheckResult {
  std::string name;    // "spec", "read", "stamps", "follows", ...
  Outcome outcome = Outcome::kPass;
  std::string detail;  // what was seen; for a failure, the rig's status text
};

struct ContractReport {
  std::vector<CheckResult> checks;
  bool passed() const;  // no check failed
  const CheckResult* find(const std::string& name) const;
  // One line per check ("FAIL  read: ..."), then a summary line.
  std::string text() const;
};

// The names of the checks, in the order they run.
std::vector<std::string> check_names();

// Runs every check against rigs made from `config`. Never throws for what a backend does
// (that is a failed check); throws std::invalid_argument from options.validate().
ContractReport run_contract(const RigConfig& config, const ContractOptions& options);

}  // namespace eyehand::rig::contract

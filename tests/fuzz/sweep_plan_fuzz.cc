// libFuzzer target: a sweep plan (tools/sweep/plan.h) through the plan reader, which checks
// every setting against its experiment before anything runs.
//
// Paths in the plan (rigs, path settings) resolve against a fixed folder holding one rig file,
// rig.yaml, so that both an existing and a missing path are reachable. Contract checked: every
// failure is a PlanError whose message starts with the label; a plan that parses names a known
// experiment, has at least one seed and no seed twice, and at least one rig and list entry.
// Anything else - a crash, a sanitizer report, another exception, running out of memory on a
// short plan - is a finding.
#include "tools/sweep/plan.h"
#include "tests/fuzz/finding.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

namespace {

using eyehand::fuzz::finding;

namespace fs = std::filesystem;
using namespace eyehand::sweep;

constexpr const char* kLabel = "fuzz-input.yaml";

struct PlanFolder {
  fs::path root;
  PlanFolder() {
    std::string tmpl = (fs::temp_directory_path() / "eyehand_fuzz_sweep_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) finding("cannot create the plan folder");
    root = tmpl;
    std::ofstream(root / "rig.yaml") << "components: {arm: {backend: mock}}\n";
  }
  ~PlanFolder() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

void check(const Plan& plan) {
  if (!plan.experiment || !find_experiment(plan.experiment->name)) finding("a plan without a known experiment");
  if (plan.seeds.empty()) finding("a plan without seeds");
  if (std::set<std::uint64_t>(plan.seeds.begin(), plan.seeds.end()).size() != plan.seeds.size()) finding("a seed twice");
  if (plan.rigs.empty() || plan.list.empty()) finding("a plan without rigs or list entries");
  if (plan.slurm.cpus < 1 || plan.slurm.points_per_task < 1) finding("slurm cpus or points_per_task below 1");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const PlanFolder folder;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check(parse_plan(text, kLabel, folder.root, (folder.root / "rig.yaml").string()));
  } catch (const PlanError& e) {
    if (std::string_view(e.what()).substr(0, std::string_view(kLabel).size() + 1) != std::string(kLabel) + ":")
      finding("error message does not start with the label:", e.what());
  } catch (const std::exception& e) {
    finding("undocumented exception:", e.what());
  }
  return 0;
}

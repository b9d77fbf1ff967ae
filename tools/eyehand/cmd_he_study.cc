// eyehand he-study: when does histogram equalisation help stage 1? Offline over the
// stage-1 samples of folders written by `eyehand reproduce` (tools/protocols/he_study.h).
#include "rig/output_folder.h"
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"
#include "tools/protocols/he_study.h"
#include "model/core/units.h"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace eyehand::cli {
namespace {

struct HeStudyOptions {
  std::vector<std::string> samples;
  std::string out;
  bool quick = false;
  std::optional<std::uint64_t> seed;
  bool force = false;
};

int run_he_study_command(const HeStudyOptions& o) {
  protocols::HeStudyConfig config = o.quick ? protocols::HeStudyConfig::quick() : protocols::HeStudyConfig::full();
  if (o.seed) {
    config.seed = *o.seed;
    config.network.seed = *o.seed + 3;
    config.sweep_options.seed = *o.seed + 4;
  }
  config.validate();
  // Read every folder before the output folder is touched: bad input fails first.
  std::vector<protocols::StudySamples> folders;
  for (const std::string& dir : o.samples) folders.push_back(protocols::load_study_samples(dir));
  std::vector<std::filesystem::path> inputs(o.samples.begin(), o.samples.end());
  const rig::OutputFolder out_folder = rig::prepare_output_folder(o.out, o.force, "--out", inputs);
  const protocols::HeStudyResult result = protocols::run_he_study(folders, config);
  protocols::write_he_study_outputs(result, config, o.out);
  for (const protocols::HeStudyCondition& c : result.conditions)
    std::printf("%-12s %-34s HE - uniform (deg): joint 0 %+.2f [%+.2f, %+.2f], joint 1 %+.2f [%+.2f, %+.2f]\n",
                c.factor.c_str(), (c.samples + ": " + c.level).c_str(), c.difference.observed[0] * kDegPerRad,
                c.difference.lo[0] * kDegPerRad, c.difference.hi[0] * kDegPerRad, c.difference.observed[1] * kDegPerRad,
                c.difference.lo[1] * kDegPerRad, c.difference.hi[1] * kDegPerRad);
  std::printf("report: %s\n", (std::filesystem::path(o.out) / "report.md").string().c_str());
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND("he-study",
                         "stage 1, histogram equalisation against uniform neurons under skew, neuron count, noise and rig",
                         [](CLI::App& app) -> std::function<int()> {
                           auto o = std::make_shared<HeStudyOptions>();
                           app.add_option("--samples", o->samples,
                                          "folder written by eyehand reproduce (its stage1/*_raw.csv); repeat for more "
                                          "rigs, the first one carries the skew, neuron and noise factors")
                               ->required();
                           app.add_option("--out", o->out, "folder for report.md, metrics.json and figures")->required();
                           app.add_flag("--quick", o->quick, "the experiment's quick sweep grid and fewer levels");
                           app.add_option("--seed", o->seed, "seeds the resampling, the sweeps' folds and the bootstrap")
                               ->check(seed_value());
                           add_force_flag(app, o->force);
                           return [o] { return run_he_study_command(*o); };
                         });

}  // namespace eyehand::cli

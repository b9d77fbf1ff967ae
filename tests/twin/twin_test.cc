// The digital twin end to end: a child `eyehand twin` serves the simulated rig through
// the emulated PTU and Dynamixel chain and the camera stream; `eyehand train` and
// `eyehand reach` run through its rig file, unchanged, and what they learn is compared
// with the same sizes run directly on the simulated rig, both evaluated on the simulator.
#include "tests/temp_dir.h"
#include "tests/tools/program.h"
#include "tests/twin/twin_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace eyehand::testing {
namespace {
namespace fs = std::filesystem;

const std::string kSimRig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml";
// The sweep needs 600 samples a stage (3 folds of 2 blocks of 100).
const std::string kSizes = " --quick --seed 3 --stage1-samples 700 --stage2-origins 7 --stage2-samples 100";

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// train, then reach on `rig`; evaluate on the simulator.
void train_reach_evaluate(const std::string& rig, const fs::path& dir) {
  const Result train = run("train --rig " + quoted(rig) + kSizes + " --out " + quoted((dir / "networks").string()));
  ASSERT_EQ(train.exit_code, 0) << train.output;
  const Result reach = run("reach --rig " + quoted(rig) + " --quick --seed 3 --tests 10 --target remembered_hand --networks " +
                           quoted((dir / "networks").string()) + " --out " + quoted((dir / "reach").string()));
  ASSERT_EQ(reach.exit_code, 0) << reach.output;
  const Result eval = run("evaluate --rig " + quoted(kSimRig) + " --quick --seed 3 --networks " +
                          quoted((dir / "networks").string()) + " --out " + quoted((dir / "evaluation").string()));
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
}

TEST(Twin, TrainsAndReachesThroughTheDeviceProtocolsAsOnTheSimulator) {
  TempDir tmp("twin");
  {
    TwinProcess twin(tmp.path() / "twin", tmp.path() / "twin.log");
    train_reach_evaluate(twin.rig_file().string(), tmp.path() / "through");
    EXPECT_EQ(twin.stop(), 0) << twin.log_text();
    std::printf("%s", twin.log_text().c_str());
  }
  for (const char* gone : {"ptu", "dynamixel", "stereo.sock", "stereo.stamps"}) {
    EXPECT_FALSE(fs::exists(fs::symlink_status(tmp.path() / "twin" / gone))) << gone << " is left behind";
  }
  train_reach_evaluate(kSimRig, tmp.path() / "direct");

  const auto through = read_json(tmp.path() / "through" / "evaluation" / "evaluation.json");
  const auto direct = read_json(tmp.path() / "direct" / "evaluation" / "evaluation.json");
  for (const char* stage : {"stage1", "stage2"}) {
    for (int j = 0; j < 2; ++j) {
      const double t = through[stage]["he"]["rmse_deg"][j], d = direct[stage]["he"]["rmse_deg"][j];
      std::printf("%s joint %d RMSE: through the twin %.3f deg, directly %.3f deg\n", stage, j, t, d);
      EXPECT_LE(t, 1.5 * d) << stage << " joint " << j;
    }
  }
  const double t = read_json(tmp.path() / "through" / "reach" / "reach.json")["reach"]["success_rate"];
  const double d = read_json(tmp.path() / "direct" / "reach" / "reach.json")["reach"]["success_rate"];
  std::printf("reaching success: through the twin %.0f %%, directly %.0f %%\n", 100 * t, 100 * d);
  EXPECT_GE(t, d - 0.2);
}

}  // namespace
}  // namespace eyehand::testing

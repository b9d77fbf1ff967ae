// Sweeps refused before they run: a plan of more points than memory holds, and a folder
// that holds something other than a sweep of the same plan.
#include "tools/sweep/plan.h"
#include "tools/sweep/point_run.h"
#include "tools/sweep/points.h"
#include "tests/assets.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;

TEST(BadSweep, AGridTimesSeedsBeyondTheLimitIsRefusedBeforeExpanding) {
  std::string grid = "experiment: reproduce\ngrid: {neurons: [";
  for (int n = 2; n <= 40; ++n) grid += (n > 2 ? ", " : "") + std::to_string(n);
  grid += "]}\nseeds: {from: 1, count: 100000}\n";
  const auto t0 = std::chrono::steady_clock::now();
  try {
    parse_plan(grid, "plan.yaml", EYEHAND_ASSETS_DIR, test::kSimRig);
    FAIL() << "a plan of 3.9 million points was taken";
  } catch (const PlanError& e) {
    EXPECT_NE(std::string(e.what()).find("plan.yaml:2: grid: the plan has more than 100000 points"), std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10)) << "bad_alloc after 38 s before";
}

std::string run_program(const std::string& args) {
  std::string out;
  FILE* pipe = popen((std::string(EYEHAND_PROGRAM) + " " + args + " 2>&1").c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = pclose(pipe);
  return (WIFEXITED(status) ? std::to_string(WEXITSTATUS(status)) : std::string("signal")) + ": " + out;
}

TEST(BadSweep, AFolderThatIsNotASweepOfThisPlanIsRefused) {
  testing::TempDir tmp("bad_sweep");
  const fs::path plan = tmp.path() / "plan.yaml", other = tmp.path() / "other.yaml", out = tmp.path() / "out";
  std::ofstream(plan) << "experiment: reproduce\nsettings: {quick: true}\nseeds: [1]\n";
  std::ofstream(other) << "experiment: reproduce\nsettings: {quick: true}\nseeds: [2]\n";
  fs::create_directories(out);
  std::ofstream(out / "thesis.tex") << "someone's work";
  const std::string foreign = run_program("sweep " + plan.string() + " --dry-run --out " + out.string());
  EXPECT_NE(foreign.find("holds no sweep (no sweep.json)"), std::string::npos) << foreign;
  EXPECT_EQ(foreign.rfind("0: ", 0), std::string::npos) << foreign;
  fs::remove(out / "thesis.tex");
  // The folder of a sweep of another plan (its manifest as a sweep writes it).
  const Plan other_plan = read_plan(other, test::kSimRig);
  write_manifest(out, SweepManifest{other_plan.experiment->name, fs::absolute(other).string(), expand(other_plan), {}});
  const std::string mixed = run_program("sweep " + plan.string() + " --dry-run --out " + out.string());
  EXPECT_NE(mixed.find("holds a sweep of the plan '" + fs::absolute(other).string() + "'"), std::string::npos) << mixed;
  EXPECT_EQ(mixed.rfind("0: ", 0), std::string::npos) << mixed;
  const std::string same = run_program("sweep " + other.string() + " --dry-run --out " + out.string());
  EXPECT_EQ(same.rfind("0: ", 0), 0u) << "its own plan resumes: " << same;
}

TEST(BadSweep, HugeNumbersInASweepsFilesAreErrorsNamingTheFile) {
  // nlohmann's get<int> would cast 1e300 into an int, which C++ leaves undefined.
  try {
    parse_point_status(R"({"status": "failed", "exit_status": 1e300, "signal": 0, "error": "", "wall_s": 1, "host": "h"})",
                       "points/p1/status.json");
    FAIL() << "1e300 was taken as an exit status";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "points/p1/status.json: exit_status is not a small integer");
  }
  try {
    parse_manifest(R"({"format": "eyehand-sweep v1", "experiment": "reproduce", "plan": "p", "slurm": {"partition": "",
                       "time": "", "memory": "", "cpus": 1e300, "points_per_task": 1}, "points": []})",
                   "sweep.json");
    FAIL() << "1e300 was taken as a CPU count";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sweep.json: cpus = 1e+300 is not an integer in range", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace eyehand::sweep

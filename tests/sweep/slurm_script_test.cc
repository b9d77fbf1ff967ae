// The Slurm side without a cluster: array tasks and their points, the array spec, and a
// batch script that bash accepts and that carries the plan's resources. The real cluster
// is exercised by slurm_one_node_test.sh.
#include "tests/temp_dir.h"
#include "tools/sweep/collect.h"
#include "tools/sweep/slurm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;

SweepManifest manifest_of(int points, int per_task) {
  const std::string rig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml";
  Plan plan = parse_plan("experiment: reproduce\nsettings: {quick: true}\nseeds: {from: 1, count: " + std::to_string(points) + "}\n",
                         "plan.yaml", EYEHAND_ASSETS_DIR, rig);
  plan.slurm = {"debug", "00:10:00", "1G", 2, per_task};
  return {"reproduce", "/plans/plan.yaml", expand(plan), plan.slurm};
}

TEST(SweepSlurm, TasksCoverEveryPointOnceInChunks) {
  const auto m = manifest_of(7, 3);
  ASSERT_EQ(task_count(m), 3);
  std::vector<std::string> seen;
  for (int t = 0; t < task_count(m); ++t)
    for (const auto& p : task_points(m, t)) seen.push_back(p.id);
  ASSERT_EQ(seen.size(), m.points.size());
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], m.points[i].id);
  EXPECT_EQ(task_points(m, 2).size(), 1u);
  EXPECT_THROW(task_points(m, 3), std::invalid_argument);
  EXPECT_THROW(task_points(m, -1), std::invalid_argument);
}

TEST(SweepSlurm, ArraySpecCompressesRuns) {
  EXPECT_EQ(array_spec({0, 1, 2, 3, 5, 7, 8, 9}), "0-3,5,7-9");
  EXPECT_EQ(array_spec({4}), "4");
  EXPECT_EQ(array_spec({}), "");
}

TEST(SweepSlurm, ScriptIsValidBashWithThePlansResources) {
  const auto m = manifest_of(5, 2);
  const fs::path dir = "/shared/sweeps/it's here";
  const std::string script = sbatch_script(dir, "/opt/eyehand/bin/eyehand", m, {0, 2}, false);
  for (const char* line : {"#SBATCH --array=0,2\n", "#SBATCH --partition=debug\n", "#SBATCH --time=00:10:00\n",
                           "#SBATCH --mem=1G\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --requeue\n"})
    EXPECT_NE(script.find(line), std::string::npos) << line << " missing from\n" << script;
  // Run as a plain bash script with echo as the program: the quoted folder arrives whole.
  const eyehand::testing::TempDir tmp("sweep_script");
  const fs::path file = tmp.path() / "sweep.sbatch";
  std::ofstream(file) << sbatch_script(dir, "/bin/echo", m, {0, 2}, false);
  std::FILE* pipe = ::popen(("SLURM_ARRAY_TASK_ID=2 bash " + file.string()).c_str(), "r");
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  EXPECT_EQ(::pclose(pipe), 0);
  EXPECT_EQ(out, "sweep run-point /shared/sweeps/it's here --task 2\n");
  EXPECT_THROW(sbatch_script(dir, "/bin/eyehand", m, {}, false), std::invalid_argument);
}

// A plan's text goes into #SBATCH lines as it is: a line break there would add a line of
// its own to the script (a command bash runs), so such text is refused, naming the field.
TEST(SweepSlurm, PlanTextThatWouldChangeTheScriptIsRefusedByName) {
  auto expect_refused = [](SweepManifest m, const fs::path& dir, const std::string& field) {
    try {
      sbatch_script(dir, "/bin/eyehand", m, {0}, false);
      ADD_FAILURE() << field << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  const fs::path dir = "/shared/sweeps/a";
  SweepManifest m = manifest_of(2, 1);
  m.slurm.partition = "debug\nrm -rf ~";
  expect_refused(m, dir, "slurm.partition");
  m = manifest_of(2, 1);
  m.slurm.time = "00:10:00 --wrap=x";
  expect_refused(m, dir, "slurm.time");
  m = manifest_of(2, 1);
  m.slurm.memory = "1G\"";
  expect_refused(m, dir, "slurm.memory");
  expect_refused(manifest_of(2, 1), "/shared/sweeps/a\nrm -rf ~", "sweep folder");
}

TEST(SweepSummary, MeanAndSampleStandardDeviation) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squares 32, sample variance 32 / 7.
  const MeanStd ms = mean_std({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(ms.n, 8);
  EXPECT_DOUBLE_EQ(ms.mean, 5.0);
  EXPECT_DOUBLE_EQ(ms.std, std::sqrt(32.0 / 7.0));
  EXPECT_EQ(mean_std({3.5}).std, 0.0);
  EXPECT_EQ(mean_std({}).n, 0);
}

}  // namespace
}  // namespace eyehand::sweep

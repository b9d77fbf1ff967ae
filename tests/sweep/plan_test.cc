// Plans: parsing, every kind of mistake reported as FILE:LINE: KEY before anything runs,
// expansion into points and their ids.
#include "tools/sweep/plan.h"
#include "tools/sweep/points.h"
#include "tests/assets.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;
const std::string kNoisy = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim_noisy.yaml";

Plan parse(const std::string& text) { return parse_plan(text, "plan.yaml", EYEHAND_ASSETS_DIR, test::kSimRig); }

// The error's message, which must start with "plan.yaml:LINE: KEY: ".
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const PlanError& e) {
    return e.what();
  }
  return "no error";
}

void expect_error(const std::string& text, int line, const std::string& key, const std::string& words) {
  const std::string msg = error_of(text);
  const std::string prefix = "plan.yaml:" + std::to_string(line) + ": " + key + ": ";
  EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "expected prefix '" << prefix << "' in: " << msg;
  EXPECT_NE(msg.find(words), std::string::npos) << "expected '" << words << "' in: " << msg;
}

// YAML forbids a key twice in one map; yaml-cpp would have run the first value silently.
TEST(SweepPlan, AKeyGivenTwiceIsNamedWithBothLines) {
  expect_error("experiment: reproduce\nsettings: {quick: true}\nseeds: {from: 1, count: 2}\nseeds: {from: 5, count: 1}\n",
               4, "seeds", "given twice (first on line 3)");
}

TEST(SweepPlan, GridListSeedsAndRigsMultiply) {
  const Plan plan = parse(
      "experiment: reproduce\n"
      "settings: {quick: true}\n"
      "grid:\n"
      "  neurons: [8, 10, 12]\n"
      "list:\n"
      "  - {sigma: 0.035}\n"
      "  - {sigma: 0.05, eta: 0.1}\n"
      "seeds: {from: 4, count: 3}\n"
      "rigs: [rigs/sim.yaml, rigs/sim_noisy.yaml]\n");
  EXPECT_EQ(plan.experiment->name, "reproduce");
  EXPECT_EQ(plan.seeds, (std::vector<std::uint64_t>{4, 5, 6}));
  ASSERT_EQ(plan.rigs.size(), 2u);
  EXPECT_EQ(plan.rigs[0], fs::weakly_canonical(test::kSimRig).string());  // relative to the plan's folder
  const auto points = expand(plan);
  EXPECT_EQ(points.size(), 3u * 2u * 3u * 2u);
  std::set<std::string> ids;
  for (const auto& p : points) {
    ids.insert(p.id);
    EXPECT_EQ(p.settings.at("quick").text, "true");
    EXPECT_EQ(p.id.size(), 17u);
  }
  EXPECT_EQ(ids.size(), points.size());
  const auto swept = swept_settings(points);
  EXPECT_EQ(swept, (std::vector<std::string>{"neurons", "sigma", "eta", "rig"}));  // as they first appear
}

TEST(SweepPlan, IdsDependOnWhatAPointRunsNotOnThePlansOrder) {
  const auto a = expand(parse("experiment: reproduce\ngrid: {neurons: [8, 10]}\nseeds: [1, 2]\n"));
  const auto b = expand(parse("experiment: reproduce\nseeds: [2, 1, 3]\ngrid: {neurons: [10, 8, 12]}\n"));
  auto id_of = [](const std::vector<Point>& ps, const std::string& n, std::uint64_t seed) {
    for (const auto& p : ps)
      if (p.settings.at("neurons").text == n && p.seed == seed) return p.id;
    return std::string("none");
  };
  for (const char* n : {"8", "10"})
    for (std::uint64_t s : {1, 2}) EXPECT_EQ(id_of(a, n, s), id_of(b, n, s));
  EXPECT_NE(id_of(a, "8", 1), id_of(a, "8", 2));
  // Numbers are canonical: 0.050 and 0.05 are the same point.
  EXPECT_EQ(expand(parse("experiment: reproduce\nsettings: {sigma: 0.050}\nseeds: [1]\n"))[0].id,
            expand(parse("experiment: reproduce\nsettings: {sigma: 0.05}\nseeds: [1]\n"))[0].id);
}

TEST(SweepPlan, PointArgumentsAreTheSubcommandsOwnFlags) {
  const auto points = expand(parse(
      "experiment: pointing reproduce\nsettings: {quick: true, fixate_each: false, restarts: 2}\nseeds: [7]\nrigs: [rigs/sim_noisy.yaml]\n"));
  ASSERT_EQ(points.size(), 1u);
  const auto args = point_arguments(*find_experiment("pointing reproduce"), points[0], "/tmp/out");
  const std::vector<std::string> expected{"pointing", "reproduce", "--out", "/tmp/out", "--rig",
                                          fs::weakly_canonical(kNoisy).string(), "--seed", "7", "--quick", "--restarts", "2"};
  EXPECT_EQ(args, expected);  // false booleans pass no flag

  // The detection-noise conditions of pointing_depth_conditions.yaml.
  const auto noisy = expand(parse(
      "experiment: pointing reproduce\nlist:\n  - {detection_noise: 1.5, teacher_own_detection: true}\nseeds: [2]\n"));
  ASSERT_EQ(noisy.size(), 1u);
  const auto noisy_args = point_arguments(*find_experiment("pointing reproduce"), noisy[0], "/tmp/out");
  const std::vector<std::string> tail(noisy_args.end() - 3, noisy_args.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"--detection-noise", "1.5", "--teacher-own-detection"}));
}

TEST(SweepPlan, MistakesNameFileLineAndKey) {
  expect_error("experiment: reproduc\nseeds: [1]\n", 1, "experiment", "unknown experiment 'reproduc'");
  expect_error("seeds: [1]\n", 1, "experiment", "missing");
  expect_error("experiment: reproduce\nsettings:\n  quick: true\n  nuerons: 8\nseeds: [1]\n", 4, "nuerons", "unknown setting");
  expect_error("experiment: reproduce\nsettings: {seed: 3}\nseeds: [1]\n", 2, "seed", "seeds go in `seeds:`");
  expect_error("experiment: reproduce\nsettings:\n  neurons: ten\nseeds: [1]\n", 3, "neurons", "expected an integer, got 'ten'");
  expect_error("experiment: reproduce\nsettings:\n  neurons: 8.5\nseeds: [1]\n", 3, "neurons", "expected an integer");
  expect_error("experiment: reproduce\nsettings:\n  quick: maybe\nseeds: [1]\n", 3, "quick", "expected a boolean");
  expect_error("experiment: reproduce\nsettings:\n  sigma: [1, 2]\nseeds: [1]\n", 3, "sigma", "expected a number, got a list");
  expect_error("experiment: reproduce\ngrid: {}\nseeds: [1]\n", 2, "grid", "empty grid");
  expect_error("experiment: reproduce\ngrid:\n  neurons: []\nseeds: [1]\n", 3, "neurons", "empty grid");
  expect_error("experiment: reproduce\ngrid:\n  neurons: [8, 8]\nseeds: [1]\n", 3, "neurons", "appears twice");
  expect_error("experiment: reproduce\nseeds: []\n", 2, "seeds", "empty list");
  expect_error("experiment: reproduce\nseeds: [1, x]\n", 2, "seeds", "expected a non-negative integer, got 'x'");
  expect_error("experiment: reproduce\nseeds: [3, 3]\n", 2, "seeds", "seed 3 appears twice");
  expect_error("experiment: reproduce\n", 1, "seeds", "missing");
  expect_error("experiment: reproduce\nseeds: [1]\nrigs: [rigs/nonexistent.yaml]\n", 3, "rigs", "no such file");
  expect_error("experiment: reproduce\nseeds: [1]\ngirds: {}\n", 3, "girds", "unknown key");
  expect_error("experiment: reproduce\nseeds: [1]\nslurm: {cpus: 0}\n", 3, "slurm.cpus", "positive integer");
  expect_error("experiment: reproduce\nseeds: [1]\nslurm: {queue: x}\n", 3, "slurm.queue", "unknown key");
  expect_error("experiment: reproduce\nsettings: {neurons: 8}\ngrid: {neurons: [8, 10]}\nseeds: [1]\n", 2, "neurons",
               "both fixed");
  expect_error("experiment: reach\nseeds: [1]\n", 1, "networks", "required");
  expect_error("experiment: reproduce\nseeds: [1\n", 3, "yaml", "malformed YAML");
  // Found by fuzz_sweep_plan: a count that would fill memory before anything runs, and seeds
  // past 2^64 - 1 that would wrap round to 0.
  expect_error("experiment: reproduce\nseeds: {from: 1, count: 2000000000}\n", 2, "seeds.count", "at most 100000 seeds");
  expect_error("experiment: reproduce\nseeds: {from: 18446744073709551615, count: 2}\n", 2, "seeds.from",
               "would pass the largest seed");
  try {
    expand(parse("experiment: reproduce\nlist:\n  - {sigma: 0.05}\n  - {sigma: 0.050}\nseeds: [1]\n"));
    ADD_FAILURE() << "no error for two list entries describing the same point";
  } catch (const PlanError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("plan.yaml:2: list: two entries describe the same point", 0), 0u) << e.what();
  }
}

// Found by fuzz_sweep_plan under AddressSanitizer: the plan's values were held by reference
// into yaml-cpp's temporary iterator pairs, read after those were gone (stack-use-after-scope;
// the sanitizer tree runs this test). Settings, grid values and path settings read right.
TEST(SweepPlan, ValuesOfEveryKeyAreReadWhileTheyLive) {
  const Plan plan = parse(
      "experiment: evaluate\n"
      "settings: {networks: rigs}\n"
      "grid:\n"
      "  quick: [true, false]\n"
      "seeds: [1, 2, 3]\n");
  EXPECT_EQ(plan.fixed.at("networks").text, fs::weakly_canonical(fs::path(EYEHAND_ASSETS_DIR) / "rigs").string());
  ASSERT_EQ(plan.grid.size(), 1u);
  EXPECT_EQ(plan.grid[0].second.size(), 2u);
  EXPECT_EQ(plan.grid[0].second[1].text, "false");
  EXPECT_EQ(plan.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
}

TEST(SweepPlan, ReadPlanNamesTheFile) {
  const eyehand::testing::TempDir tmp("sweep_plan");
  const fs::path file = tmp.path() / "plan.yaml";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs("experiment: reproduce\nseeds: [1]\ngrid:\n  eta: [0.1, fast]\n", f);
    std::fclose(f);
  }
  try {
    read_plan(file, test::kSimRig);
    FAIL() << "no error";
  } catch (const PlanError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":4: eta: expected a number, got 'fast'", 0), 0u) << e.what();
  }
  fs::remove(file);
  EXPECT_THROW(read_plan(file, test::kSimRig), PlanError);
}

// The plans docs/experiments.md and docs/batch.md tell people to run parse, and name a rig that exists.
TEST(SweepPlan, EveryShippedPlanReads) {
  int plans = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(EYEHAND_ASSETS_DIR) / "sweeps")) {
    if (entry.path().extension() != ".yaml") continue;
    ++plans;
    const Plan plan = read_plan(entry.path(), test::kSimRig);
    EXPECT_FALSE(plan.seeds.empty()) << entry.path();
    for (const auto& rig : plan.rigs) EXPECT_TRUE(fs::exists(rig)) << entry.path() << ": " << rig;
  }
  EXPECT_GE(plans, 3);
}

}  // namespace
}  // namespace eyehand::sweep

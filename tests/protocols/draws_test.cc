// The roles of the experiments' draws: test and validation seeds come from disjoint
// spaces, every test set of `reproduce` is a test draw, every selection's a validation
// draw, and a selection given a test draw refuses it, naming itself.
#include "tools/protocols/draws.h"
#include "tools/protocols/hebbian_experiment.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace eyehand::protocols {
namespace {

constexpr TestDraw kTestDraws[] = {TestDraw::stage1_poses, TestDraw::stage2, TestDraw::reach_targets,
                                   TestDraw::stage2_paper};

TEST(Draws, TestAndValidationSeedsOfRuns1To1000DoNotIntersect) {
  std::set<std::uint64_t> test, validation;
  for (std::uint64_t run = 1; run <= 1000; ++run) {
    for (TestDraw which : kTestDraws) {
      const std::uint64_t s = test_seed(run, which);
      EXPECT_EQ(draw_role(s), DrawRole::test);
      // The streams a draw seeds inside (collect_stage2's walks: seed + 1000 + origin;
      // stage 1's test poses before: seed ^ 0x5eed5eed5eed) keep its role.
      EXPECT_EQ(draw_role(s + 1000 + 999), DrawRole::test);
      EXPECT_EQ(draw_role(s ^ 0x5eed5eed5eedULL), DrawRole::test);
      test.insert(s);
      test.insert(s + 1000 + 999);
    }
    for (std::uint64_t k = 0; k < 10; ++k) {
      const std::uint64_t s = validation_seed(run, k);
      EXPECT_EQ(draw_role(s), DrawRole::validation);
      EXPECT_EQ(draw_role(s + 1000 + 999), DrawRole::validation);
      validation.insert(s);
      validation.insert(s + 1000 + 999);
    }
    // The run seeds themselves, and what reproduce --seed derives from them, are training.
    for (std::uint64_t offset = 0; offset <= 4; ++offset) EXPECT_EQ(draw_role(run + offset), DrawRole::training);
  }
  for (std::uint64_t s : validation) EXPECT_EQ(test.count(s), 0u) << s;
  for (std::uint64_t run = 1; run <= 1005; ++run) {
    EXPECT_EQ(test.count(run), 0u);
    EXPECT_EQ(validation.count(run), 0u);
  }
  // Distinct draws, not one stream reused: 4 test sets and 10 validation sets per run.
  EXPECT_EQ(test.size(), 2u * 4 * 1000);
  EXPECT_EQ(validation.size(), 2u * 10 * 1000);
  EXPECT_EQ(test_seed(7, TestDraw::stage2), test_seed(7, TestDraw::stage2)) << "a pure function of the run seed";
}

TEST(Draws, ReproducesTestSetsAreTestDrawsAndItsSelectionsValidationDraws) {
  for (std::uint64_t s = 1; s <= 10; ++s) {  // the reported seeds, assets/sweeps/reproduce_seeds*.yaml
    HebbianExperimentConfig c = HebbianExperimentConfig::full();
    c.stage1.seed = s;
    c.stage2.seed = s + 1;
    c.reach.seed = s + 2;
    EXPECT_TRUE(is_test_draw(stage2_test_protocol(c).seed));
    EXPECT_TRUE(is_test_draw(stage2_paper_test_protocol(c).seed));
    EXPECT_TRUE(is_test_draw(reach_test_protocol(c.reach).seed));
    const ReachProtocol gains = reach_validation_protocol(c.reach, c.reach_gain_trials);
    EXPECT_EQ(draw_role(gains.seed), DrawRole::validation);
    EXPECT_EQ(gains.tests, c.reach_gain_trials);
    EXPECT_NO_THROW(require_selection_draw(gains.seed, "reaching-gain selection"));
    EXPECT_NE(stage2_test_protocol(c).seed, stage2_paper_test_protocol(c).seed);
  }
}

TEST(Draws, ASelectionRefusesATestDrawNamingItself) {
  const std::uint64_t t = test_seed(2, TestDraw::stage2);
  try {
    require_selection_draw(t, "geometry search");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("geometry search: ", 0), 0u) << what;
    EXPECT_NE(what.find("test draw"), std::string::npos) << what;
  }
  EXPECT_THROW(require_selection_draw(2 + 7919, "geometry search"), std::invalid_argument) << "a training seed";
  EXPECT_NO_THROW(require_selection_draw(validation_seed(2, 0), "geometry search"));
  EXPECT_THROW(require_run_seed(t, "stage2.seed"), std::invalid_argument);
  EXPECT_THROW(require_run_seed(validation_seed(2, 0), "stage2.seed"), std::invalid_argument);
  EXPECT_NO_THROW(require_run_seed(2, "stage2.seed"));
  HebbianExperimentConfig c = HebbianExperimentConfig::full();
  c.stage2.seed = t;
  EXPECT_THROW(c.validate(), std::invalid_argument) << "a run seed in the test space";
}

}  // namespace
}  // namespace eyehand::protocols

// The role of every random draw an experiment makes: the draws a reported result is
// measured on (test), and the draws a choice among candidates is scored on (validation),
// come from disjoint seed spaces by construction, and a selection refuses a test draw.
//
// A run seed (what `--seed` and the protocols' `seed` fields hold) seeds the training
// draws as it is: stage 1's motion, stage 2's training origins and walks, the networks,
// the sweep's folds. The test and validation draws are derived from it:
//
//   test_seed(run, which)    = 0b11 << 62 | (mix(run, which)     & kLowMask)
//   validation_seed(run, k)  = 0b10 << 62 | (mix(run, k ^ kVal)  & kLowMask)
//
// with kLowMask = 2^61 - 1. Proof that the images cannot intersect: bits 63..62 of every
// test seed are 11 and of every validation seed 10, whatever mix() returns; two numbers
// that differ in bit 62 are different. Bit 61 is always 0, so adding an offset below 2^61
// to a derived seed (collect_stage2 seeds origin o's walk with seed + 1000 + o), or
// xor-ing one below 2^62, never changes bits 63..62: a draw's internal streams keep its role. A training seed below 2^62 (top bits 00; every seed the sweeps,
// the tests and the defaults use) is neither. draw_role() reads the role back from the
// top bits, and require_selection_draw() checks it.
#pragma once

#include <cstdint>
#include <string>

namespace eyehand::protocols {

enum class DrawRole { training, validation, test };
const char* draw_role_name(DrawRole role);

// Which test set of a run a test seed draws: each its own stream.
enum class TestDraw : std::uint32_t {
  stage1_poses = 1,   // stage 1's static test poses (collect_stage1_test)
  stage2 = 2,         // stage 2's test origins and walks (stage2_test_protocol)
  reach_targets = 3,  // the reaching test targets (reach_test_protocol)
  stage2_paper = 4,   // the paper's stage-2 protocol: a few origins, 200 frames each
};

// The seed of test set `which` of the run seeded `run_seed`: role test.
std::uint64_t test_seed(std::uint64_t run_seed, TestDraw which);
// The seed of validation set `k` of the run seeded `run_seed`: role validation.
std::uint64_t validation_seed(std::uint64_t run_seed, std::uint64_t k);

// The role a seed's top bits give it: 11 test, 10 validation, else training.
DrawRole draw_role(std::uint64_t seed);
inline bool is_test_draw(std::uint64_t seed) { return draw_role(seed) == DrawRole::test; }

// A selection (a geometry, a gain, a neuron count chosen among candidates) scores its
// candidates on validation draws only: throws std::invalid_argument naming `what` when
// `seed` is a test draw, or any other draw that is not a validation one.
void require_selection_draw(std::uint64_t seed, const std::string& what);

// A run seed seeds training draws as it is, so it must be one (below 2^62): throws
// std::invalid_argument naming `what` for a seed in the validation or test space.
void require_run_seed(std::uint64_t seed, const std::string& what);

}  // namespace eyehand::protocols

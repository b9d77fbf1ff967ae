// The contract kit (rig/contract/contract.h) against a vendor's arm with each of thirteen
// planted bugs (tests/rig/contract_kit/buggy_plugin.cc): each is caught by the check that
// should catch it, with the rig's own words; the same arm without a bug passes, and so does
// legitimate device behaviour (latency, dropped reads, a clock of its own) once declared.
#include "rig/contract/contract.h"
#include "tests/rig/rig_test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace eyehand::rig::testing {
namespace {

using contract::ContractOptions;
using contract::ContractReport;
using contract::Outcome;

// The buggy arm beside a mock head (whose simulated clock the rig then runs on, so that
// the kit's timing checks are exact and need no real time).
// `deadlines`: the backend's section, short deadlines for the bugs that hang (the
// plugin defaults elsewhere, 1 s and 0.25 s, so that a loaded machine misses none).
RigConfig buggy_rig(const std::string& arm, bool with_model = false, const std::string& deadlines = "{}") {
  return config_from_text(std::string("name: kit\nseed: 1\ntick: 0.04\nplugin_path: [\"") + EYEHAND_CONTRACT_PLUGIN_DIR + "\"]\n" +
                          (with_model ? "model: \"" + test::kRigUrdf + "\"\n" : "") +
                          "backends:\n  buggy: " + deadlines + "\n"
                          "components:\n  arm: {backend: buggy" + (arm.empty() ? "" : ", " + arm) + "}\n"
                          "  head: {backend: mock}\n");
}

ContractOptions arm_only() {
  ContractOptions o;
  o.camera = false;
  o.moving_group = "arm";
  return o;
}

std::string failures(const ContractReport& report) {
  std::string out;
  for (const auto& c : report.checks)
    if (c.outcome == Outcome::kFail) out += c.name + ": " + c.detail + "\n";
  return out;
}

struct Planted {
  std::string bug;
  std::string check;     // the check that must fail
  std::string detail;    // in its detail
  std::string extra;     // more of the arm's section
  bool model = false;    // the rig names the URDF
};
std::ostream& operator<<(std::ostream& os, const Planted& p) { return os << p.bug; }

class PlantedBug : public ::testing::TestWithParam<Planted> {};

TEST_P(PlantedBug, IsCaughtByItsCheckWithTheRigsWords) {
  const Planted& p = GetParam();
  const bool hangs = p.bug.rfind("hanging_", 0) == 0;
  const ContractReport report = contract::run_contract(
      buggy_rig("bug: " + p.bug + p.extra, p.model, hangs ? "{step_deadline: 0.1, read_deadline: 0.1}" : "{}"), arm_only());
  EXPECT_FALSE(report.passed()) << report.text();
  const contract::CheckResult* check = report.find(p.check);
  ASSERT_NE(check, nullptr);
  EXPECT_EQ(check->outcome, Outcome::kFail) << report.text();
  EXPECT_THAT(check->detail, ::testing::HasSubstr(p.detail)) << report.text();
}

INSTANTIATE_TEST_SUITE_P(
    ContractKit, PlantedBug,
    ::testing::Values(
        Planted{"limits_beyond_urdf", "spec", "are wider than the URDF's", ", allow_wider_limits: true", true},
        Planted{"limits_in_degrees", "spec", "go past a full turn: degrees given as radians?"},
        Planted{"latency_stamped_now", "follows", "s after it by its own stamps, more than the declared latency (0 s)"},
        Planted{"duplicate_new_sequence", "fresh_samples", "repeats the data of sample"},
        Planted{"hanging_read", "read", "read() did not return within its read_deadline of 0.1 s"},
        Planted{"throwing_read", "read", "read() threw: buggy arm: the bus went away"},
        Planted{"hanging_step", "lifecycle", "step() did not return within its step_deadline of 0.1 s"},
        Planted{"nan_position", "read", "the backend returned nan in positions of joint 'arm_joint_1'"},
        Planted{"wrong_size", "read", "the backend returned 6 positions for 7 joints"},
        Planted{"ignores_commands", "follows", "ended at 0 after"},
        Planted{"wrong_direction", "follows", "moved away from the command"},
        Planted{"jump_on_activate", "activation", "on activation: it must hold where it is"},
        Planted{"sequence_never_advances", "read", "sequence 1 again"}),
    [](const ::testing::TestParamInfo<Planted>& info) { return info.param.bug; });

TEST(ContractKit, TheArmWithoutABugPassesEveryCheck) {
  const ContractReport report = contract::run_contract(buggy_rig("", true), arm_only());
  EXPECT_TRUE(report.passed()) << report.text();
  EXPECT_EQ(report.find("camera")->outcome, Outcome::kSkip);
  EXPECT_EQ(report.find("target")->outcome, Outcome::kSkip);
}

// Legitimate device behaviour fails until declared, then passes.
TEST(ContractKit, LatencyDroppedReadsAndAClockOfItsOwnPassOnceDeclared) {
  ContractOptions options = arm_only();
  const ContractReport late = contract::run_contract(buggy_rig("latency_ticks: 5"), options);
  EXPECT_EQ(late.find("stamps")->outcome, Outcome::kFail) << late.text();
  EXPECT_THAT(late.find("stamps")->detail, ::testing::HasSubstr("the declared latency allows 0 s"));
  options.latency_s = 0.2;
  const ContractReport declared = contract::run_contract(buggy_rig("latency_ticks: 5"), options);
  EXPECT_TRUE(declared.passed()) << declared.text();

  options = arm_only();
  const ContractReport dropping = contract::run_contract(buggy_rig("drop_every: 4"), options);
  EXPECT_EQ(dropping.find("read")->outcome, Outcome::kFail) << dropping.text();
  EXPECT_THAT(dropping.find("read")->detail, ::testing::HasSubstr("buggy arm: no reply this tick"));
  options.drop_rate = 0.3;
  const ContractReport dropped = contract::run_contract(buggy_rig("drop_every: 4"), options);
  EXPECT_TRUE(dropped.passed()) << dropped.text();

  const ContractReport own_clock = contract::run_contract(buggy_rig("device_clock: true"), arm_only());
  EXPECT_TRUE(own_clock.passed()) << own_clock.text();
}

// The mock plugin with its camera and target: every check runs, and passes.
TEST(ContractKit, TheMockPluginPassesWithItsCameraAndTarget) {
  ContractOptions options;
  options.moving_group = "head";
  const ContractReport report = contract::run_contract(
      config_from_text(mock_rig_yaml("loaded_mock", std::string("plugin_path: [\"") + EYEHAND_PLUGIN_DIR + "\"]\n")), options);
  EXPECT_TRUE(report.passed()) << report.text();
  for (const auto& c : report.checks) EXPECT_EQ(c.outcome, Outcome::kPass) << c.name << ": " << c.detail;
}

}  // namespace
}  // namespace eyehand::rig::testing

// The rig's lifecycle around failures: an activation that fails part-way is rolled
// back, a recording is complete only when deactivate() ends it, and an emergency stop
// holds the joints where they are.
#include "tests/rig/rig_test_support.h"

#include "rig/recording.h"

#include <gtest/gtest.h>

#include <cmath>

namespace eyehand::rig {
namespace {

using testing::config_from_text;
using testing::mock_rig_yaml;
using testing::TempDir;

// The arm's device fails from the start: activate cannot read where it is.
RigConfig rig_with_a_failing_arm() { return config_from_text(mock_rig_yaml("mock", "", "fail_after_ticks: 0")); }

TEST(Lifecycle, AFailedActivateDeactivatesWhatItActivated) {
  Rig rig(rig_with_a_failing_arm());
  rig.configure();
  EXPECT_THROW(rig.activate(), std::runtime_error);
  EXPECT_EQ(rig.lifecycle_state(), LifecycleState::kInactive);
  // The camera is activated before the joint groups, the head after the arm.
  EXPECT_EQ(rig.stereo().lifecycle_state(), LifecycleState::kInactive);
  EXPECT_EQ(rig.arm().lifecycle_state(), LifecycleState::kInactive);
  EXPECT_EQ(rig.head().lifecycle_state(), LifecycleState::kInactive);
  EXPECT_EQ(rig.step().code(), StatusCode::kNotActive);
}

TEST(Lifecycle, AnArmThatFailsToActivateLeavesNoCompleteRecording) {
  TempDir tmp("failed_activate");
  const auto dir = tmp.path() / "rec";
  {
    Rig rig(rig_with_a_failing_arm());
    rig.record_to(dir);
    EXPECT_THROW(rig.activate(), std::runtime_error);
  }
  EXPECT_FALSE(recording_is_complete(dir)) << "a recording of nothing must not say it is complete";
  EXPECT_THROW(RecordingReader reader(dir), std::runtime_error);
}

TEST(Lifecycle, ARigDestroyedWhileActiveLeavesItsRecordingIncomplete) {
  TempDir tmp("destroyed");
  const auto dir = tmp.path() / "rec";
  {
    Rig rig(config_from_text(mock_rig_yaml()));
    rig.record_to(dir);
    rig.activate();
    for (int t = 0; t < 3; ++t) ASSERT_TRUE(rig.step());
  }  // an exception unwinding a protocol ends like this
  EXPECT_FALSE(recording_is_complete(dir));
  // The same run ended by deactivate() is complete.
  const auto done = tmp.path() / "done";
  Rig rig(config_from_text(mock_rig_yaml()));
  rig.record_to(done);
  rig.activate();
  Observation obs;
  for (int t = 0; t < 3; ++t) {
    ASSERT_TRUE(rig.step());
    ASSERT_TRUE(rig.observe(obs));
  }
  rig.deactivate();
  EXPECT_TRUE(recording_is_complete(done));
  EXPECT_EQ(RecordingReader(done).last_tick(), 3u);
}

TEST(Lifecycle, EmergencyStopHoldsTheMeasuredPositionAndRefusesCommands) {
  Rig rig(config_from_text(mock_rig_yaml()));  // the arm lags its set point (time constant 0.08 s)
  rig.activate();
  JointGroup& arm = rig.arm();
  std::vector<double> far = arm.last_command();
  far[0] = arm.spec().joints[0].upper;
  ASSERT_TRUE(arm.write(JointCommand::position(far)));
  for (int t = 0; t < 10; ++t) ASSERT_TRUE(rig.step());
  JointGroupState at_stop;
  ASSERT_TRUE(arm.read(at_stop));
  ASSERT_GT(std::abs(arm.goal()[0] - at_stop.position[0]), 0.1) << "still moving when stopped";

  ASSERT_TRUE(rig.emergency_stop("operator pressed stop"));
  EXPECT_TRUE(rig.emergency_stopped());
  EXPECT_TRUE(arm.emergency_stopped());
  const Status refused = arm.write(JointCommand::position(far));
  EXPECT_EQ(refused.code(), StatusCode::kEmergencyStop);
  EXPECT_NE(refused.message().find("operator pressed stop"), std::string::npos) << refused;
  for (int t = 0; t < 20; ++t) {
    const Status s = rig.step();
    EXPECT_EQ(s.code(), StatusCode::kEmergencyStop) << s;
    JointGroupState now;
    ASSERT_TRUE(arm.read(now));
    for (std::size_t i = 0; i < now.position.size(); ++i) {
      EXPECT_NEAR(now.position[i], at_stop.position[i], 1e-12) << "joint " << i << " tick " << t;
    }
  }
  // Deactivating clears the stop; the next activation starts from where the arm is.
  rig.deactivate();
  rig.activate();
  EXPECT_FALSE(rig.emergency_stopped());
  EXPECT_TRUE(arm.write(JointCommand::position(far)));
  EXPECT_TRUE(rig.step());
  EXPECT_EQ(rig.emergency_stop("x").code(), StatusCode::kOk);
  rig.deactivate();
  EXPECT_EQ(rig.emergency_stop("inactive").code(), StatusCode::kNotActive);
}

}  // namespace
}  // namespace eyehand::rig

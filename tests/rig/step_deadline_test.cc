// The rig's deadline on a backend's step(), against a plugin whose step stops returning
// (tests/rig/stuck_plugin): the rig reports it by name instead of hanging, never calls
// that backend again, and cleans up around it.
#include "rig/rig.h"
#include "rig/step_deadline.h"
#include "tests/rig/rig_test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace eyehand::rig {
namespace {

using ::testing::HasSubstr;
using testing::config_from_text;
using testing::mock_rig_yaml;

std::string stuck_rig(const std::string& backend_section) {
  return mock_rig_yaml("stuck", std::string("plugin_path: [\"") + EYEHAND_STUCK_PLUGIN_DIR + "\"]\n" + backend_section);
}

// Steps until the first failure; returns it and how many steps succeeded.
std::pair<Status, int> step_until_failure(Rig& rig, int max_steps) {
  for (int i = 0; i < max_steps; ++i)
    if (Status s = rig.step(); !s) return {s, i};
  return {Status::ok(), max_steps};
}

TEST(StepDeadline, AHungPluginStepIsADeviceErrorNamingTheBackend) {
  Rig rig(config_from_text(stuck_rig("backends:\n  stuck: {hang_at_tick: 3, step_deadline: 0.2}\n")));
  rig.activate();
  const auto [status, good_steps] = step_until_failure(rig, 10);
  EXPECT_EQ(good_steps, 3) << "the first three steps return";
  EXPECT_EQ(status.code(), StatusCode::kDeviceError);
  EXPECT_THAT(status.message(), HasSubstr("backend 'stuck': step() did not return within its step_deadline of 0.2 s"));
  // Nothing of that backend is reached again: the step is still running in it.
  EXPECT_EQ(rig.step().message(), status.message());
  JointGroupState state;
  EXPECT_EQ(rig.arm().read(state).code(), StatusCode::kDeviceError);
  EXPECT_EQ(rig.arm().write(JointCommand::position(std::vector<double>(rig.arm().spec().size(), 0.0))).code(),
            StatusCode::kDeviceError);
  Observation obs;
  EXPECT_EQ(rig.observe(obs).code(), StatusCode::kDeviceError);
  EXPECT_FALSE(obs.has_frame);
  EXPECT_THAT(rig.backend_info_json(), HasSubstr("\"hung\""));
  // Cleaning up returns, leaving the stuck backend and its thread alone.
  rig.cleanup();
  EXPECT_EQ(rig.lifecycle_state(), LifecycleState::kUnconfigured);
}

TEST(StepDeadline, PluginsGetOneSecondUnlessTheRigFileSaysOtherwise) {
  Rig rig(config_from_text(stuck_rig("backends:\n  stuck: {hang_at_tick: 0}\n")));
  rig.activate();
  const Status s = rig.step();
  EXPECT_THAT(s.message(), HasSubstr("within its step_deadline of 1 s"));
}

TEST(StepDeadline, ALateStepThatReturnsStaysAnError) {
  // The step returns after 0.4 s, past its 0.1 s deadline: the rig has stopped using the
  // backend, and does not start again because the late step came back.
  Rig rig(config_from_text(stuck_rig("backends:\n  stuck: {hang_at_tick: 1, hang_seconds: 0.4, step_deadline: 0.1}\n")));
  rig.activate();
  ASSERT_TRUE(rig.step());
  const Status late = rig.step();
  ASSERT_EQ(late.code(), StatusCode::kDeviceError);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_EQ(rig.step().message(), late.message());
  rig.cleanup();
  // Configured again, the rig makes a new backend, which steps (until its own tick 1).
  rig.activate();
  EXPECT_TRUE(rig.step());
}

TEST(StepDeadline, TheDeadlineIsCheckedByName) {
  Rig rig(config_from_text(stuck_rig("backends:\n  stuck: {step_deadline: -1}\n")));
  EXPECT_THAT([&] { rig.configure(); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("backends.stuck.step_deadline")));
  EXPECT_EQ(rig.lifecycle_state(), LifecycleState::kUnconfigured);
}

TEST(StepDeadline, AStepperPassesStatusesAndExceptionsThrough) {
  Rig built_in(config_from_text(mock_rig_yaml("mock", "backends:\n  mock: {step_deadline: 5}\n")));
  built_in.activate();
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(built_in.step()) << "a built-in backend with a deadline steps as before";
  EXPECT_THROW(DeadlineStepper(nullptr, "x", 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::rig

// The rig's deadlines on every call into a backend, against a plugin that stops returning
// in a chosen entry point and counts every call (tests/rig/stuck_plugin): the rig reports
// the miss by name instead of hanging, never calls that backend again, by any entry point,
// and cleans up around it.
#include "rig/rig.h"
#include "rig/backend_thread.h"
#include "tests/rig/rig_test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <functional>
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
  Rig rig(config_from_text(stuck_rig("backends:\n  stuck: {hang_in: step, hang_after: 3, step_deadline: 0.2}\n")));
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
  Rig rig(config_from_text(stuck_rig("backends:\n  stuck: {hang_after: 0}\n")));
  rig.activate();
  const Status s = rig.step();
  EXPECT_THAT(s.message(), HasSubstr("within its step_deadline of 1 s"));
}

TEST(StepDeadline, ALateStepThatReturnsStaysAnError) {
  // The step returns after 0.4 s, past its 0.1 s deadline: the rig has stopped using the
  // backend, and does not start again because the late step came back.
  Rig rig(config_from_text(stuck_rig("backends:\n  stuck: {hang_after: 1, hang_seconds: 0.4, step_deadline: 0.1}\n")));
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
  CallDeadlines none;
  none.io_s = 0;
  EXPECT_THROW(BackendThread("x", none), std::invalid_argument);
}


// The stuck plugin's counters (its own exported functions, found in the loaded library).
struct StuckCounters {
  long (*calls)() = nullptr;
  long (*calls_at_hang)() = nullptr;
  long (*calls_of)(const char*) = nullptr;
};
StuckCounters stuck_counters() {
  const std::string file = std::string(EYEHAND_STUCK_PLUGIN_DIR) + "/libeyehand_stuck_plugin.so";
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD);  // loaded by a rig already
  if (!handle) throw std::runtime_error("the stuck plugin is not loaded: " + file);
  StuckCounters c;
  c.calls = reinterpret_cast<long (*)()>(dlsym(handle, "eyehand_stuck_plugin_calls"));
  c.calls_at_hang = reinterpret_cast<long (*)()>(dlsym(handle, "eyehand_stuck_plugin_calls_at_hang"));
  c.calls_of = reinterpret_cast<long (*)(const char*)>(dlsym(handle, "eyehand_stuck_plugin_calls_of"));
  dlclose(handle);
  if (!c.calls || !c.calls_at_hang || !c.calls_of) throw std::runtime_error("the stuck plugin lacks its counters");
  return c;
}

// An entry point to hang in, the call of it that hangs, and the deadline that bounds it.
struct Hang {
  std::string entry;
  int after;            // calls of it that return first
  std::string deadline;  // the key set short (0.1 s); the others keep their defaults
};
std::ostream& operator<<(std::ostream& os, const Hang& h) { return os << h.entry; }

// Everything a protocol and the rig do with a rig, each call allowed to fail: configure,
// activate, three ticks of writing, stepping, observing, reading, the clock, the ground
// truth, the target and the backend's info, then deactivate and cleanup. Collects every
// error message.
std::vector<std::string> exercise(Rig& rig) {
  std::vector<std::string> errors;
  auto note = [&](const Status& s) {
    if (!s) errors.push_back(s.message());
  };
  auto guard = [&](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {
      errors.push_back(e.what());
    }
  };
  guard([&] { rig.configure(); });
  if (rig.lifecycle_state() == LifecycleState::kUnconfigured) return errors;  // configuring again would make a new backend
  guard([&] { rig.activate(); });
  for (int t = 0; t < 3; ++t) {
    JointGroup& arm = rig.arm();
    note(arm.write(JointCommand::position(arm.last_command())));
    note(rig.step());
    Observation obs;
    note(rig.observe(obs));
    JointGroupState state;
    note(arm.read(state));
    if (SimClock* clock = rig.clock()) (void)clock->now_ns();
    if (GroundTruth* truth = rig.ground_truth()) {
      Eigen::Isometry3d pose;
      note(truth->link_pose(truth->left_camera_frame(), pose));
      (void)truth->link_names();
      (void)truth->camera_frame("stereo");
    }
    if (TargetPlacer* target = rig.target_placer()) {
      note(target->place(Eigen::Vector3d(0.3, 0.0, 0.5)));
      (void)target->position();
      note(target->hide());
    }
    guard([&] { (void)rig.backend_info_json(); });
  }
  guard([&] { rig.deactivate(); });
  guard([&] { rig.cleanup(); });
  return errors;
}

class EveryEntryPoint : public ::testing::TestWithParam<Hang> {};

// A hang in any entry point is one bounded call that fails naming its deadline; not one
// call of any kind enters the plugin after it.
TEST_P(EveryEntryPoint, NothingIsCalledAfterAMissedDeadline) {
  const Hang& h = GetParam();
  const std::string yaml = "name: stuck\nseed: 7\ntick: 0.04\nplugin_path: [\"" + std::string(EYEHAND_STUCK_PLUGIN_DIR) +
                           "\"]\nbackends:\n  stuck: {hang_in: " + h.entry + ", hang_after: " + std::to_string(h.after) +
                           ", " + h.deadline + ": 0.1}\ncomponents:\n  arm: {backend: stuck}\n"
                           "  stereo: {backend: stuck, width: 32, height: 24, fx: 34.3, fy: 34.3}\n";
  Rig rig(config_from_text(yaml));
  const auto start = std::chrono::steady_clock::now();
  ::testing::internal::CaptureStderr();
  std::vector<std::string> errors = exercise(rig);
  // A destruction that does not return has no caller to report to: the rig says it there.
  errors.push_back(::testing::internal::GetCapturedStderr());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const StuckCounters counters = stuck_counters();
  ASSERT_GT(counters.calls_at_hang(), 0) << h.entry << " was never entered " << h.after + 1 << " times";
  EXPECT_EQ(counters.calls(), counters.calls_at_hang()) << "calls into the plugin after the hang began in " << h.entry;
  EXPECT_EQ(counters.calls_of(h.entry.c_str()), h.after + 1);
  const std::string miss = "did not return within its " + h.deadline + " of 0.1 s";
  EXPECT_TRUE(std::any_of(errors.begin(), errors.end(), [&](const std::string& e) {
    return e.find("backend 'stuck': ") != std::string::npos && e.find(miss) != std::string::npos && e.find("backend 'stuck': backend") == std::string::npos;
  })) << "no error names the backend once and the missed deadline (" << miss << "); first: " << (errors.empty() ? "" : errors.front());
  EXPECT_LT(seconds, 5.0) << "the exercise waits on one missed deadline, not on the hang";
  EXPECT_EQ(rig.lifecycle_state(), LifecycleState::kUnconfigured);
}

INSTANTIATE_TEST_SUITE_P(
    StuckPlugin, EveryEntryPoint,
    ::testing::Values(Hang{"create", 0, "configure_deadline"}, Hang{"make_joint_group", 0, "configure_deadline"},
                      Hang{"make_stereo_camera", 0, "configure_deadline"}, Hang{"clock", 0, "configure_deadline"},
                      Hang{"target_placer", 0, "configure_deadline"}, Hang{"ground_truth", 0, "configure_deadline"},
                      Hang{"left_camera_frame", 0, "configure_deadline"}, Hang{"tick_seconds", 0, "configure_deadline"},
                      Hang{"configure", 0, "configure_deadline"}, Hang{"supports_regions", 0, "configure_deadline"},
                      Hang{"on_rig_activate", 0, "step_deadline"}, Hang{"activate", 1, "step_deadline"},
                      Hang{"step", 1, "step_deadline"}, Hang{"info_json", 1, "step_deadline"},
                      Hang{"on_rig_deactivate", 0, "step_deadline"}, Hang{"deactivate", 0, "step_deadline"},
                      Hang{"cleanup", 0, "step_deadline"}, Hang{"read", 3, "read_deadline"}, Hang{"write", 3, "read_deadline"},
                      Hang{"frame_read", 1, "read_deadline"}, Hang{"now_ns", 1, "read_deadline"},
                      Hang{"link_pose", 1, "read_deadline"}, Hang{"link_names", 0, "read_deadline"},
                      Hang{"camera_frame", 0, "read_deadline"}, Hang{"place", 1, "read_deadline"},
                      Hang{"position", 0, "read_deadline"}, Hang{"hide", 0, "read_deadline"},
                      Hang{"destroy", 0, "configure_deadline"}),
    [](const ::testing::TestParamInfo<Hang>& info) { return info.param.entry; });

}  // namespace
}  // namespace eyehand::rig

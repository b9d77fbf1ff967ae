// Every fault of issue 10 against both serial backends, through their emulators:
// each gives a status in the loop that names the device, never a hang (ctest
// TIMEOUT) or a crash, and the backend recovers where the protocol allows.
#include "rig/rig.h"
#include "tests/rig/device_rigs.h"
#include "tests/rig/rig_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace eyehand::rig::testing {
namespace {

using emulators::EmulatorFaults;
using emulators::SerialEmulator;

struct Tally {
  int good = 0, bad = 0;
  std::vector<std::string> messages;
};

// `ticks` ticks of a slow motion of the group's first joint; statuses of step and read.
Tally run(Rig& rig, const std::string& group, int ticks, double target_offset = 0.0) {
  Tally t;
  JointGroup& g = rig.joint_group(group);
  for (int i = 0; i < ticks; ++i) {
    std::vector<double> q = g.last_command();
    const auto& j = g.spec().joints[0];
    q[0] = std::clamp(0.5 * (j.lower + j.upper) + target_offset + 0.05 * std::sin(0.3 * static_cast<double>(rig.tick())), j.lower, j.upper);
    const Status w = g.write(JointCommand::position(q));
    const Status s = rig.step();
    JointGroupState st;
    const Status r = g.read(st);
    for (const Status* x : {&w, &s, &r}) {
      if (!*x) t.messages.push_back(x->to_string());
    }
    (w && s && r) ? ++t.good : ++t.bad;
  }
  return t;
}

// Ticks until `needed` good ticks in a row, at most `limit`; true when reached.
// `last` keeps the statuses of the last bad tick, for the failure message.
bool recovers(Rig& rig, const std::string& group, int needed, int limit, Tally& last) {
  int streak = 0;
  for (int i = 0; i < limit && streak < needed; ++i) {
    const Tally t = run(rig, group, 1);
    streak = t.bad == 0 ? streak + 1 : 0;
    if (t.bad) last = t;
  }
  return streak >= needed;
}

std::string joined(const Tally& t) {
  std::string s;
  for (const auto& m : t.messages) s += "\n  " + m;
  return s;
}

enum class Device { kPtu, kDynamixel };

struct FaultCase {
  std::string name;
  Device device;
  std::function<void(SerialEmulator&)> inject, clear;
  std::string expect;  // a phrase every fault status of this case contains
  bool recovers = true;
};

std::ostream& operator<<(std::ostream& os, const FaultCase& c) { return os << c.name; }

class DeviceFault : public ::testing::TestWithParam<FaultCase> {
 protected:
  void SetUp() override {
    const FaultCase& c = GetParam();
    if (c.device == Device::kPtu) {
      emu_ = make_test_ptu(115200, 21);
      rig_ = std::make_unique<Rig>(config_from_text(ptu_rig_yaml(emu_->device_path().string(), 115200, 0.4, 0.02)));
      device_ = "PTU on '" + emu_->device_path().string() + "'";
      group_ = "head";
    } else {
      emu_ = make_test_dynamixel_chain(22);
      // rearm: recovery after a power cycle is what these cases test (without it a servo
      // that lost torque stays limp: TorqueAndModes in torque_test.cc).
      rig_ = std::make_unique<Rig>(config_from_text(dynamixel_rig_yaml(emu_->device_path().string(), 0.2, 0.02, ", rearm: true")));
      device_ = "dynamixel bus '" + emu_->device_path().string() + "'";
      group_ = "arm";
    }
    rig_->activate();
  }
  // Deadlines generous enough for a loaded machine; the faults exceed them by far.
  // The rig goes before its emulator; both are RAII, so a failed assertion cleans up too.
  void TearDown() override {
    rig_.reset();
    emu_.reset();
  }
  std::unique_ptr<SerialEmulator> emu_;
  std::unique_ptr<Rig> rig_;
  std::string device_, group_;
};

TEST_P(DeviceFault, GivesAStatusNamingTheDeviceAndRecovers) {
  const FaultCase& c = GetParam();
  // The first ticks after activation settle the emulator's thread and the bus; the
  // healthy baseline is taken after them.
  run(*rig_, group_, 3);
  const Tally healthy = run(*rig_, group_, 5);
  ASSERT_EQ(healthy.bad, 0) << joined(healthy);

  c.inject(*emu_);
  const Tally faulty = run(*rig_, group_, 12);
  ASSERT_GT(faulty.bad, 0) << "the fault went unnoticed";
  for (const auto& m : faulty.messages) {
    EXPECT_NE(m.find(device_), std::string::npos) << "status does not name the device: " << m;
  }
  bool phrase = false;
  for (const auto& m : faulty.messages) phrase |= m.find(c.expect) != std::string::npos;
  EXPECT_TRUE(phrase) << "no status says '" << c.expect << "':" << joined(faulty);

  if (c.clear) c.clear(*emu_);
  if (!c.recovers) return;
  Tally last;
  ASSERT_TRUE(recovers(*rig_, group_, 5, 60, last)) << "no recovery after the fault was cleared:" << joined(last);
  // And the joint follows commands again: it reaches a new target.
  JointGroup& g = rig_->joint_group(group_);
  std::vector<double> q = g.last_command();
  q[0] = std::clamp(q[0] + 0.1, g.spec().joints[0].lower, g.spec().joints[0].upper);
  ASSERT_TRUE(g.write(JointCommand::position(q)));
  JointGroupState st;
  for (int i = 0; i < 50; ++i) {  // 1 s of ticks
    ASSERT_TRUE(rig_->step());
    ASSERT_TRUE(g.read(st));
  }
  EXPECT_NEAR(st.position[0], q[0], 0.01);
}

EmulatorFaults with(std::function<void(EmulatorFaults&)> f) {
  EmulatorFaults x;
  f(x);
  return x;
}

std::vector<FaultCase> fault_cases() {
  std::vector<FaultCase> out;
  const auto clear = [](SerialEmulator& e) { e.set_faults({}); };
  for (Device d : {Device::kPtu, Device::kDynamixel}) {
    const std::string p = d == Device::kPtu ? "ptu_" : "dynamixel_";
    const std::string timeout = d == Device::kPtu ? "no reply" : "did not answer";
    out.push_back({p + "dropped_bytes", d, [](SerialEmulator& e) { e.set_faults(with([](auto& f) { f.drop_probability = 0.3; })); }, clear, ""});
    out.push_back({p + "garbled_bytes", d, [](SerialEmulator& e) { e.set_faults(with([](auto& f) { f.garble_probability = 0.3; })); }, clear, ""});
    out.push_back({p + "late_replies", d, [](SerialEmulator& e) { e.set_faults(with([](auto& f) { f.late_reply_s = 1.0; })); }, clear, timeout});
    out.push_back({p + "no_reply", d, [](SerialEmulator& e) { e.set_faults(with([](auto& f) { f.no_reply = true; })); }, clear, timeout});
    out.push_back({p + "disconnect_and_reconnect", d, [](SerialEmulator& e) { e.disconnect(); }, [](SerialEmulator& e) { e.reconnect(); },
                   d == Device::kPtu ? "disconnected" : "closed"});
  }
  out.push_back({"ptu_power_up_banner_mid_run", Device::kPtu, [](SerialEmulator& e) { e.power_cycle(); }, nullptr, "power-up banner"});
  out.push_back({"ptu_unsolicited_alerts", Device::kPtu, [](SerialEmulator& e) { e.set_faults(with([](auto& f) { f.alert_period_s = 0.05; })); },
                 clear, "limit hit"});
  out.push_back({"dynamixel_power_cycle", Device::kDynamixel, [](SerialEmulator& e) { e.power_cycle(); }, nullptr, "torque off"});
  // A hardware alert latches in the servo until it is rebooted: reported, not cleared.
  out.push_back({"dynamixel_hardware_alert", Device::kDynamixel,
                 [](SerialEmulator& e) { e.set_faults(with([](auto& f) { f.alert_period_s = 0.01; })); }, clear, "hardware alert", false});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Faults, DeviceFault, ::testing::ValuesIn(fault_cases()),
                         [](const auto& info) { return info.param.name; });

TEST(DeviceConfiguration, MissingPortIsAnErrorNamingIt) {
  for (const std::string& yaml : {ptu_rig_yaml("/dev/eyehand_missing_ptu", 9600), dynamixel_rig_yaml("/dev/eyehand_missing_dxl")}) {
    Rig rig(config_from_text(yaml));
    try {
      rig.configure();
      FAIL() << "configured without a device";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("/dev/eyehand_missing_"), std::string::npos) << e.what();
    }
    EXPECT_EQ(rig.lifecycle_state(), LifecycleState::kUnconfigured);
  }
}

// The reply deadline is the rig file's timeout (0.05 s), and the PTU session tries its
// set-up three times: a silent unit fails configure after three deadlines, not sooner
// (it did wait for a reply) and not much later (the margin is for a loaded machine; a
// configure that waited for a reply without a deadline would never return).
TEST(DeviceConfiguration, SilentDeviceFailsConfigureWithinItsDeadline) {
  auto ptu = make_test_ptu(115200);
  ptu->set_faults(with([](auto& f) { f.no_reply = true; }));
  const double timeout_s = 0.05;
  const int attempts = 3;
  Rig rig(config_from_text(ptu_rig_yaml(ptu->device_path().string(), 115200, timeout_s)));
  const auto start = std::chrono::steady_clock::now();
  try {
    rig.configure();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no reply to 'FT '"), std::string::npos) << e.what();
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(elapsed_s, attempts * timeout_s) << "gave up before the deadline";
  EXPECT_LE(elapsed_s, attempts * timeout_s + 1.0) << "the deadline did not bound configure";
}

TEST(DeviceConfiguration, BadJointSectionsNameFileLineAndKey) {
  auto chain = make_test_dynamixel_chain();
  const std::string port = chain->device_path().string();
  const std::string head = "name: x\nbackends:\n  dynamixel: {port: \"" + port + "\"}\ncomponents:\n  arm:\n    backend: dynamixel\n    joints:\n";
  struct Bad {
    std::string joints, key;
  };
  for (const Bad& b : {Bad{"      a: {id: 300}\n", "components.arm.joints.a.id"}, Bad{"      a: {id: 1, sign: 2}\n", "components.arm.joints.a.sign"},
                       Bad{"      a: {id: 1}\n      b: {id: 1}\n", "components.arm.joints.b.id"},
                       Bad{"      a: {id: 1, gear_ratio: 0}\n", "components.arm.joints.a.gear_ratio"},
                       Bad{"      a: {id: 1, speed: 3}\n", "components.arm.joints.a.speed"},
                       Bad{"      a: {id: 1, lower: -9, upper: 9}\n", "components.arm.joints.a.lower"}}) {
    Rig rig(config_from_text(head + b.joints, "lab.yaml"));
    try {
      rig.configure();
      FAIL() << b.joints;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), b.key) << e.what();
      EXPECT_EQ(e.file(), "lab.yaml");
      EXPECT_GT(e.line(), 0);
    }
  }
}

TEST(DeviceConfiguration, JointMappingIsAppliedBothWays) {
  // arm_joint_3 has sign -1 and offset 0.1; arm_joint_4 gear ratio 2.
  auto chain = make_test_dynamixel_chain();
  Rig rig(config_from_text(dynamixel_rig_yaml(chain->device_path().string())));
  rig.activate();
  JointGroupState s;
  ASSERT_TRUE(rig.arm().read(s));
  const double count = 2.0 * 3.14159265358979323846 / 4096.0;
  for (int i = 0; i < 7; ++i) {
    const double motor = 60 * (i + 1 - 5) * count;
    const double expected = i == 2 ? -motor + 0.1 : i == 3 ? motor / 2.0 : motor;
    EXPECT_NEAR(s.position[i], expected, 1e-9) << "joint " << i + 1;
  }
  std::vector<double> q = s.position;
  q[2] = 0.3;  // motor = -(0.3 - 0.1) = -0.2 rad
  q[3] = 0.1;  // motor = 0.2 rad
  ASSERT_TRUE(rig.arm().write(JointCommand::position(q)));
  for (int t = 0; t < 20; ++t) ASSERT_TRUE(rig.step());
  const double m3 = chain->with_model<emulators::DynamixelModel>([](emulators::DynamixelModel& m) { return m.position_counts(3); });
  const double m4 = chain->with_model<emulators::DynamixelModel>([](emulators::DynamixelModel& m) { return m.position_counts(4); });
  EXPECT_NEAR((m3 - 2048) * count, -0.2, count);
  EXPECT_NEAR((m4 - 2048) * count, 0.2, count);
}

}  // namespace
}  // namespace eyehand::rig::testing

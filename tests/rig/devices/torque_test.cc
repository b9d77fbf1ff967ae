// Never drop the arm: what the backends write to the servos, read from the emulator's own
// log of every control-table write. Opening and closing a rig write nothing that releases
// or moves a servo, activation sets each goal to where the servo stands before its torque,
// a servo already in its mode is not rewritten, a servo that lost torque is not re-armed
// unasked, and a stop halts the PTU and holds the servos.
#include "rig/backends/dynamixel/dynamixel_protocol.h"
#include "rig/rig.h"
#include "tests/rig/device_rigs.h"
#include "tests/rig/rig_test_support.h"

#include <gtest/gtest.h>

#include <thread>

namespace eyehand::rig::testing {
namespace {

using emulators::DynamixelModel;
using emulators::DynamixelServoConfig;
using emulators::DynamixelWrite;
namespace x = emulators::dxl_wire::xm430;

std::vector<DynamixelWrite> writes(emulators::SerialEmulator& e) {
  return e.with_model<DynamixelModel>([](DynamixelModel& m) { return m.writes(); });
}
// Writes of `value` to one-byte `address`, also inside a longer write.
int count(const std::vector<DynamixelWrite>& log, std::uint16_t address, int value = -1) {
  int n = 0;
  for (const auto& w : log) {
    if (w.address <= address && address < w.address + w.data.size() && (value < 0 || w.data[address - w.address] == value)) ++n;
  }
  return n;
}

TEST(TorqueAndModes, OpeningReadingAndClosingWriteNothingToTheServos) {
  auto chain = make_test_dynamixel_chain();
  {
    Rig rig(config_from_text(dynamixel_rig_yaml(chain->device_path().string())));
    rig.configure();  // what probe and info do
    JointGroupState s;
    ASSERT_TRUE(rig.arm().read(s));
    rig.cleanup();
  }
  EXPECT_TRUE(writes(*chain).empty()) << writes(*chain).size() << " writes, the first to address " << writes(*chain)[0].address;
}

TEST(TorqueAndModes, ActivationSetsEachGoalToWhereItStandsThenTorqueAndDeactivationHolds) {
  auto chain = make_test_dynamixel_chain();
  {
    Rig rig(config_from_text(dynamixel_rig_yaml(chain->device_path().string())));
    rig.activate();
    for (int t = 0; t < 3; ++t) ASSERT_TRUE(rig.step());
    rig.deactivate();
    rig.cleanup();
  }
  const auto log = writes(*chain);
  EXPECT_EQ(count(log, x::kTorqueEnable, 0), 0) << "torque off written: the arm would fall";
  EXPECT_EQ(count(log, x::kOperatingMode), 0) << "the mode was rewritten though the servos are in position mode";
  for (std::uint8_t id = 1; id <= 9; ++id) {
    const bool holding = chain->with_model<DynamixelModel>([&](DynamixelModel& m) { return m.torque_enabled(id); });
    EXPECT_TRUE(holding) << "servo " << int(id) << " released at exit";
    // The first goal it got is where it stood, and it came before its torque.
    std::size_t goal_at = log.size(), torque_at = log.size();
    for (std::size_t k = 0; k < log.size(); ++k) {
      if (log[k].id != id) continue;
      if (goal_at == log.size() && log[k].address == x::kGoalPosition) goal_at = k;
      if (torque_at == log.size() && log[k].address == x::kTorqueEnable) torque_at = k;
    }
    ASSERT_LT(goal_at, log.size()) << int(id);
    ASSERT_LT(torque_at, log.size()) << int(id);
    EXPECT_LT(goal_at, torque_at) << "servo " << int(id) << " got torque before a goal";
    const auto& g = log[goal_at].data;
    const std::int32_t goal = g[0] | (g[1] << 8) | (g[2] << 16) | (g[3] << 24);
    EXPECT_EQ(goal, 2048 + 60 * (id - 5)) << "servo " << int(id) << " was sent somewhere else than where it stood";
  }
}

TEST(TorqueAndModes, ReleaseTrueLetsGoAtTheEnd) {
  auto chain = make_test_dynamixel_chain();
  {
    Rig rig(config_from_text(dynamixel_rig_yaml(chain->device_path().string(), 0.05, 0.04, ", release: true")));
    rig.activate();
    rig.cleanup();
  }
  for (std::uint8_t id = 1; id <= 9; ++id)
    EXPECT_FALSE(chain->with_model<DynamixelModel>([&](DynamixelModel& m) { return m.torque_enabled(id); })) << int(id);
}

TEST(TorqueAndModes, AnotherModeIsWrittenWithTorqueOffAndRefusedWithTorqueOn) {
  std::vector<DynamixelServoConfig> servos;
  for (std::uint8_t id = 1; id <= 9; ++id) {
    DynamixelServoConfig c;
    c.id = id;
    c.return_delay = 0;
    if (id == 2) c.operating_mode = 1;  // left in velocity mode by another program
    servos.push_back(c);
  }
  auto chain = emulators::make_dynamixel_emulator(servos, {1000000, 1, {}});
  {
    Rig rig(config_from_text(dynamixel_rig_yaml(chain->device_path().string())));
    rig.configure();
    const std::string info = rig.backend_info_json();
    EXPECT_NE(info.find("servo ID 2 (arm_joint_2) is in operating mode 1 (velocity)"), std::string::npos) << info;
    rig.activate();
    rig.cleanup();
  }
  const auto log = writes(*chain);
  EXPECT_EQ(count(log, x::kOperatingMode), 1) << "exactly the one servo in another mode";
  EXPECT_EQ(chain->with_model<DynamixelModel>([](DynamixelModel& m) { return m.operating_mode(2); }), 3);
  // Another program puts it back in velocity mode and leaves its torque on: switching it
  // would need torque off, which would let the joint fall; activation refuses instead.
  chain->with_model<DynamixelModel>([](DynamixelModel& m) {
    namespace d = rig::dynamixel;
    const std::uint8_t off[] = {0}, velocity[] = {1}, on[] = {1};
    for (const d::Packet& p : {d::write(2, d::kTorqueEnable, off), d::write(2, d::kOperatingMode, velocity), d::write(2, d::kTorqueEnable, on)}) {
      const d::Bytes b = d::encode(p);
      m.receive(std::string(b.begin(), b.end()), 0.0, 1000000);
    }
  });
  Rig other(config_from_text(dynamixel_rig_yaml(chain->device_path().string())));
  try {
    other.activate();
    FAIL() << "the mode of a servo holding with torque was changed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("servo ID 2 (arm_joint_2) is in operating mode 1 (velocity) with its torque on"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(chain->with_model<DynamixelModel>([](DynamixelModel& m) { return m.torque_enabled(2); })) << "it was released";
}

TEST(TorqueAndModes, APowerCycledServoIsNotRearmedWithoutConfirmation) {
  for (bool rearm : {false, true}) {
    auto chain = make_test_dynamixel_chain();
    Rig rig(config_from_text(dynamixel_rig_yaml(chain->device_path().string(), 0.05, 0.04, rearm ? ", rearm: true" : "")));
    rig.activate();
    for (int t = 0; t < 3; ++t) ASSERT_TRUE(rig.step());
    chain->power_cycle();  // a lab's e-stop cut the motors' power, and it came back
    std::string said;
    for (int t = 0; t < 5; ++t) {
      const Status s = rig.step();
      if (!s) said += s.message() + "\n";
    }
    const bool on = chain->with_model<DynamixelModel>([](DynamixelModel& m) { return m.torque_enabled(1); });
    if (rearm) {
      EXPECT_TRUE(on) << "rearm: true re-arms";
      EXPECT_NE(said.find("re-armed holding where it is"), std::string::npos) << said;
    } else {
      EXPECT_FALSE(on) << "re-armed without confirmation";
      EXPECT_NE(said.find("not re-armed"), std::string::npos) << said;
      const auto log = writes(*chain);
      EXPECT_EQ(count(log, x::kTorqueEnable, 1), 9) << "torque was enabled again after the power cycle";
    }
  }
}

TEST(Gripper, CurrentBasedPositionHoldsAnObjectWithoutAnOverload) {
  // Two fingers close on an object 100 counts inside their travel. In position mode the
  // servo pushes with all it has and latches an overload; with a goal current it holds.
  for (bool current_based : {true, false}) {
    std::vector<DynamixelServoConfig> servos;
    for (std::uint8_t id = 8; id <= 9; ++id) {
      DynamixelServoConfig c;
      c.id = id;
      c.return_delay = 0;
      c.initial_position = 2548;
      c.object_at = 2448;
      c.overload_after_s = 0.2;
      servos.push_back(c);
    }
    auto chain = emulators::make_dynamixel_emulator(servos, {1000000, 1, {}});
    const std::string current = current_based ? ", goal_current: 0.4" : "";
    Rig rig(config_from_text("name: g\ntick: 0.02\nbackends:\n  dynamixel: {port: \"" + chain->device_path().string() +
                             "\"}\ncomponents:\n  gripper:\n    backend: dynamixel\n    joints:\n"
                             "      left: {id: 8, max_velocity: 4" + current + "}\n      right: {id: 9, max_velocity: 4" + current + "}\n"));
    rig.activate();
    JointGroup& g = rig.gripper();
    ASSERT_TRUE(g.write(JointCommand::position({0.0, 0.0})));  // closed: 500 counts in, past the object
    std::string said;
    for (int t = 0; t < 25; ++t) {  // 0.5 s
      const Status s = rig.step();
      if (!s) said += s.message() + "\n";
    }
    const auto [error, amps, torque] = chain->with_model<DynamixelModel>([](DynamixelModel& m) {
      return std::tuple{m.hardware_error(8), m.present_current_a(8), m.torque_enabled(8)};
    });
    if (current_based) {
      EXPECT_EQ(error, 0) << said;
      EXPECT_TRUE(torque);
      EXPECT_NEAR(std::abs(amps), 0.4, 0.003) << "pushes with its goal current";
      EXPECT_EQ(said, "");
      EXPECT_EQ(chain->with_model<DynamixelModel>([](DynamixelModel& m) { return m.operating_mode(8); }), 5);
      JointGroupState s;
      ASSERT_TRUE(g.read(s));
      EXPECT_NEAR(s.position[0], (2448 - 2048) * 2 * 3.14159265358979 / 4096, 1e-6) << "held at the object";
    } else {
      EXPECT_EQ(error, 0x20) << "position mode against an object: an overload";
      EXPECT_NE(said.find("overload"), std::string::npos) << said;
    }
  }
}

TEST(Stop, ARequestedStopHaltsThePtuAndHoldsTheServosWithinATick) {
  auto chain = make_test_dynamixel_chain();
  auto ptu = make_test_ptu(115200);
  const std::string yaml = "name: both\ntick: 0.04\nbackends:\n  dynamixel: {port: \"" + chain->device_path().string() +
                           "\"}\n  ptu: {port: \"" + ptu->device_path().string() +
                           "\", baud: 115200}\ncomponents:\n  arm:\n    backend: dynamixel\n    joints:\n"
                           "      a1: {id: 1, max_velocity: 2}\n  head:\n    backend: ptu\n    joints:\n      pan: {}\n      tilt: {}\n";
  Rig rig(config_from_text(yaml));
  rig.activate();
  ASSERT_TRUE(rig.arm().write(JointCommand::position({1.0})));
  ASSERT_TRUE(rig.head().write(JointCommand::position({0.5, 0.2})));
  for (int t = 0; t < 5; ++t) ASSERT_TRUE(rig.step());
  // Asked from another thread, as the signal watcher does, while the loop steps.
  std::thread([&] { EXPECT_TRUE(rig.request_stop("SIGINT (Ctrl-C)")); }).join();
  const auto asked = std::chrono::steady_clock::now();
  const Status s = rig.step();
  const double after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  EXPECT_EQ(s.code(), StatusCode::kEmergencyStop) << s;
  EXPECT_NE(s.message().find("SIGINT"), std::string::npos) << s;
  EXPECT_LT(after_s, 2 * 0.04 + 0.2) << "the stop took longer than two ticks (with a margin for a loaded machine)";
  const auto commands = ptu->with_model<emulators::PtuModel>([](auto& m) { return m.commands(); });
  ASSERT_FALSE(commands.empty());
  bool halted = false;
  for (const auto& c : commands) halted |= c.text == "H";
  EXPECT_TRUE(halted) << "the PTU got no H";
  // The servo holds where it was measured: its goal is its position (within a tick's motion).
  const auto [goal, at] = chain->with_model<DynamixelModel>([](DynamixelModel& m) { return std::pair{m.goal_position(1), m.position_counts(1)}; });
  EXPECT_NEAR(goal, at, 2.0 * 0.04 / (2 * 3.14159265358979 / 4096) + 1);
  EXPECT_TRUE(chain->with_model<DynamixelModel>([](DynamixelModel& m) { return m.torque_enabled(1); })) << "a stop holds, not releases";
  // A second signal lets go at once.
  rig.release_now();
  bool off = false;
  for (int i = 0; i < 100 && !off; ++i) {  // the emulator reads what was sent on its own thread
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    off = !chain->with_model<DynamixelModel>([](DynamixelModel& m) { return m.torque_enabled(1); });
  }
  EXPECT_TRUE(off) << "release_now left the servo's torque on";
}

}  // namespace
}  // namespace eyehand::rig::testing

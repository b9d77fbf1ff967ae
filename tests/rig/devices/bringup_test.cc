// Day one on a serial port: finding the devices (scan), the port's own problems (lock,
// permissions, a USB adapter's latency timer) and the settings that cost a tick, each
// named with its fix.
#include "rig/backends/dynamixel/dynamixel_protocol.h"
#include "rig/backends/ptu/ptu_protocol.h"
#include "rig/bringup/scan.h"
#include "rig/rig.h"
#include "rig/serial/port_checks.h"
#include "rig/serial/serial_port.h"
#include "tests/rig/device_rigs.h"
#include "tests/rig/rig_test_support.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace eyehand::rig::testing {
namespace {

using emulators::DynamixelServoConfig;

DynamixelServoConfig servo(std::uint8_t id, unsigned baud) {
  DynamixelServoConfig c;
  c.id = id;
  c.baud = baud;
  c.return_delay = 0;
  return c;
}

TEST(Scan, FindsEveryServoAtItsOwnBaudRateAndThePtuAtItsRate) {
  // A bus as a lab has it on day one: two servos set to 1 Mbps, one fresh from the
  // factory at 57600 (and, like all of them, ID 1 out of the box: here 3), another at 115200.
  auto chain = emulators::make_dynamixel_emulator({servo(1, 1000000), servo(2, 1000000), servo(3, 57600), servo(7, 115200)},
                                                  {1000000, 1, {}});
  bringup::ScanOptions o;
  o.port = chain->device_path().string();
  o.quiet_s = 0.03;
  const std::vector<unsigned> ptu_bauds = o.ptu_bauds, dynamixel_bauds = o.dynamixel_bauds;
  o.ptu_bauds = {};  // the PTU's rates are tried on the PTUs below (time: each rate waits)
  const bringup::ScanResult r = bringup::scan_port(o);
  std::vector<std::pair<int, unsigned>> found;
  for (const auto& s : r.servos) found.emplace_back(s.id, s.baud);
  const std::vector<std::pair<int, unsigned>> want{{3, 57600}, {1, 1000000}, {2, 1000000}, {7, 115200}};
  EXPECT_EQ(found, want);
  for (const auto& s : r.servos) EXPECT_EQ(bringup::dynamixel_model_name(s.model_number), "XM430-W350");
  EXPECT_TRUE(r.ptus.empty());

  for (unsigned baud : {9600u, 115200u}) {
    emulators::PtuConfig pc;
    pc.baud = baud;
    auto ptu = emulators::make_ptu_emulator(pc, {baud, 1, {}});
    o.port = ptu->device_path().string();
    o.ptu_bauds = ptu_bauds;
    o.dynamixel_bauds = {1000000};  // a PING the unit must take in its stride
    const bringup::ScanResult p = bringup::scan_port(o);
    ASSERT_EQ(p.ptus.size(), 1u) << baud;
    EXPECT_EQ(p.ptus[0].baud, baud);
    EXPECT_NE(p.ptus[0].version.find("Pan-Tilt Controller"), std::string::npos) << p.ptus[0].version;
    EXPECT_TRUE(p.servos.empty());
  }
}

TEST(PortChecks, ALatencyTimerOf16MsIsAWarningNamingTheFix) {
  auto ptu = make_test_ptu(115200);
  const std::filesystem::path device = std::filesystem::canonical(ptu->device_path());
  eyehand::testing::TempDir sys("fake_sysfs");
  const auto dir = sys.path() / "bus" / "usb-serial" / "devices" / device.filename();
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "latency_timer") << "16\n";
  const serial::PortReport r = serial::check_port(ptu->device_path().string(), sys.path());
  ASSERT_TRUE(r.latency_timer_ms);
  EXPECT_EQ(*r.latency_timer_ms, 16);
  ASSERT_TRUE(r.has_warnings());
  bool named = false;
  for (const auto& f : r.findings) named |= f.message.find("latency timer is 16 ms") != std::string::npos &&
                                             f.message.find("echo 1 | sudo tee") != std::string::npos;
  EXPECT_TRUE(named);
  std::ofstream(dir / "latency_timer") << "1\n";
  EXPECT_FALSE(serial::check_port(ptu->device_path().string(), sys.path()).has_warnings());
  const serial::PortReport missing = serial::check_port("/dev/eyehand_no_such_port", sys.path());
  ASSERT_TRUE(missing.has_warnings());
  EXPECT_NE(missing.findings[0].message.find("/dev/serial/by-id"), std::string::npos) << missing.findings[0].message;
}

TEST(PortLock, ASecondOpenOfAPortInUseIsRefusedNamingIt) {
  auto ptu = make_test_ptu(115200);
  serial::SerialPort first(ptu->device_path().string(), 115200);
  try {
    serial::SerialPort second(ptu->device_path().string(), 115200);
    FAIL() << "the port was opened twice";
  } catch (const serial::SerialError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another program"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(ptu->device_path().string()), std::string::npos) << e.what();
  }
  first.close();
  EXPECT_NO_THROW(serial::SerialPort(ptu->device_path().string(), 115200)) << "closing releases the lock";
}

TEST(TickBudget, FactorySettingsOnAU2d2CostMoreThanATick) {
  // Nine servos at 1 Mbps, the factory's 500 us return delay, an FTDI latency timer of
  // 16 ms: counted by hand, a SYNC WRITE of goals (14 + 9 x 5 = 59 bytes), two SYNC READs
  // (23 bytes each) and their 9 x 19 + 9 x 18 = 333 reply bytes are 438 bytes = 4.38 ms,
  // the return delays 2 x 9 x 0.5 = 9 ms, the latency timer 2 x 16 = 32 ms: 45.38 ms.
  EXPECT_NEAR(dynamixel::tick_bus_seconds(9, 1000000, 500e-6, 16e-3), 45.38e-3, 1e-6);
  EXPECT_LT(dynamixel::tick_bus_seconds(9, 1000000, 0, 1e-3), 0.0066) << "set up as docs/hardware.md says";
  // The PTU's 45 bytes a tick (a goal for both axes and a position query, with replies):
  // 46.9 ms at 9600, more than the 40 ms tick; 3.9 ms at 115200.
  EXPECT_NEAR(ptu::tick_wire_seconds(9600, 0), 45 * 10 / 9600.0, 1e-9);
  EXPECT_GT(ptu::tick_wire_seconds(9600, 0), 0.040);
  EXPECT_LT(ptu::tick_wire_seconds(115200, 0), 0.005);
}

TEST(TickBudget, APtuAt9600BaudGetsAWarningAndOneAt115200None) {
  for (unsigned baud : {9600u, 115200u}) {
    auto ptu = make_test_ptu(baud);
    Rig rig(config_from_text(ptu_rig_yaml(ptu->device_path().string(), baud)));
    rig.configure();
    const auto info = nlohmann::json::parse(rig.backend_info_json())["ptu"];
    const std::string warnings = info["warnings"].dump();
    if (baud == 9600) {
      EXPECT_NE(warnings.find("longer than the 40.0"), std::string::npos) << warnings;
      EXPECT_NE(warnings.find("@(115200,0,T)"), std::string::npos) << warnings;
    } else {
      EXPECT_EQ(info["warnings"].size(), 0u) << warnings;
    }
  }
}

TEST(StatusReturnLevel, AServoAtLevelOneGetsItsOwnMessageAndStillWorks) {
  std::vector<DynamixelServoConfig> servos;
  for (std::uint8_t id = 1; id <= 7; ++id) {
    DynamixelServoConfig c = servo(id, 1000000);
    c.initial_position = 2048 + 60 * (id - 5);
    if (id == 3) c.status_return_level = 1;  // answers PING and READ, never a WRITE
    servos.push_back(c);
  }
  servos.push_back(servo(8, 1000000));
  servos.push_back(servo(9, 1000000));
  auto chain = emulators::make_dynamixel_emulator(servos, {1000000, 1, {}});
  Rig rig(config_from_text(dynamixel_rig_yaml(chain->device_path().string())));
  rig.configure();
  const std::string warnings = nlohmann::json::parse(rig.backend_info_json())["dynamixel"]["warnings"].dump();
  EXPECT_NE(warnings.find("servo ID 3 (arm_joint_3) has Status Return Level 1"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("did not answer"), std::string::npos) << warnings;
  rig.activate();  // its writes go out unconfirmed: no "did not answer"
  EXPECT_TRUE(chain->with_model<emulators::DynamixelModel>([](auto& m) { return m.torque_enabled(3); }));
  for (int t = 0; t < 3; ++t) EXPECT_TRUE(rig.step());
  rig.cleanup();
}

TEST(StatusReturnLevel, AServoAtLevelZeroIsNamedAsAnsweringPingOnly) {
  DynamixelServoConfig c = servo(1, 1000000);
  c.status_return_level = 0;
  auto chain = emulators::make_dynamixel_emulator({c}, {1000000, 1, {}});
  Rig rig(config_from_text("name: x\nbackends:\n  dynamixel: {port: \"" + chain->device_path().string() +
                           "\", timeout: 0.02}\ncomponents:\n  arm:\n    backend: dynamixel\n    joints:\n      j: {id: 1}\n"));
  try {
    rig.configure();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("answers PING but not READ: its Status Return Level (address 68) is 0"), std::string::npos)
        << e.what();
  }
}

TEST(ReturnDelay, TheFactorysFiveHundredMicrosecondsIsAWarning) {
  DynamixelServoConfig c;  // factory: 250 x 2 us
  auto chain = emulators::make_dynamixel_emulator({c}, {1000000, 1, {}});
  Rig rig(config_from_text("name: x\nbackends:\n  dynamixel: {port: \"" + chain->device_path().string() +
                           "\"}\ncomponents:\n  arm:\n    backend: dynamixel\n    joints:\n      j: {id: 1}\n"));
  rig.configure();
  const std::string warnings = nlohmann::json::parse(rig.backend_info_json())["dynamixel"]["warnings"].dump();
  EXPECT_NE(warnings.find("waits 500 us before every reply"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("set address 9 to 0"), std::string::npos) << warnings;
}

}  // namespace
}  // namespace eyehand::rig::testing

// The emulators answer as the devices do: checked with raw bytes through a serial
// port, against the protocols' documents, not through the backends.
#include "rig/backends/dynamixel/dynamixel_protocol.h"
#include "rig/backends/ptu/ptu_protocol.h"
#include "rig/emulators/dynamixel_emulator.h"
#include "rig/emulators/ptu_emulator.h"
#include "rig/serial/serial_port.h"

#include <gtest/gtest.h>

#include <thread>

namespace eyehand::rig::emulators {
namespace {

using namespace std::chrono_literals;
using serial::Clock;

std::string exchange(serial::SerialPort& port, const std::string& text, std::size_t lines) {
  EXPECT_EQ(port.write_all(text, Clock::now() + 1s), serial::IoResult::kOk);
  std::vector<std::uint8_t> got;
  const auto deadline = Clock::now() + 3s;
  auto count = [&] { return static_cast<std::size_t>(std::count(got.begin(), got.end(), '\n')); };
  while (count() < lines && port.read_some(got, deadline) == serial::IoResult::kOk) {
  }
  return std::string(got.begin(), got.end());
}

TEST(PtuEmulator, SetUpAsTheRosDriverDoesThenMovesAtTheConfiguredSpeed) {
  auto emu = make_ptu_emulator(PtuConfig{}, {115200, 1, {}});
  serial::SerialPort port(emu->device_path().string(), 115200);
  EXPECT_EQ(exchange(port, "FT ", 1), "FT *\r\n") << "echo is on after power-up";
  EXPECT_EQ(exchange(port, "ED ", 1), "ED *\r\n");
  EXPECT_EQ(exchange(port, "CI ", 1), "*\r\n");
  EXPECT_EQ(exchange(port, "PR ", 1), "* 185.1428\r\n");
  EXPECT_EQ(exchange(port, "PX TN ", 2), "* 3090\r\n* -907\r\n");
  EXPECT_EQ(exchange(port, "PP4000 ", 1), "! Maximum allowable Pan position is 3090\r\n");
  EXPECT_EQ(exchange(port, "PS500 PA100000 PP500 ", 3), "*\r\n*\r\n*\r\n");
  // 500 counts at 500 counts/s: about a second; half-way after ~0.5 s.
  std::this_thread::sleep_for(400ms);
  const std::string mid = exchange(port, "PP ", 1);
  ptu::ReplyReader r;
  r.feed(mid);
  const auto v = ptu::reply_number(*r.next());
  ASSERT_TRUE(v);
  EXPECT_GT(*v, 100);
  EXPECT_LT(*v, 450);
  std::this_thread::sleep_for(900ms);
  EXPECT_EQ(exchange(port, "PP ", 1), "* 500\r\n");
}

TEST(PtuEmulator, WireTimeFollowsTheBaudRate) {
  // 9600 baud: "PP " and "* 0\r\n" are 8 bytes, 8.3 ms on the wire; the reply
  // cannot come sooner. (An order, not a timing bound: the emulator must not be faster.)
  auto emu = make_ptu_emulator(PtuConfig{}, {9600, 1, {}});
  serial::SerialPort port(emu->device_path().string(), 9600);
  exchange(port, "ED ", 1);
  const auto t0 = Clock::now();
  exchange(port, "PP ", 1);
  EXPECT_GE(Clock::now() - t0, 8ms);
}

TEST(DynamixelEmulator, AnswersPingReadAndSyncRead) {
  auto emu = make_dynamixel_emulator({{1, 1020, 45, 1000}, {2, 1020, 45, 3000}}, {1000000, 1, {}});
  serial::SerialPort port(emu->device_path().string(), 1000000);
  auto ask = [&](const dynamixel::Packet& p, int replies) {
    EXPECT_EQ(port.write_all(dynamixel::encode(p), Clock::now() + 1s), serial::IoResult::kOk);
    dynamixel::PacketReader r;
    std::vector<dynamixel::Packet> out;
    std::vector<std::uint8_t> got;
    const auto deadline = Clock::now() + 2s;
    while (static_cast<int>(out.size()) < replies) {
      dynamixel::Packet q;
      if (r.next(q) == dynamixel::ParseResult::kPacket) {
        out.push_back(q);
        continue;
      }
      got.clear();
      if (port.read_some(got, deadline) != serial::IoResult::kOk) break;
      r.feed(got);
    }
    return out;
  };
  auto pong = ask(dynamixel::ping(2), 1);
  ASSERT_EQ(pong.size(), 1u);
  EXPECT_EQ(pong[0].id, 2);
  EXPECT_EQ(pong[0].params, (dynamixel::Bytes{0, 0xFC, 0x03, 45})) << "error 0, model 1020, firmware 45";
  const std::uint8_t ids[] = {1, 2};
  auto pos = ask(dynamixel::sync_read(dynamixel::kPresentPosition, 4, ids), 2);
  ASSERT_EQ(pos.size(), 2u);
  EXPECT_EQ(dynamixel::get_u32(pos[0].params, 1), 1000u);
  EXPECT_EQ(dynamixel::get_u32(pos[1].params, 1), 3000u);
  // Goal without torque: nothing moves; with torque it gets there.
  dynamixel::Bytes goal;
  dynamixel::put_u32(goal, 1100);
  ASSERT_EQ(ask(dynamixel::write(1, dynamixel::kGoalPosition, goal), 1).size(), 1u);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(emu->with_model<DynamixelModel>([](DynamixelModel& m) { return m.position_counts(1); }), 1000.0);
  const std::uint8_t on[] = {1};
  ASSERT_EQ(ask(dynamixel::write(1, dynamixel::kTorqueEnable, on), 1).size(), 1u);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(emu->with_model<DynamixelModel>([](DynamixelModel& m) { return m.position_counts(1); }), 1100.0);
  // Out-of-range goal: data limit error in the status packet.
  dynamixel::Bytes far;
  dynamixel::put_u32(far, 5000);
  auto refused = ask(dynamixel::write(1, dynamixel::kGoalPosition, far), 1);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].params[0], 6);
}

// Unplugged, the device's path is gone (as /dev/ttyUSB0 goes with its cable); plugged back,
// it names a new, working pty. A path left behind would name a pty number the kernel gives
// to the next pty opened on the machine, another process's device.
TEST(SerialEmulator, UnpluggedDevicePathIsGoneUntilReconnected) {
  auto emu = make_ptu_emulator(PtuConfig{}, {115200, 1, {}});
  const std::filesystem::path path = emu->device_path();
  ASSERT_TRUE(std::filesystem::exists(path));
  emu->disconnect();
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(path))) << path;
  EXPECT_THROW(serial::SerialPort(path.string(), 115200), std::runtime_error);
  emu->reconnect();
  ASSERT_TRUE(std::filesystem::exists(path));
  serial::SerialPort port(path.string(), 115200);
  EXPECT_NE(exchange(port, "PP ", 1).find("*"), std::string::npos) << "the reconnected device answers";
}

}  // namespace
}  // namespace eyehand::rig::emulators

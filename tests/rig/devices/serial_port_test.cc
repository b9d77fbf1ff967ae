// The serial port layer on a real pseudo-terminal: bytes both ways, deadlines,
// an unplugged cable, reopening, and refusals that name the path or the rate.
#include "rig/emulators/pseudo_terminal.h"
#include "rig/serial/serial_port.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <memory>
#include <poll.h>
#include <unistd.h>

namespace eyehand::rig::serial {
namespace {

using emulators::PseudoTerminal;
using namespace std::chrono_literals;

std::string read_master(int fd, std::size_t n) {
  std::string out;
  while (out.size() < n) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 2000) <= 0) break;
    char b[64];
    const ssize_t k = ::read(fd, b, sizeof b);
    if (k <= 0) break;
    out.append(b, static_cast<std::size_t>(k));
  }
  return out;
}

TEST(SerialPort, BytesGoBothWays) {
  PseudoTerminal pty;
  SerialPort port(pty.slave_path(), 115200);
  ASSERT_EQ(port.write_all(std::string("PP \r"), Clock::now() + 1s), IoResult::kOk);
  EXPECT_EQ(read_master(pty.master(), 4), "PP \r") << "raw mode: no CR translation";
  ASSERT_EQ(::write(pty.master(), "* 12\r\n", 6), 6);
  std::vector<std::uint8_t> got;
  while (got.size() < 6) ASSERT_EQ(port.read_some(got, Clock::now() + 1s), IoResult::kOk);
  EXPECT_EQ(std::string(got.begin(), got.end()), "* 12\r\n");
}

TEST(SerialPort, SilentDeviceIsATimeoutNotAHang) {
  PseudoTerminal pty;
  SerialPort port(pty.slave_path(), 9600);
  std::vector<std::uint8_t> got;
  EXPECT_EQ(port.read_some(got, Clock::now() + 50ms), IoResult::kTimeout);
  EXPECT_TRUE(got.empty());
  // The port still works after a timeout.
  ASSERT_EQ(::write(pty.master(), "x", 1), 1);
  EXPECT_EQ(port.read_some(got, Clock::now() + 1s), IoResult::kOk);
}

TEST(SerialPort, UnpluggedCableIsClosedAndReopenFindsTheNewDevice) {
  auto pty = std::make_unique<PseudoTerminal>();
  const std::filesystem::path tty_link = std::filesystem::temp_directory_path() / ("eyehand_serial_test_" + std::to_string(::getpid()));
  std::filesystem::remove(tty_link);
  std::filesystem::create_symlink(pty->slave_path(), tty_link);
  SerialPort port(tty_link.string(), 57600);
  pty.reset();  // unplug
  std::vector<std::uint8_t> got;
  EXPECT_EQ(port.read_some(got, Clock::now() + 1s), IoResult::kClosed);
  EXPECT_THROW(port.reopen(), SerialError) << "the link points at a device that is gone";
  EXPECT_FALSE(port.is_open());
  pty = std::make_unique<PseudoTerminal>();
  std::filesystem::remove(tty_link);
  std::filesystem::create_symlink(pty->slave_path(), tty_link);
  port.reopen();
  ASSERT_EQ(::write(pty->master(), "ok", 2), 2);
  EXPECT_EQ(port.read_some(got, Clock::now() + 1s), IoResult::kOk);
  std::filesystem::remove(tty_link);
}

TEST(SerialPort, MissingDeviceIsAnErrorNamingThePath) {
  try {
    SerialPort port("/dev/eyehand_no_such_tty", 9600);
    FAIL() << "opened a missing device";
  } catch (const SerialError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/eyehand_no_such_tty"), std::string::npos) << e.what();
  }
}

TEST(SerialPort, NonStandardBaudIsRefusedNamingTheRate) {
  PseudoTerminal pty;
  try {
    SerialPort port(pty.slave_path(), 12345);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("12345"), std::string::npos) << e.what();
  }
  for (unsigned b : {9600u, 115200u, 1000000u}) EXPECT_NO_THROW(SerialPort(pty.slave_path(), b)) << b;
}

TEST(SerialPort, NotATerminalIsRefused) {
  EXPECT_THROW(SerialPort("/dev/null", 9600), SerialError);
}

}  // namespace
}  // namespace eyehand::rig::serial

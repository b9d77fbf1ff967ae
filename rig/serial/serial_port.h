// A serial port opened by path: raw 8N1, a standard baud rate, and a deadline on
// every read and write, so that a device that stops answering is a returned result
// and never a hang.
//
// Built on Asio's serial_port (Debian's libasio-dev, header-only): it already does
// the raw termios set-up, the baud-rate table (B9600 ... B4000000) and the
// descriptor bookkeeping, and its reactor gives the poll()-style deadline for free
// (an asynchronous read raced against io_context::run_until). libserial's blocking
// Read(timeout) would also fit, but it is one more shared library and throws on
// every timeout, which is the normal case in a control loop.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::rig::serial {

using Clock = std::chrono::steady_clock;

// A port that cannot be opened or configured; what() names the path and the reason.
class SerialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The standard rates this layer accepts (termios B* constants), in bit/s.
const std::vector<unsigned>& standard_baud_rates();
// Throws std::invalid_argument naming the rate and listing the accepted ones.
void check_baud_rate(unsigned baud);

enum class IoResult {
  kOk,       // at least one byte (read) or every byte (write) went through
  kTimeout,  // the deadline passed first
  kClosed,   // the device went away (EOF, EIO: an unplugged cable) or the port is closed
};
const char* io_result_name(IoResult r);

class SerialPort {
 public:
  // Opens `path` at `baud` bit/s, raw 8N1, no flow control, and locks it for this port
  // alone (flock, TIOCEXCL). Throws SerialError naming the path (missing device,
  // permission, not a tty, in use by another program) and
  // std::invalid_argument for a baud rate that is not standard.
  SerialPort(std::string path, unsigned baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  const std::string& path() const { return path_; }
  unsigned baud() const { return baud_; }
  bool is_open() const;

  // Closes and opens the path again (a device that was unplugged and came back,
  // possibly behind the same symlink). Throws SerialError; the port is then closed.
  void reopen();
  void close();

  // Writes every byte before `deadline`.
  IoResult write_all(std::span<const std::uint8_t> bytes, Clock::time_point deadline);
  IoResult write_all(const std::string& text, Clock::time_point deadline);
  // Appends what arrives (at least one byte) to `out`, waiting until `deadline`.
  IoResult read_some(std::vector<std::uint8_t>& out, Clock::time_point deadline);
  // Drops bytes received but not yet read (stale replies after a timeout).
  void discard_input();
  // The last system error text ("" when none), for messages.
  const std::string& last_error() const { return last_error_; }

 private:
  struct Impl;
  void open();
  std::string path_;
  unsigned baud_;
  std::unique_ptr<Impl> impl_;
  std::string last_error_;
};

}  // namespace eyehand::rig::serial

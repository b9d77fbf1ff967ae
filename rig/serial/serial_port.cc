#include "rig/serial/serial_port.h"

#include <asio.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>

namespace eyehand::rig::serial {

const std::vector<unsigned>& standard_baud_rates() {
  static const std::vector<unsigned> rates{9600,   19200,  38400,  57600,   115200,  230400,  460800,
                                           500000, 576000, 921600, 1000000, 2000000, 3000000, 4000000};
  return rates;
}

void check_baud_rate(unsigned baud) {
  const auto& r = standard_baud_rates();
  if (std::find(r.begin(), r.end(), baud) != r.end()) return;
  std::string list;
  for (unsigned b : r) list += (list.empty() ? "" : ", ") + std::to_string(b);
  throw std::invalid_argument("baud rate " + std::to_string(baud) + " is not a standard rate (" + list + ")");
}

const char* io_result_name(IoResult r) {
  switch (r) {
    case IoResult::kOk: return "ok";
    case IoResult::kTimeout: return "timeout";
    case IoResult::kClosed: return "closed";
  }
  return "unknown";
}

struct SerialPort::Impl {
  asio::io_context io;
  asio::serial_port port{io};
};

SerialPort::SerialPort(std::string path, unsigned baud) : path_(std::move(path)), baud_(baud) {
  check_baud_rate(baud_);
  open();
}

SerialPort::~SerialPort() = default;

bool SerialPort::is_open() const { return impl_ && impl_->port.is_open(); }

void SerialPort::open() {
  auto impl = std::make_unique<Impl>();
  asio::error_code ec;
  impl->port.open(path_, ec);
  if (ec) throw SerialError("serial port '" + path_ + "': cannot open: " + ec.message());
  using base = asio::serial_port_base;
  impl->port.set_option(base::baud_rate(baud_), ec);
  if (!ec) impl->port.set_option(base::character_size(8), ec);
  if (!ec) impl->port.set_option(base::parity(base::parity::none), ec);
  if (!ec) impl->port.set_option(base::stop_bits(base::stop_bits::one), ec);
  if (!ec) impl->port.set_option(base::flow_control(base::flow_control::none), ec);
  if (ec) throw SerialError("serial port '" + path_ + "': cannot set " + std::to_string(baud_) + " 8N1: " + ec.message());
  // One program per port: a second one's bytes would interleave with ours on the wire.
  // The lock goes with the descriptor (also when the program dies); TIOCEXCL also keeps
  // out programs that take no lock (for users other than root).
  const int fd = impl->port.native_handle();
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    throw SerialError("serial port '" + path_ + "': in use by another program" +
                      (err == EWOULDBLOCK ? std::string(" (it holds the port's lock); fuser -v ") + path_ + " names it"
                                          : std::string(": ") + std::strerror(err)));
  }
  (void)::ioctl(fd, TIOCEXCL);
  impl_ = std::move(impl);
  last_error_.clear();
}

void SerialPort::reopen() {
  close();
  open();
}

void SerialPort::close() {
  if (!impl_) return;
  // Exclusive mode outlives the descriptor while another one is open (an emulator's).
  (void)::ioctl(impl_->port.native_handle(), TIOCNXCL);
  asio::error_code ec;
  impl_->port.close(ec);
  impl_.reset();
}

namespace {
// Runs the io_context until `done` or the deadline; cancels what is pending on expiry
// and lets the cancelled handler run, so nothing refers to a dead buffer afterwards.
bool run_until(asio::io_context& io, asio::serial_port& port, const bool& done, Clock::time_point deadline) {
  io.restart();
  while (!done && Clock::now() < deadline) {
    if (io.run_one_until(deadline) == 0) break;
  }
  if (done) return true;
  asio::error_code ec;
  port.cancel(ec);
  io.restart();
  io.run();
  return done;
}
}  // namespace

IoResult SerialPort::write_all(std::span<const std::uint8_t> bytes, Clock::time_point deadline) {
  if (!is_open()) return IoResult::kClosed;
  bool done = false;
  asio::error_code result;
  asio::async_write(impl_->port, asio::buffer(bytes.data(), bytes.size()), [&](const asio::error_code& ec, std::size_t) {
    result = ec;
    done = true;
  });
  const bool finished = run_until(impl_->io, impl_->port, done, deadline);
  if (result == asio::error::operation_aborted || !finished) return IoResult::kTimeout;
  if (result) {
    last_error_ = result.message();
    return IoResult::kClosed;
  }
  return IoResult::kOk;
}

IoResult SerialPort::write_all(const std::string& text, Clock::time_point deadline) {
  return write_all(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), deadline);
}

IoResult SerialPort::read_some(std::vector<std::uint8_t>& out, Clock::time_point deadline) {
  if (!is_open()) return IoResult::kClosed;
  std::uint8_t buf[512];
  bool done = false;
  asio::error_code result;
  std::size_t got = 0;
  impl_->port.async_read_some(asio::buffer(buf), [&](const asio::error_code& ec, std::size_t n) {
    result = ec;
    got = n;
    done = true;
  });
  const bool finished = run_until(impl_->io, impl_->port, done, deadline);
  out.insert(out.end(), buf, buf + got);
  if (got > 0) return IoResult::kOk;
  if (result == asio::error::operation_aborted || !finished) return IoResult::kTimeout;
  last_error_ = result ? result.message() : "end of file";
  return IoResult::kClosed;
}

void SerialPort::discard_input() {
  if (is_open()) ::tcflush(impl_->port.native_handle(), TCIFLUSH);
}

}  // namespace eyehand::rig::serial

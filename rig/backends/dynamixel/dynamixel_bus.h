// One Dynamixel bus (a serial port and the servos on it): Protocol 2.0
// transactions with a deadline and a retry, every failure a Status naming the port
// and the servo.
#pragma once

#include "rig/backends/dynamixel/dynamixel_protocol.h"
#include "rig/serial/serial_port.h"
#include "rig/status.h"

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::rig::dynamixel {

struct BusOptions {
  std::string port;        // device path
  unsigned baud = 1000000; // bit/s
  double timeout_s = 0.05; // per transaction
  int retries = 1;         // extra attempts after a timeout or a corrupted reply
};

struct ServoReply {
  std::uint8_t error = 0;
  Bytes data;
};

class Bus {
 public:
  explicit Bus(BusOptions options) : options_(std::move(options)) {}
  const BusOptions& options() const { return options_; }

  // Opens the port when closed. kDeviceError naming the port when it cannot be opened.
  Status open();
  void close();
  bool is_open() const { return port_ && port_->is_open(); }

  // Sends `packet` and collects one status packet from each of `ids` (none for a
  // broadcast write). kDeviceError on timeout, a closed port or corrupted replies.
  Status transact(const Packet& packet, const std::vector<std::uint8_t>& ids, std::map<std::uint8_t, ServoReply>& replies,
                  std::chrono::steady_clock::time_point* sent = nullptr,
                  std::chrono::steady_clock::time_point* received = nullptr);
  // Convenience: one servo; also fails when the servo's error byte has a result code.
  Status read(std::uint8_t id, std::uint16_t address, std::uint16_t length, ServoReply& reply);
  Status write(std::uint8_t id, std::uint16_t address, const Bytes& data);
  Status write_u8(std::uint8_t id, std::uint16_t address, std::uint8_t v) { return write(id, address, Bytes{v}); }
  Status write_u32(std::uint8_t id, std::uint16_t address, std::uint32_t v);
  // Fire-and-forget SYNC WRITE (no status packets come back).
  Status sync_write(std::uint16_t address, std::uint16_t length, const std::vector<std::uint8_t>& ids, const Bytes& data);
  // PING: the servo's model number and firmware (answered at every status return level).
  Status ping(std::uint8_t id, std::uint16_t& model_number, std::uint8_t& firmware);
  // REBOOT: clears a latched hardware error; the servo comes back with torque off.
  Status reboot(std::uint8_t id);

  // A servo below Status Return Level 2 sends no status for WRITE: its writes go out
  // without waiting for one (they are then unconfirmed). 2 unless told.
  void set_status_return_level(std::uint8_t id, std::uint8_t level) { status_level_[id] = level; }
  std::uint8_t status_return_level(std::uint8_t id) const {
    const auto it = status_level_.find(id);
    return it == status_level_.end() ? 2 : it->second;
  }

  std::string where() const { return "dynamixel bus '" + options_.port + "'"; }

 private:
  Status once(const Packet& packet, const Bytes& bytes, const std::vector<std::uint8_t>& ids,
              std::map<std::uint8_t, ServoReply>& replies, std::chrono::steady_clock::time_point* sent,
              std::chrono::steady_clock::time_point* received);
  BusOptions options_;
  std::unique_ptr<serial::SerialPort> port_;
  PacketReader reader_;
  std::map<std::uint8_t, std::uint8_t> status_level_;
};

}  // namespace eyehand::rig::dynamixel

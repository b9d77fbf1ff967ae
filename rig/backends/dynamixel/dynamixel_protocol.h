// Dynamixel Protocol 2.0 (ROBOTIS X series) packets, as bytes.
//
//   FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAMS... | CRC_L CRC_H
//
// LEN counts INST, the (stuffed) parameters and the CRC. Inside INST..PARAMS every
// FF FF FD is followed by an extra FD so that no header appears in the payload; the
// CRC (CRC-16, polynomial 0x8005, initial 0, not reflected) covers the stuffed bytes
// from the first FF. A status packet has INST 0x55 and the error byte as its first
// parameter. Multi-byte values are little-endian.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace eyehand::rig::dynamixel {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kBroadcastId = 0xFE;

enum Instruction : std::uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kReboot = 0x08,
  kStatus = 0x55,
  kSyncRead = 0x82,
  kSyncWrite = 0x83,
};

// Control table of the X series (addresses, byte sizes in the comments).
enum Address : std::uint16_t {
  kModelNumber = 0,        // 2
  kFirmwareVersion = 6,    // 1
  kId = 7,                 // 1
  kBaudRate = 8,           // 1 (0 9600, 1 57600, 2 115200, 3 1M, 4 2M, 5 3M, 6 4M, 7 4.5M)
  kReturnDelayTime = 9,    // 1, 2 us
  kOperatingMode = 11,     // 1 (3: position control, 5: current-based position)
  kCurrentLimit = 38,      // 2, 2.69 mA
  kVelocityLimit = 44,     // 4, 0.229 rev/min
  kMaxPositionLimit = 48,  // 4
  kMinPositionLimit = 52,  // 4
  kTorqueEnable = 64,      // 1
  kStatusReturnLevel = 68,  // 1 (0: PING only, 1: PING and READ, 2: all)
  kHardwareErrorStatus = 70,  // 1
  kGoalCurrent = 102,      // 2, 2.69 mA
  kProfileAcceleration = 108,  // 4, 214.577 rev/min^2
  kProfileVelocity = 112,  // 4, 0.229 rev/min
  kGoalPosition = 116,     // 4
  kMoving = 122,           // 1
  kPresentCurrent = 126,   // 2, signed, 2.69 mA
  kPresentVelocity = 128,  // 4
  kPresentPosition = 132,  // 4
};

inline constexpr double kVelocityUnit = 0.229 * 2.0 * 3.14159265358979323846 / 60.0;          // rad/s per unit
inline constexpr double kAccelerationUnit = 214.577 * 2.0 * 3.14159265358979323846 / 3600.0;  // rad/s^2 per unit
inline constexpr double kCountsPerTurn = 4096.0;
inline constexpr double kRadPerCount = 2.0 * 3.14159265358979323846 / kCountsPerTurn;  // position resolution
inline constexpr std::int32_t kCentreCount = 2048;  // 0 rad
inline constexpr double kCurrentUnit = 2.69e-3;    // A per Goal / Present Current unit (XM430)
inline constexpr std::uint8_t kPositionMode = 3, kCurrentBasedPositionMode = 5;

// The bit rate of a Baud Rate (address 8) value; 0 for one the X series does not have.
unsigned baud_of_index(std::uint8_t index);
// "position", "current-based position", ... for an Operating Mode value.
const char* operating_mode_name(std::uint8_t mode);

// One tick of the backend's bus traffic for `servos` servos (a SYNC WRITE of goals and
// two SYNC READs, 8 and 7 bytes each), s: the bytes at `baud`, each servo's return delay
// twice, and `usb_latency_s` for each of the two reads (an FTDI adapter holds a short
// reply up to its latency timer).
double tick_bus_seconds(std::size_t servos, unsigned baud, double return_delay_s, double usb_latency_s);

// Names of the bits set in a Hardware Error Status byte (X-series e-Manual): "overload",
// "overheating", ...; empty for 0.
std::string hardware_error_names(std::uint8_t status);

// Status error byte: bit 7 is the hardware alert (details in kHardwareErrorStatus),
// bits 0-6 the instruction's result code.
inline constexpr std::uint8_t kHardwareAlertBit = 0x80;
// "result fail", "instruction error", ... for the low bits; "" for 0.
const char* status_error_name(std::uint8_t error);

// CRC-16 (poly 0x8005, init 0, MSB first) over `bytes`.
std::uint16_t crc16(std::span<const std::uint8_t> bytes);

struct Packet {
  std::uint8_t id = 0;
  std::uint8_t instruction = 0;
  Bytes params;  // unstuffed; for a status packet params[0] is the error byte
};

// The bytes of a packet: header, stuffing, length and CRC.
Bytes encode(const Packet& packet);

// Builders for the instructions the backend and the emulator use.
Packet ping(std::uint8_t id);
Packet read(std::uint8_t id, std::uint16_t address, std::uint16_t length);
Packet write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data);
Packet sync_read(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids);
// `data` holds ids.size() * length bytes, one block per id in order.
Packet sync_write(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                  std::span<const std::uint8_t> data);
Packet status(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> data);

void put_u16(Bytes& out, std::uint16_t v);
void put_u32(Bytes& out, std::uint32_t v);
std::uint32_t get_u32(std::span<const std::uint8_t> b, std::size_t at);
std::uint16_t get_u16(std::span<const std::uint8_t> b, std::size_t at);

// Takes packets out of a byte stream that may hold noise, partial packets and
// several packets back to back.
enum class ParseResult {
  kPacket,     // `out` holds a packet; its bytes are removed from the buffer
  kNeedMore,   // no complete packet yet (garbage before a header is dropped)
  kBadCrc,     // a complete packet with a wrong CRC; its first byte is dropped
  kMalformed,  // a header with an impossible length or stuffing; its first byte is dropped
};
const char* parse_result_name(ParseResult r);

class PacketReader {
 public:
  void feed(std::span<const std::uint8_t> bytes) { buffer_.insert(buffer_.end(), bytes.begin(), bytes.end()); }
  // One attempt; `error` says what was wrong for kBadCrc / kMalformed.
  ParseResult next(Packet& out, std::string* error = nullptr);
  void clear() { buffer_.clear(); }
  std::size_t buffered() const { return buffer_.size(); }
  std::size_t discarded() const { return discarded_; }  // garbage bytes dropped so far

 private:
  Bytes buffer_;
  std::size_t discarded_ = 0;
};

}  // namespace eyehand::rig::dynamixel

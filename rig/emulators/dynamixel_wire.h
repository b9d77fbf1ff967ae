// Dynamixel Protocol 2.0 as a servo reads and writes it, written from the ROBOTIS
// e-Manual ("DYNAMIXEL Protocol 2.0": Instruction Packet, Status Packet, CRC, byte
// stuffing; "X-series control table"), sharing no code with the host's codec in
// rig/backends/dynamixel/: the backend is tested against this side, so one mistake made
// in both places would have to be made twice, from the manual, by two readers.
//
//   instruction: FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAM... | CRC_L CRC_H
//   status:      FF FF FD 00 | ID | LEN_L LEN_H | 55 | ERR | PARAM... | CRC_L CRC_H
//
// LEN counts INST (or 55 and ERR), the parameters after stuffing and the two CRC
// bytes. Stuffing: where FF FF FD appears from INST on, an FD is inserted after it.
// The CRC is the manual's table-driven update_crc() over everything before it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace eyehand::rig::emulators::dxl_wire {

// The manual's CRC routine: crc_accum updated over `size` bytes (start with 0).
std::uint16_t update_crc(std::uint16_t crc_accum, const std::uint8_t* data, std::size_t size);
// crc_table[i] of the manual (polynomial x^16 + x^15 + x^2 + 1, 0x8005).
std::uint16_t crc_table_entry(std::uint8_t i);

// Instruction codes (e-Manual, Protocol 2.0, "Instruction").
inline constexpr std::uint8_t kPing = 0x01, kRead = 0x02, kWrite = 0x03, kReboot = 0x08, kStatus = 0x55, kSyncRead = 0x82,
                              kSyncWrite = 0x83;
inline constexpr std::uint8_t kBroadcast = 0xFE;

// Status error byte (e-Manual, "Status Packet": Error): bit 7 the alert, 0x01-0x07 the result.
inline constexpr std::uint8_t kResultFail = 0x01, kInstructionError = 0x02, kCrcError = 0x03, kDataRangeError = 0x04,
                              kDataLengthError = 0x05, kDataLimitError = 0x06, kAccessError = 0x07, kAlert = 0x80;

// X-series control table (XM430-W350 e-Manual, "Control Table"), address and size.
namespace xm430 {
inline constexpr std::uint16_t kModelNumber = 0;          // 2
inline constexpr std::uint16_t kFirmwareVersion = 6;      // 1
inline constexpr std::uint16_t kId = 7;                   // 1
inline constexpr std::uint16_t kBaudRate = 8;             // 1: 0 9600, 1 57600 (factory), 2 115200, 3 1M, 4 2M, 5 3M, 6 4M, 7 4.5M
inline constexpr std::uint16_t kReturnDelayTime = 9;      // 1: 2 us units, factory 250 (500 us)
inline constexpr std::uint16_t kOperatingMode = 11;       // 1: 0 current, 1 velocity, 3 position (factory), 4 extended, 5 current-based position, 16 PWM
inline constexpr std::uint16_t kCurrentLimit = 38;        // 2: 2.69 mA units, factory 1193
inline constexpr std::uint16_t kVelocityLimit = 44;       // 4: 0.229 rev/min units
inline constexpr std::uint16_t kMaxPositionLimit = 48;    // 4
inline constexpr std::uint16_t kMinPositionLimit = 52;    // 4
inline constexpr std::uint16_t kShutdown = 63;            // 1: factory 0x34 (overheating, electrical shock, overload)
inline constexpr std::uint16_t kTorqueEnable = 64;        // 1, the first RAM address: EEPROM below it is locked while torque is on
inline constexpr std::uint16_t kStatusReturnLevel = 68;   // 1: 0 PING only, 1 PING and READ, 2 all (factory)
inline constexpr std::uint16_t kHardwareErrorStatus = 70; // 1: bit 0 voltage, 2 overheating, 3 encoder, 4 electrical shock, 5 overload
inline constexpr std::uint16_t kGoalCurrent = 102;        // 2
inline constexpr std::uint16_t kProfileAcceleration = 108;  // 4: 214.577 rev/min^2 units
inline constexpr std::uint16_t kProfileVelocity = 112;    // 4
inline constexpr std::uint16_t kGoalPosition = 116;       // 4
inline constexpr std::uint16_t kMoving = 122;             // 1
inline constexpr std::uint16_t kPresentCurrent = 126;     // 2, signed
inline constexpr std::uint16_t kPresentVelocity = 128;    // 4, signed
inline constexpr std::uint16_t kPresentPosition = 132;    // 4, signed
inline constexpr std::uint16_t kTableSize = 147;          // up to Present Temperature (146)
inline constexpr std::uint8_t kOverloadBit = 0x20;
}  // namespace xm430

// The baud rate of a Baud Rate (8) value, bit/s; 0 for a value the manual does not list.
unsigned baud_of_index(std::uint8_t index);
// The Baud Rate value of a rate; 0xFF when the X series has none.
std::uint8_t index_of_baud(unsigned baud);

struct Instruction {
  std::uint8_t id = 0;
  std::uint8_t code = 0;
  std::vector<std::uint8_t> parameters;  // unstuffed
};

// Reads instruction packets a byte at a time, as the servo's receiver does: hunts for
// FF FF FD 00, takes ID and LEN, collects LEN bytes, then checks the CRC.
class InstructionParser {
 public:
  enum class Result { kNone, kInstruction, kCrcError };
  // Feeds one byte; kInstruction when it completed a packet (in `out`), kCrcError when it
  // completed one whose CRC is wrong (`out.id` says whose).
  Result feed(std::uint8_t byte, Instruction& out);
  void reset();

 private:
  std::vector<std::uint8_t> packet_;
  std::size_t length_ = 0;  // LEN once read
};

// A status packet as bytes: header, stuffing, length, CRC.
std::string status_packet(std::uint8_t id, std::uint8_t error, const std::uint8_t* parameters, std::size_t count);

}  // namespace eyehand::rig::emulators::dxl_wire

#include "rig/emulators/dynamixel_wire.h"

#include <array>

namespace eyehand::rig::emulators::dxl_wire {

namespace {
// The manual prints the 256 entries; they are the MSB-first remainders of i << 8 under
// 0x8005, built here from the polynomial (tests compare entries with the printed table).
constexpr std::array<std::uint16_t, 256> make_table() {
  std::array<std::uint16_t, 256> t{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned c = i << 8;
    for (int k = 0; k < 8; ++k) c = (c & 0x8000) ? ((c << 1) ^ 0x8005) : (c << 1);
    t[i] = static_cast<std::uint16_t>(c & 0xFFFF);
  }
  return t;
}
constexpr std::array<std::uint16_t, 256> kCrcTable = make_table();
constexpr std::uint8_t kHeader[4] = {0xFF, 0xFF, 0xFD, 0x00};
// The X series' receive buffer; a longer LEN is line noise.
constexpr std::size_t kLongest = 1024;
}  // namespace

std::uint16_t crc_table_entry(std::uint8_t i) { return kCrcTable[i]; }

std::uint16_t update_crc(std::uint16_t crc_accum, const std::uint8_t* data, std::size_t size) {
  for (std::size_t j = 0; j < size; ++j) {
    const std::uint8_t i = static_cast<std::uint8_t>(((crc_accum >> 8) ^ data[j]) & 0xFF);
    crc_accum = static_cast<std::uint16_t>((crc_accum << 8) ^ kCrcTable[i]);
  }
  return crc_accum;
}

unsigned baud_of_index(std::uint8_t index) {
  static constexpr unsigned kRates[] = {9600, 57600, 115200, 1000000, 2000000, 3000000, 4000000, 4500000};
  return index < 8 ? kRates[index] : 0;
}

std::uint8_t index_of_baud(unsigned baud) {
  for (std::uint8_t i = 0; i < 8; ++i)
    if (baud_of_index(i) == baud) return i;
  return 0xFF;
}

void InstructionParser::reset() {
  packet_.clear();
  length_ = 0;
}

InstructionParser::Result InstructionParser::feed(std::uint8_t byte, Instruction& out) {
  packet_.push_back(byte);
  // Hunting for the header: keep the longest tail that is a start of it.
  while (!packet_.empty() && packet_.size() <= 4) {
    bool prefix = true;
    for (std::size_t i = 0; i < packet_.size(); ++i) prefix &= packet_[i] == kHeader[i];
    if (prefix) break;
    packet_.erase(packet_.begin());
  }
  if (packet_.size() < 7) return Result::kNone;
  if (packet_.size() == 7) {
    length_ = static_cast<std::size_t>(packet_[5] | (packet_[6] << 8));
    if (length_ < 3 || length_ > kLongest) {
      reset();
      return Result::kNone;
    }
    return Result::kNone;
  }
  if (packet_.size() < 7 + length_) return Result::kNone;
  const std::size_t crc_at = packet_.size() - 2;
  const std::uint16_t want = update_crc(0, packet_.data(), crc_at);
  const std::uint16_t got = static_cast<std::uint16_t>(packet_[crc_at] | (packet_[crc_at + 1] << 8));
  out.id = packet_[4];
  out.parameters.clear();
  if (want != got) {
    reset();
    return Result::kCrcError;
  }
  // Stuffing removed: the FD that follows FF FF FD from the instruction byte on.
  std::vector<std::uint8_t> body;
  bool stuffing_next = false;
  for (std::size_t i = 7; i < crc_at; ++i) {
    if (stuffing_next) {
      stuffing_next = false;
      if (packet_[i] == 0xFD) continue;
    }
    body.push_back(packet_[i]);
    const std::size_t n = body.size();
    stuffing_next = n >= 3 && body[n - 3] == 0xFF && body[n - 2] == 0xFF && body[n - 1] == 0xFD;
  }
  reset();
  if (body.empty()) return Result::kNone;
  out.code = body[0];
  out.parameters.assign(body.begin() + 1, body.end());
  return Result::kInstruction;
}

std::string status_packet(std::uint8_t id, std::uint8_t error, const std::uint8_t* parameters, std::size_t count) {
  std::vector<std::uint8_t> body{kStatus, error};
  for (std::size_t i = 0; i < count; ++i) {
    body.push_back(parameters[i]);
    const std::size_t n = body.size();
    if (n >= 3 && body[n - 3] == 0xFF && body[n - 2] == 0xFF && body[n - 1] == 0xFD) body.push_back(0xFD);
  }
  std::vector<std::uint8_t> p(kHeader, kHeader + 4);
  p.push_back(id);
  const std::size_t length = body.size() + 2;
  p.push_back(static_cast<std::uint8_t>(length & 0xFF));
  p.push_back(static_cast<std::uint8_t>(length >> 8));
  p.insert(p.end(), body.begin(), body.end());
  const std::uint16_t crc = update_crc(0, p.data(), p.size());
  p.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  p.push_back(static_cast<std::uint8_t>(crc >> 8));
  return std::string(p.begin(), p.end());
}

}  // namespace eyehand::rig::emulators::dxl_wire

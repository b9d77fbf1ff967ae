#include "rig/backends/dynamixel/dynamixel_protocol.h"

#include <algorithm>
#include <cstdio>

namespace eyehand::rig::dynamixel {

namespace {
constexpr std::uint8_t kHeader[4] = {0xFF, 0xFF, 0xFD, 0x00};
// The longest packet the X series accepts (its receive buffer); a longer LEN is noise.
constexpr std::size_t kMaxLength = 1024;
}  // namespace

const char* status_error_name(std::uint8_t error) {
  switch (error & 0x7F) {
    case 0: return "";
    case 1: return "result fail";
    case 2: return "instruction error";
    case 3: return "crc error";
    case 4: return "data range error";
    case 5: return "data length error";
    case 6: return "data limit error";
    case 7: return "access error";
  }
  return "unknown error";
}

std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0;
  for (std::uint8_t b : bytes) {
    crc ^= static_cast<std::uint16_t>(b) << 8;
    for (int i = 0; i < 8; ++i) crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x8005) : static_cast<std::uint16_t>(crc << 1);
  }
  return crc;
}

void put_u16(Bytes& out, std::uint16_t v) {
  out.push_back(v & 0xFF);
  out.push_back(v >> 8);
}
void put_u32(Bytes& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back((v >> (8 * i)) & 0xFF);
}
std::uint16_t get_u16(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}
std::uint32_t get_u32(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) | (static_cast<std::uint32_t>(b[at + 3]) << 24);
}

Bytes encode(const Packet& p) {
  Bytes payload{p.instruction};
  for (std::uint8_t b : p.params) {
    payload.push_back(b);
    const std::size_t n = payload.size();
    if (n >= 3 && payload[n - 3] == 0xFF && payload[n - 2] == 0xFF && payload[n - 1] == 0xFD) payload.push_back(0xFD);
  }
  Bytes out(kHeader, kHeader + 4);
  out.push_back(p.id);
  put_u16(out, static_cast<std::uint16_t>(payload.size() + 2));
  out.insert(out.end(), payload.begin(), payload.end());
  put_u16(out, crc16(out));
  return out;
}

Packet ping(std::uint8_t id) { return {id, kPing, {}}; }

Packet read(std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  Packet p{id, kRead, {}};
  put_u16(p.params, address);
  put_u16(p.params, length);
  return p;
}

Packet write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data) {
  Packet p{id, kWrite, {}};
  put_u16(p.params, address);
  p.params.insert(p.params.end(), data.begin(), data.end());
  return p;
}

Packet sync_read(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids) {
  Packet p{kBroadcastId, kSyncRead, {}};
  put_u16(p.params, address);
  put_u16(p.params, length);
  p.params.insert(p.params.end(), ids.begin(), ids.end());
  return p;
}

Packet sync_write(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                  std::span<const std::uint8_t> data) {
  Packet p{kBroadcastId, kSyncWrite, {}};
  put_u16(p.params, address);
  put_u16(p.params, length);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    p.params.push_back(ids[i]);
    const auto block = data.subspan(i * length, length);
    p.params.insert(p.params.end(), block.begin(), block.end());
  }
  return p;
}

Packet status(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> data) {
  Packet p{id, kStatus, Bytes(1 + data.size())};
  p.params[0] = error;
  std::copy(data.begin(), data.end(), p.params.begin() + 1);
  return p;
}

const char* parse_result_name(ParseResult r) {
  switch (r) {
    case ParseResult::kPacket: return "packet";
    case ParseResult::kNeedMore: return "need more bytes";
    case ParseResult::kBadCrc: return "bad crc";
    case ParseResult::kMalformed: return "malformed";
  }
  return "unknown";
}

ParseResult PacketReader::next(Packet& out, std::string* error) {
  // Drop everything before the first possible header start.
  const auto start = std::search(buffer_.begin(), buffer_.end(), kHeader, kHeader + 4);
  if (start == buffer_.end()) {
    // Keep a tail that may be the beginning of a header.
    std::size_t keep = 0;
    for (std::size_t k = std::min<std::size_t>(3, buffer_.size()); k > 0; --k) {
      if (std::equal(buffer_.end() - static_cast<std::ptrdiff_t>(k), buffer_.end(), kHeader)) {
        keep = k;
        break;
      }
    }
    discarded_ += buffer_.size() - keep;
    buffer_.erase(buffer_.begin(), buffer_.end() - static_cast<std::ptrdiff_t>(keep));
    return ParseResult::kNeedMore;
  }
  discarded_ += static_cast<std::size_t>(start - buffer_.begin());
  buffer_.erase(buffer_.begin(), start);
  auto drop_first = [&](ParseResult r, const std::string& why) {
    if (error) *error = why;
    buffer_.erase(buffer_.begin());
    ++discarded_;
    return r;
  };
  if (buffer_.size() < 7) return ParseResult::kNeedMore;
  const std::size_t length = get_u16(buffer_, 5);
  if (length < 3 || length > kMaxLength) {
    return drop_first(ParseResult::kMalformed, "length " + std::to_string(length) + " out of range 3.." + std::to_string(kMaxLength));
  }
  const std::size_t total = 7 + length;
  if (buffer_.size() < total) return ParseResult::kNeedMore;
  const std::uint16_t want = crc16(std::span(buffer_).first(total - 2));
  const std::uint16_t got = get_u16(buffer_, total - 2);
  if (want != got) {
    char msg[64];
    std::snprintf(msg, sizeof msg, "crc 0x%04X, expected 0x%04X", got, want);
    return drop_first(ParseResult::kBadCrc, msg);
  }
  // Unstuff INST..PARAMS: an FD after FF FF FD is the stuffing byte.
  Bytes payload;
  for (std::size_t i = 7; i < total - 2; ++i) {
    if (i >= 10 && buffer_[i - 3] == 0xFF && buffer_[i - 2] == 0xFF && buffer_[i - 1] == 0xFD) {
      if (buffer_[i] != 0xFD) return drop_first(ParseResult::kMalformed, "FF FF FD in the payload is not stuffed");
      continue;
    }
    payload.push_back(buffer_[i]);
  }
  if (payload.empty()) return drop_first(ParseResult::kMalformed, "no instruction byte");
  out.id = buffer_[4];
  out.instruction = payload[0];
  out.params.assign(payload.begin() + 1, payload.end());
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(total));
  return ParseResult::kPacket;
}

std::string hardware_error_names(std::uint8_t status) {
  static constexpr std::pair<std::uint8_t, const char*> kBits[] = {
      {0x01, "input voltage"}, {0x04, "overheating"}, {0x08, "motor encoder"}, {0x10, "electrical shock"}, {0x20, "overload"}};
  std::string names;
  for (const auto& [bit, name] : kBits) {
    if (status & bit) names += (names.empty() ? "" : ", ") + std::string(name);
  }
  return names;
}

unsigned baud_of_index(std::uint8_t index) {
  static constexpr unsigned kRates[] = {9600, 57600, 115200, 1000000, 2000000, 3000000, 4000000, 4500000};
  return index < 8 ? kRates[index] : 0;
}

const char* operating_mode_name(std::uint8_t mode) {
  switch (mode) {
    case 0: return "current";
    case 1: return "velocity";
    case 3: return "position";
    case 4: return "extended position";
    case 5: return "current-based position";
    case 16: return "PWM";
  }
  return "unknown";
}

double tick_bus_seconds(std::size_t servos, unsigned baud, double return_delay_s, double usb_latency_s) {
  const double n = static_cast<double>(servos);
  // Header 4, ID 1, LEN 2, INST 1, CRC 2 = 10 bytes around every packet; a status adds the
  // error byte. SYNC WRITE: address, length, then ID + 4 bytes per servo. SYNC READ:
  // address, length, then an ID per servo; each servo answers with its bytes.
  const double sync_write = 10 + 4 + 5 * n;
  const double sync_read = 10 + 4 + n;
  const double replies = n * (11 + 8) + n * (11 + 7);
  const double bytes = sync_write + 2 * sync_read + replies;
  return bytes * 10.0 / baud + 2 * n * return_delay_s + 2 * usb_latency_s;
}

}  // namespace eyehand::rig::dynamixel

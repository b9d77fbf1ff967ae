#include "rig/backends/dynamixel/dynamixel_bus.h"

#include <algorithm>
#include <sstream>

namespace eyehand::rig::dynamixel {

using Clock = std::chrono::steady_clock;

namespace {
// The data bytes a status packet answering `p` carries; -1 when it varies.
int expected_data(const Packet& p) {
  switch (p.instruction) {
    case kPing: return 3;
    case kRead:
    case kSyncRead: return p.params.size() >= 4 ? get_u16(p.params, 2) : -1;
    case kWrite:
    case kReboot: return 0;
  }
  return -1;
}
}  // namespace

Status Bus::open() {
  if (is_open()) return Status::ok();
  try {
    if (port_) port_->reopen();
    else port_ = std::make_unique<serial::SerialPort>(options_.port, options_.baud);
  } catch (const std::exception& e) {
    port_.reset();
    return {StatusCode::kDeviceError, where() + ": " + e.what()};
  }
  reader_.clear();
  return Status::ok();
}

void Bus::close() {
  if (port_) port_->close();
}

Status Bus::transact(const Packet& packet, const std::vector<std::uint8_t>& ids, std::map<std::uint8_t, ServoReply>& replies,
                     Clock::time_point* sent, Clock::time_point* received) {
  const Bytes bytes = encode(packet);
  Status s;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    replies.clear();
    s = once(packet, bytes, ids, replies, sent, received);
    if (s || !is_open()) break;
  }
  return s;
}

Status Bus::once(const Packet& packet, const Bytes& bytes, const std::vector<std::uint8_t>& ids,
                 std::map<std::uint8_t, ServoReply>& replies, Clock::time_point* sent, Clock::time_point* received) {
  if (Status o = open(); !o) return o;
  port_->discard_input();
  reader_.clear();
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.timeout_s));
  if (sent) *sent = Clock::now();
  const serial::IoResult w = port_->write_all(bytes, deadline);
  if (w != serial::IoResult::kOk) {
    if (w == serial::IoResult::kClosed) port_->close();
    return {StatusCode::kDeviceError, where() + ": cannot send instruction 0x" + [&] {
              std::ostringstream o;
              o << std::hex << int(packet.instruction);
              return o.str();
            }() + ": " + serial::io_result_name(w) + (port_->last_error().empty() ? "" : " (" + port_->last_error() + ")")};
  }
  std::vector<std::uint8_t> pending = ids;
  std::string problems;
  Bytes chunk;
  while (!pending.empty()) {
    Packet p;
    std::string why;
    const ParseResult r = reader_.next(p, &why);
    if (r == ParseResult::kPacket) {
      if (p.instruction != kStatus || p.params.empty()) {
        problems += "; a non-status packet from ID " + std::to_string(p.id);
        continue;
      }
      const auto it = std::find(pending.begin(), pending.end(), p.id);
      if (it == pending.end()) {
        problems += "; a reply from ID " + std::to_string(p.id) + " that was not asked";
        continue;
      }
      // A reply of another length answers an earlier, timed-out instruction: skip it.
      if (expected_data(packet) >= 0 && p.params.size() - 1 != static_cast<std::size_t>(expected_data(packet)) &&
          (p.params[0] & 0x7F) == 0) {
        problems += "; a stale reply from ID " + std::to_string(p.id);
        continue;
      }
      pending.erase(it);
      replies[p.id] = {p.params[0], Bytes(p.params.begin() + 1, p.params.end())};
      continue;
    }
    if (r != ParseResult::kNeedMore) {
      problems += std::string("; ") + parse_result_name(r) + " (" + why + ")";
      continue;
    }
    chunk.clear();
    const serial::IoResult rr = port_->read_some(chunk, deadline);
    if (rr == serial::IoResult::kOk) {
      reader_.feed(chunk);
      continue;
    }
    if (rr == serial::IoResult::kClosed) port_->close();
    std::string missing;
    for (std::uint8_t id : pending) missing += (missing.empty() ? "" : ", ") + std::to_string(id);
    return {StatusCode::kDeviceError,
            where() + ": servo ID " + missing + (rr == serial::IoResult::kClosed ? " unreachable: port closed (" + port_->last_error() + ")"
                                                                                    : " did not answer within " + std::to_string(options_.timeout_s) + " s") +
                problems};
  }
  if (received) *received = Clock::now();
  return Status::ok();
}

namespace {
Status check_error(const Bus& bus, std::uint8_t id, const ServoReply& r) {
  if ((r.error & 0x7F) == 0) return Status::ok();
  return {StatusCode::kDeviceError, bus.where() + ": servo ID " + std::to_string(id) + " refused: " + status_error_name(r.error)};
}
}  // namespace

Status Bus::read(std::uint8_t id, std::uint16_t address, std::uint16_t length, ServoReply& reply) {
  std::map<std::uint8_t, ServoReply> replies;
  if (Status s = transact(dynamixel::read(id, address, length), {id}, replies); !s) return s;
  reply = replies[id];
  if (Status s = check_error(*this, id, reply); !s) return s;
  if (reply.data.size() != length) {
    return {StatusCode::kDeviceError, where() + ": servo ID " + std::to_string(id) + " sent " + std::to_string(reply.data.size()) +
                                          " bytes for address " + std::to_string(address) + ", expected " + std::to_string(length)};
  }
  return Status::ok();
}

Status Bus::write(std::uint8_t id, std::uint16_t address, const Bytes& data) {
  std::map<std::uint8_t, ServoReply> replies;
  if (status_return_level(id) < 2) return transact(dynamixel::write(id, address, data), {}, replies);
  if (Status s = transact(dynamixel::write(id, address, data), {id}, replies); !s) return s;
  return check_error(*this, id, replies[id]);
}

Status Bus::ping(std::uint8_t id, std::uint16_t& model_number, std::uint8_t& firmware) {
  std::map<std::uint8_t, ServoReply> replies;
  if (Status s = transact(dynamixel::ping(id), {id}, replies); !s) return s;
  const ServoReply& r = replies[id];
  if (r.data.size() != 3) {
    return {StatusCode::kDeviceError, where() + ": servo ID " + std::to_string(id) + " sent " + std::to_string(r.data.size()) +
                                          " bytes for PING, expected 3"};
  }
  model_number = get_u16(r.data, 0);
  firmware = r.data[2];
  return Status::ok();
}

Status Bus::reboot(std::uint8_t id) {
  std::map<std::uint8_t, ServoReply> replies;
  const Packet p{id, kReboot, {}};
  if (status_return_level(id) < 2) return transact(p, {}, replies);
  if (Status s = transact(p, {id}, replies); !s) return s;
  return check_error(*this, id, replies[id]);
}

Status Bus::write_u32(std::uint8_t id, std::uint16_t address, std::uint32_t v) {
  Bytes b;
  put_u32(b, v);
  return write(id, address, b);
}

Status Bus::sync_write(std::uint16_t address, std::uint16_t length, const std::vector<std::uint8_t>& ids, const Bytes& data) {
  std::map<std::uint8_t, ServoReply> none;
  return transact(dynamixel::sync_write(address, length, ids, data), {}, none);
}

}  // namespace eyehand::rig::dynamixel

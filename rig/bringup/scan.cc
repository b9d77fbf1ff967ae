#include "rig/bringup/scan.h"

#include "rig/backends/dynamixel/dynamixel_protocol.h"
#include "rig/backends/ptu/ptu_protocol.h"
#include "rig/serial/serial_port.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace eyehand::rig::bringup {

namespace {
using serial::Clock;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

std::vector<FoundServo> ping_all(serial::SerialPort& port, unsigned baud, double quiet_s) {
  std::vector<FoundServo> found;
  const dynamixel::Bytes ping = dynamixel::encode(dynamixel::ping(dynamixel::kBroadcastId));
  port.discard_input();
  if (port.write_all(ping, Clock::now() + seconds(quiet_s)) != serial::IoResult::kOk) return found;
  dynamixel::PacketReader reader;
  std::vector<std::uint8_t> chunk;
  // Each servo answers in turn: wait until the line has been quiet for quiet_s.
  for (auto deadline = Clock::now() + seconds(quiet_s);;) {
    dynamixel::Packet p;
    const auto r = reader.next(p);
    if (r == dynamixel::ParseResult::kPacket) {
      if (p.instruction == dynamixel::kStatus && p.params.size() == 4 &&
          std::none_of(found.begin(), found.end(), [&](const FoundServo& f) { return f.id == p.id; }))
        found.push_back({baud, p.id, dynamixel::get_u16(p.params, 1), p.params[3]});
      continue;
    }
    if (r != dynamixel::ParseResult::kNeedMore) continue;
    chunk.clear();
    if (port.read_some(chunk, deadline) != serial::IoResult::kOk) break;
    reader.feed(chunk);
    deadline = Clock::now() + seconds(quiet_s);
  }
  std::sort(found.begin(), found.end(), [](const FoundServo& a, const FoundServo& b) { return a.id < b.id; });
  return found;
}

bool ask_version(serial::SerialPort& port, unsigned baud, double quiet_s, std::vector<FoundPtu>& out) {
  port.discard_input();
  // The leading space ends whatever a unit has half-read (a PING's bytes at its rate).
  if (port.write_all(std::string(" V "), Clock::now() + seconds(quiet_s)) != serial::IoResult::kOk) return false;
  ptu::ReplyReader reader;
  std::vector<std::uint8_t> chunk;
  // The version is a long line: its wire time at a slow rate is most of the wait.
  const auto deadline = Clock::now() + seconds(quiet_s + 256 * 10.0 / baud);
  for (;;) {
    while (auto r = reader.next()) {
      if (r->kind == ptu::Reply::Kind::kOk && !r->text.empty()) {
        out.push_back({baud, r->text});
        return true;
      }
    }
    chunk.clear();
    if (port.read_some(chunk, deadline) != serial::IoResult::kOk) return false;
    reader.feed(std::string_view(reinterpret_cast<const char*>(chunk.data()), chunk.size()));
  }
}
}  // namespace

ScanResult scan_port(const ScanOptions& o) {
  if (!(o.quiet_s > 0 && o.quiet_s <= 5)) throw std::invalid_argument("scan: quiet time " + std::to_string(o.quiet_s) + " s: expected (0, 5]");
  ScanResult result;
  auto at = [&](unsigned baud) {
    try {
      return std::make_unique<serial::SerialPort>(o.port, baud);
    } catch (const serial::SerialError&) {
      throw;
    } catch (const std::exception& e) {  // a rate this port cannot set
      return std::unique_ptr<serial::SerialPort>();
    }
  };
  try {
    for (unsigned baud : o.dynamixel_bauds) {
      if (auto port = at(baud)) {
        auto found = ping_all(*port, baud, o.quiet_s);
        result.servos.insert(result.servos.end(), found.begin(), found.end());
      }
    }
    for (unsigned baud : o.ptu_bauds) {
      if (auto port = at(baud)) ask_version(*port, baud, o.quiet_s, result.ptus);
    }
  } catch (const serial::SerialError& e) {
    throw std::runtime_error(std::string("scan: ") + e.what());
  }
  return result;
}

std::string dynamixel_model_name(std::uint16_t m) {
  switch (m) {
    case 1060: return "XL430-W250";
    case 1020: return "XM430-W350";
    case 1030: return "XM430-W210";
    case 1000: return "XH430-W350";
    case 1010: return "XH430-W210";
    case 1120: return "XM540-W270";
    case 1130: return "XM540-W150";
    case 1190: return "XL330-M077";
    case 1200: return "XL330-M288";
    case 1220: return "XC330-M288";
  }
  return "model " + std::to_string(m);
}

}  // namespace eyehand::rig::bringup

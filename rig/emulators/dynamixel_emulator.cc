#include "rig/emulators/dynamixel_emulator.h"

#include "rig/backends/dynamixel/dynamixel_protocol.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eyehand::rig::emulators {

namespace dxl = eyehand::rig::dynamixel;

namespace {
void store_u32(std::array<std::uint8_t, 256>& t, std::uint16_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) t[at + i] = (v >> (8 * i)) & 0xFF;
}
std::uint32_t load_u32(const std::array<std::uint8_t, 256>& t, std::uint16_t at) {
  return dxl::get_u32(std::span(t), at);
}
// rev/min units to counts/s, rev/min^2 units to counts/s^2.
double velocity_counts(std::uint32_t units) { return units * 0.229 / 60.0 * dxl::kCountsPerTurn; }
double acceleration_counts(std::uint32_t units) { return units * 214.577 / 3600.0 * dxl::kCountsPerTurn; }
constexpr std::uint8_t kOverload = 0x20;  // hardware error status bit 5
}  // namespace

DynamixelModel::DynamixelModel(std::vector<DynamixelServoConfig> servos) {
  for (auto& c : servos) {
    if (find(c.id)) throw std::invalid_argument("dynamixel emulator: servo id " + std::to_string(c.id) + " given twice");
    Servo s;
    s.config = c;
    s.position = c.initial_position;
    servos_.push_back(s);
    reset(servos_.back());
  }
}

void DynamixelModel::reset(Servo& s) {
  s.table.fill(0);
  s.table[dxl::kModelNumber] = s.config.model_number & 0xFF;
  s.table[dxl::kModelNumber + 1] = s.config.model_number >> 8;
  s.table[dxl::kFirmwareVersion] = s.config.firmware;
  s.table[dxl::kId] = s.config.id;
  s.table[dxl::kBaudRate] = 3;  // 1 Mbps
  s.table[dxl::kOperatingMode] = 3;
  store_u32(s.table, dxl::kVelocityLimit, s.config.velocity_limit);
  store_u32(s.table, dxl::kMaxPositionLimit, static_cast<std::uint32_t>(s.config.max_position));
  store_u32(s.table, dxl::kMinPositionLimit, static_cast<std::uint32_t>(s.config.min_position));
  s.velocity = 0;
  s.alert_bits = 0;
  store_u32(s.table, dxl::kGoalPosition, static_cast<std::uint32_t>(std::lround(s.position)));
  sync_table(s);
}

void DynamixelModel::sync_table(Servo& s) {
  store_u32(s.table, dxl::kPresentPosition, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(s.position))));
  store_u32(s.table, dxl::kPresentVelocity,
            static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(s.velocity / velocity_counts(1)))));
  s.table[dxl::kMoving] = s.velocity != 0 ? 1 : 0;
  s.table[dxl::kHardwareErrorStatus] = s.alert_bits;
}

DynamixelModel::Servo* DynamixelModel::find(std::uint8_t id) {
  for (auto& s : servos_) if (s.config.id == id) return &s;
  return nullptr;
}
const DynamixelModel::Servo* DynamixelModel::find(std::uint8_t id) const {
  for (const auto& s : servos_) if (s.config.id == id) return &s;
  return nullptr;
}

double DynamixelModel::position_counts(std::uint8_t id) const {
  const Servo* s = find(id);
  if (!s) throw std::out_of_range("dynamixel emulator: no servo id " + std::to_string(id));
  return s->position;
}

bool DynamixelModel::torque_enabled(std::uint8_t id) const {
  const Servo* s = find(id);
  if (!s) throw std::out_of_range("dynamixel emulator: no servo id " + std::to_string(id));
  return s->table[dxl::kTorqueEnable] != 0;
}

void DynamixelModel::drive(std::uint8_t id, double position, double velocity, double at_s) {
  Servo* s = find(id);
  if (!s) throw std::out_of_range("dynamixel emulator: no servo id " + std::to_string(id));
  driven_ = true;
  s->driven_position = position;
  s->driven_velocity = velocity;
  s->driven_at_s = at_s;
  s->position = position;
  s->velocity = velocity;
  sync_table(*s);
}

std::int32_t DynamixelModel::goal_position(std::uint8_t id) const {
  const Servo* s = find(id);
  if (!s) throw std::out_of_range("dynamixel emulator: no servo id " + std::to_string(id));
  return static_cast<std::int32_t>(load_u32(s->table, dxl::kGoalPosition));
}

bool DynamixelModel::holding(std::uint8_t id) const { return torque_enabled(id) && !find(id)->alert_bits; }

void DynamixelModel::advance(double now_s) {
  if (last_s_ < 0) last_s_ = now_s;
  const double dt = std::max(0.0, now_s - last_s_);
  last_s_ = now_s;
  if (driven_) {  // the driver's motion, carried on from its last sample
    for (Servo& s : servos_) {
      s.position = s.driven_position + s.driven_velocity * std::clamp(now_s - s.driven_at_s, 0.0, 0.1);
      s.velocity = s.driven_velocity;
      sync_table(s);
    }
    return;
  }
  for (Servo& s : servos_) {
    if (s.table[dxl::kTorqueEnable] && !s.alert_bits) {
      const double goal = static_cast<std::int32_t>(load_u32(s.table, dxl::kGoalPosition));
      std::uint32_t pv = load_u32(s.table, dxl::kProfileVelocity);
      const std::uint32_t limit = load_u32(s.table, dxl::kVelocityLimit);
      if (pv == 0 || pv > limit) pv = limit;
      const std::uint32_t pa = load_u32(s.table, dxl::kProfileAcceleration);
      const double vmax_c = velocity_counts(pv);
      const double acc = pa == 0 ? 1e9 : acceleration_counts(pa);  // 0: infinite, as on the servo
      const double err = goal - s.position;
      const double want = std::copysign(std::min(vmax_c, std::sqrt(2.0 * acc * std::abs(err))), err);
      s.velocity += std::clamp(want - s.velocity, -acc * dt, acc * dt);
      const double step = s.velocity * dt;
      if (std::abs(step) >= std::abs(err) || std::abs(err) < 0.5) {
        s.position = goal;
        s.velocity = 0;
      } else {
        s.position += step;
      }
    } else {
      s.velocity = 0;
    }
    sync_table(s);
  }
}

std::string DynamixelModel::power_up(double now_s) {
  for (Servo& s : servos_) reset(s);  // torque off, settings back to the defaults
  reader_.clear();
  last_s_ = now_s;
  return "";
}

std::string DynamixelModel::alert(double) {
  if (!servos_.empty()) servos_.front().alert_bits |= kOverload;
  return "";
}

std::string DynamixelModel::status_bytes(const Servo& s, std::uint8_t error, const std::uint8_t* data, std::size_t n) const {
  if (s.alert_bits) error |= dxl::kHardwareAlertBit;
  const dxl::Bytes b = dxl::encode(dxl::status(s.config.id, error, std::span(data, n)));
  return std::string(b.begin(), b.end());
}

std::string DynamixelModel::handle(const std::vector<std::uint8_t>& p, std::uint8_t id, std::uint8_t inst) {
  std::string out;
  if (inst == dxl::kSyncRead || inst == dxl::kSyncWrite) {
    if (id != dxl::kBroadcastId || p.size() < 4) return out;
    const std::uint16_t addr = dxl::get_u16(p, 0), len = dxl::get_u16(p, 2);
    if (addr + len > 256) return out;
    if (inst == dxl::kSyncRead) {
      for (std::size_t i = 4; i < p.size(); ++i) {
        if (const Servo* s = find(p[i])) out += status_bytes(*s, 0, s->table.data() + addr, len);
      }
    } else {
      for (std::size_t i = 4; i + len < p.size() + 1; i += 1 + len) {
        if (Servo* s = find(p[i])) std::copy(p.begin() + i + 1, p.begin() + i + 1 + len, s->table.begin() + addr);
      }
    }
    return out;
  }
  auto each = [&](auto&& fn) {
    for (Servo& s : servos_) if (id == dxl::kBroadcastId || s.config.id == id) fn(s);
  };
  each([&](Servo& s) {
    std::string reply;
    switch (inst) {
      case dxl::kPing: {
        const std::uint8_t data[3] = {static_cast<std::uint8_t>(s.config.model_number & 0xFF),
                                      static_cast<std::uint8_t>(s.config.model_number >> 8), s.config.firmware};
        reply = status_bytes(s, 0, data, 3);
        break;
      }
      case dxl::kRead: {
        if (p.size() != 4) { reply = status_bytes(s, 5, nullptr, 0); break; }
        const std::uint16_t addr = dxl::get_u16(p, 0), len = dxl::get_u16(p, 2);
        if (addr + len > 256) { reply = status_bytes(s, 7, nullptr, 0); break; }
        reply = status_bytes(s, 0, s.table.data() + addr, len);
        break;
      }
      case dxl::kWrite: {
        if (p.size() < 3) { reply = status_bytes(s, 5, nullptr, 0); break; }
        const std::uint16_t addr = dxl::get_u16(p, 0);
        const std::size_t len = p.size() - 2;
        if (addr + len > 256) { reply = status_bytes(s, 7, nullptr, 0); break; }
        // EEPROM area (below 64) is locked while torque is on, as on the servo.
        if (addr < dxl::kTorqueEnable && s.table[dxl::kTorqueEnable]) { reply = status_bytes(s, 7, nullptr, 0); break; }
        if (addr <= dxl::kGoalPosition && addr + len >= dxl::kGoalPosition + 4u) {
          const auto goal = static_cast<std::int32_t>(dxl::get_u32(p, 2 + dxl::kGoalPosition - addr));
          if (goal < s.config.min_position || goal > s.config.max_position) { reply = status_bytes(s, 6, nullptr, 0); break; }
        }
        std::copy(p.begin() + 2, p.end(), s.table.begin() + addr);
        reply = status_bytes(s, 0, nullptr, 0);
        break;
      }
      case dxl::kReboot:
        s.table[dxl::kTorqueEnable] = 0;
        s.alert_bits = 0;
        reply = status_bytes(s, 0, nullptr, 0);
        break;
      default:
        reply = status_bytes(s, 2, nullptr, 0);  // instruction error
    }
    // A broadcast is answered only by PING (each servo in turn).
    if (id != dxl::kBroadcastId || inst == dxl::kPing) out += reply;
  });
  return out;
}

std::string DynamixelModel::receive(std::string_view bytes, double now_s) {
  advance(now_s);
  reader_.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  std::string out;
  for (;;) {
    dxl::Packet pkt;
    const dxl::ParseResult r = reader_.next(pkt);
    if (r == dxl::ParseResult::kNeedMore) break;
    if (r != dxl::ParseResult::kPacket) continue;  // a servo ignores a packet with a bad CRC
    if (pkt.instruction == dxl::kStatus) continue;
    out += handle(pkt.params, pkt.id, pkt.instruction);
  }
  return out;
}

std::unique_ptr<SerialEmulator> make_dynamixel_emulator(const std::vector<DynamixelServoConfig>& servos,
                                                        const EmulatorOptions& options) {
  return std::make_unique<SerialEmulator>(std::make_unique<DynamixelModel>(servos), options);
}

}  // namespace eyehand::rig::emulators

#include "rig/backends/dynamixel/dynamixel_backend.h"

#include "rig/backends/common/device_joints.h"
#include "rig/backends/common/operator_prompt.h"
#include "rig/backends/common/tick_pacer.h"
#include "rig/backends/dynamixel/dynamixel_bus.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

namespace eyehand::rig {
namespace {

using namespace dynamixel;
using Clock = std::chrono::steady_clock;

struct ServoJoint {
  std::string name;
  std::uint8_t id = 1;
  device::JointMapping map;
  Params section;
  double max_velocity = 0;  // joint rad/s (m/s), 0: the servo's limit
  bool prismatic = false;   // a linear joint (a gripper finger): gear_ratio is motor rad per m
  double goal_current = 0;  // A; > 0: current-based position mode, pushing with at most this
  std::uint8_t mode() const { return goal_current > 0 ? kCurrentBasedPositionMode : kPositionMode; }
};

// What configure read from a servo: nothing is written to it before activation.
struct ServoFound {
  std::uint16_t model_number = 0;
  std::uint8_t firmware = 0, baud_index = 0, return_delay = 0, mode = 0, status_level = 2, torque = 0, hardware_error = 0;
  std::uint16_t current_limit = 0;
};

class DynamixelBackend;

class DynamixelGroup : public JointGroup {
 public:
  DynamixelGroup(const ComponentContext& ctx, DynamixelBackend& backend);
  ~DynamixelGroup() override;

  const std::vector<ServoJoint>& joints() const { return joints_; }
  // The bus's latest measurement for this group (backend thread of control: step()).
  void publish(const std::vector<double>& position, const std::vector<double>& velocity, const std::vector<double>& effort,
               std::int64_t stamp_ns);
  void set_health(Status s) { health_ = std::move(s); }
  bool has_goal() const { return !goal_.empty(); }
  const std::vector<std::int32_t>& goal_counts() const { return goal_; }
  // The servo was re-armed at `counts`: make that its goal until the next command.
  void hold_counts(std::size_t joint, std::int32_t counts) {
    if (joint < goal_.size()) goal_[joint] = counts;
  }
  // A servo that lost torque and was not re-armed gets no goals until the group is
  // activated again.
  void disarm(std::size_t joint) { disarmed_.at(joint) = true; }
  bool disarmed(std::size_t joint) const { return disarmed_.at(joint); }

 protected:
  void do_configure() override;
  void do_activate() override;
  void do_cleanup() override;
  Status do_read(JointGroupState& state) override;
  Status do_write(const std::vector<double>& targets) override;
  Status do_halt(const std::vector<double>& hold) override;

 private:
  void arm(std::size_t joint, const ServoFound& found, std::int32_t present);
  DynamixelBackend& backend_;
  std::vector<ServoJoint> joints_;
  JointGroupState sample_;
  bool have_sample_ = false;
  Status health_;
  std::vector<std::int32_t> goal_;
  std::vector<bool> disarmed_;
};

class DynamixelBackend : public Backend {
 public:
  explicit DynamixelBackend(const BackendContext& ctx) : bus_(read_options(ctx.params)), pacer_(ctx.tick_seconds), tick_s_(ctx.tick_seconds) {
    pace_ = ctx.params.get<bool>("pace", true);
    release_ = ctx.params.get<bool>("release", false);
    rearm_ = ctx.params.get<bool>("rearm", false);
    ctx.params.finish();
  }

  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    return std::make_unique<DynamixelGroup>(ctx, *this);
  }

  // The goals written this tick go out, then the state is read (one tick of wall time
  // after the last, when pacing).
  Status step() override {
    if (pace_) pacer_.wait();
    std::lock_guard lock(mutex_);
    return cycle(true);
  }

  void halt_now() noexcept override {
    try {
      std::lock_guard lock(mutex_);
      halted_ = true;
      std::vector<std::uint8_t> ids;
      Bytes data;
      // Only what the bus mutex guards is touched here: the groups' goals belong to the
      // loop's thread, whose emergency_stop() sets them to the same hold later.
      for (DynamixelGroup* g : groups_) {
        for (std::size_t i = 0; i < g->joints().size(); ++i) {
          const auto it = present_.find(g->joints()[i].id);
          if (it == present_.end() || g->disarmed(i)) continue;
          ids.push_back(g->joints()[i].id);
          put_u32(data, static_cast<std::uint32_t>(it->second));
        }
      }
      if (!ids.empty()) (void)bus_.sync_write(kGoalPosition, 4, ids, data);
    } catch (...) {
    }
  }
  // Goals go out again (a new activation after a halt).
  void resume() { halted_ = false; }

  void release_now() noexcept override {
    try {
      std::lock_guard lock(mutex_);
      std::vector<std::uint8_t> ids;
      for (DynamixelGroup* g : groups_)
        for (const auto& j : g->joints()) ids.push_back(j.id);
      if (ids.empty()) return;
      const Bytes off(ids.size(), 0);
      (void)bus_.sync_write(kTorqueEnable, 1, ids, off);
      released_ = true;
    } catch (...) {
    }
  }

  void add(DynamixelGroup* g) {
    std::lock_guard lock(mutex_);
    groups_.push_back(g);
  }
  void remove(DynamixelGroup* g) {
    std::lock_guard lock(mutex_);
    groups_.erase(std::remove(groups_.begin(), groups_.end(), g), groups_.end());
  }
  Bus& bus() { return bus_; }
  // Every use of the bus holds it: release_now() comes from another thread.
  std::recursive_mutex& mutex() { return mutex_; }
  bool release_on_cleanup() const { return release_; }
  bool released() const { return released_; }

  // Sends the goals of every configured group (when `write_goals`), then reads every
  // configured servo's velocity, position, torque and hardware error state.
  Status cycle(bool write_goals) {
    std::vector<DynamixelGroup*> live;
    for (DynamixelGroup* g : groups_) {
      if (g->lifecycle_state() != LifecycleState::kUnconfigured || configuring_ == g) live.push_back(g);
    }
    if (live.empty()) return Status::ok();
    Status s = exchange(live, write_goals);
    for (DynamixelGroup* g : live) g->set_health(s);
    return s;
  }

  // Whether the last cycle() read every servo's state (its status then is about what the
  // servos reported: an alert, lost torque).
  bool read_everything() const { return read_everything_; }
  // Set while a group configures, so that cycle() reads it before it is inactive.
  DynamixelGroup* configuring_ = nullptr;

  std::string info_json() const override {
    nlohmann::json j{{"port", bus_.options().port}, {"baud", bus_.options().baud}};
    for (const auto& [id, found] : found_) j["servos"][std::to_string(id)] = found;
    std::size_t servos = 0;
    double delay = 0;
    for (const auto& [id, found] : found_) {
      ++servos;
      delay = std::max(delay, found.value("return_delay_us", 0.0) * 1e-6);
    }
    // The bus alone (no adapter latency: probe adds the port's latency timer).
    j["tick_bus_ms"] = tick_bus_seconds(servos, bus_.options().baud, delay, 0.0) * 1e3;
    j["tick_ms"] = tick_s_ * 1e3;
    j["warnings"] = warnings_;
    return j.dump();
  }
  // What a servo said about itself (model number, firmware, settings), for probe and manifests.
  void found(std::uint8_t id, nlohmann::json info) { found_[id] = std::move(info); }
  // A misconfiguration named with its fix; printed once on stderr, listed by probe.
  void warn(const std::string& message) {
    if (std::find(warnings_.begin(), warnings_.end(), message) != warnings_.end()) return;
    warnings_.push_back(message);
    std::cerr << "eyehand: warning: " << message << "\n";
  }
  double tick_seconds() const { return tick_s_; }

 private:
  static BusOptions read_options(const Params& p) {
    BusOptions o;
    o.port = p.require<std::string>("port");
    o.baud = static_cast<unsigned>(p.get<int>("baud", 1000000));
    try {
      serial::check_baud_rate(o.baud);
    } catch (const std::invalid_argument& e) {
      p.fail("baud", e.what());
    }
    o.timeout_s = p.get<double>("timeout", 0.05);
    if (!(o.timeout_s > 0 && o.timeout_s <= 10)) p.fail("timeout", "expected a deadline in (0, 10] s, got " + std::to_string(o.timeout_s));
    o.retries = p.get<int>("retries", 1);
    if (o.retries < 0 || o.retries > 10) p.fail("retries", "expected 0..10, got " + std::to_string(o.retries));
    return o;
  }

  // A servo found with torque off while its group is active: it lost power (a lab's
  // e-stop cuts motor power) or rebooted. Re-armed only when the rig file says so or
  // the operator confirms; otherwise it stays limp and every tick says so.
  Status lost_torque(DynamixelGroup& g, std::size_t index, std::int32_t position) {
    const ServoJoint& j = g.joints()[index];
    const std::string who = bus_.where() + ": servo ID " + std::to_string(j.id) + " (" + j.name + ")";
    if (g.disarmed(index)) {
      return {StatusCode::kDeviceError, who + " lost torque (power cycle, reboot or e-stop) and is not re-armed; set rearm: true in "
                                              "the rig's dynamixel section, or restart the run, to arm it again"};
    }
    const bool yes = rearm_ || device::operator_confirms(who + " lost torque (power cycle, reboot or e-stop). Re-arm it where it "
                                                                "stands now?");
    if (!yes) {
      g.disarm(index);
      return {StatusCode::kDeviceError, who + " had torque off while active (power cycle, reboot or e-stop); not re-armed without "
                                              "confirmation (rearm: true in the rig's dynamixel section re-arms by itself)"};
    }
    Bytes here;
    put_u32(here, static_cast<std::uint32_t>(position));
    if (Status w = bus_.write(j.id, kGoalPosition, here); w) (void)bus_.write_u8(j.id, kTorqueEnable, 1);
    g.hold_counts(index, position);
    return {StatusCode::kDeviceError, who + " had torque off while active (power cycle, reboot or e-stop); re-armed holding where it is"};
  }

  Status exchange(const std::vector<DynamixelGroup*>& live, bool write_goals) {
    read_everything_ = false;
    if (write_goals && !halted_) {  // halted: the servos hold where halt_now() put them
      std::vector<std::uint8_t> ids;
      Bytes data;
      for (DynamixelGroup* g : live) {
        if (!g->is_active() || !g->has_goal()) continue;
        for (std::size_t i = 0; i < g->joints().size(); ++i) {
          if (g->disarmed(i)) continue;
          ids.push_back(g->joints()[i].id);
          put_u32(data, static_cast<std::uint32_t>(g->goal_counts()[i]));
        }
      }
      if (!ids.empty()) {
        if (Status s = bus_.sync_write(kGoalPosition, 4, ids, data); !s) return s;
      }
    }
    std::vector<std::uint8_t> ids;
    for (DynamixelGroup* g : live) {
      for (const auto& j : g->joints()) ids.push_back(j.id);
    }
    std::map<std::uint8_t, ServoReply> state, flags;
    Clock::time_point sent, received;
    if (Status s = bus_.transact(sync_read(kPresentVelocity, 8, ids), ids, state, &sent, &received); !s) return s;
    if (Status s = bus_.transact(sync_read(kTorqueEnable, 7, ids), ids, flags); !s) return s;
    const std::int64_t stamp = std::chrono::duration_cast<std::chrono::nanoseconds>((sent + (received - sent) / 2).time_since_epoch()).count();
    for (const std::uint8_t id : ids) {
      if (state[id].data.size() != 8 || flags[id].data.size() != 7) {
        return {StatusCode::kDeviceError, bus_.where() + ": servo ID " + std::to_string(id) + " sent a short reply to SYNC READ"};
      }
    }
    read_everything_ = true;
    Status problem;
    for (DynamixelGroup* g : live) {
      std::vector<double> q, v, e;
      for (std::size_t i = 0; i < g->joints().size(); ++i) {
        const ServoJoint& j = g->joints()[i];
        const ServoReply& r = state[j.id];
        const ServoReply& f = flags[j.id];
        if (r.data.size() != 8 || f.data.size() != 7) {
          return {StatusCode::kDeviceError, bus_.where() + ": servo ID " + std::to_string(j.id) + " sent a short reply to SYNC READ"};
        }
        if (((r.error | f.error) & kHardwareAlertBit) && problem.is_ok()) {
          std::ostringstream msg;
          const std::uint8_t hw = f.data[kHardwareErrorStatus - kTorqueEnable];
          const std::string names = hardware_error_names(hw);
          msg << bus_.where() << ": servo ID " << int(j.id) << " (" << j.name << ") hardware alert, hardware error status 0x"
              << std::hex << int(hw) << (names.empty() ? "" : " (" + names + ")") << std::dec
              << "; clear it with eyehand probe --rig RIG --reboot " << int(j.id) << " (the servo comes back with torque off)";
          problem = Status(StatusCode::kDeviceError, msg.str());
        }
        const auto pos = static_cast<std::int32_t>(get_u32(r.data, 4));
        present_[j.id] = pos;
        if (g->is_active() && f.data[0] == 0 && !released_ && !(f.data[kHardwareErrorStatus - kTorqueEnable])) {
          Status lost = lost_torque(*g, i, pos);
          if (problem.is_ok()) problem = lost;
        }
        const auto vel = static_cast<std::int32_t>(get_u32(r.data, 0));
        q.push_back(j.map.to_joint((pos - kCentreCount) * kRadPerCount));
        v.push_back(j.map.sign * vel * kVelocityUnit / j.map.gear_ratio);
        e.push_back(0.0);  // the servo measures current, not torque
      }
      g->publish(q, v, e, stamp);
    }
    return problem;
  }

  Bus bus_;
  device::TickPacer pacer_;
  double tick_s_;
  bool pace_ = true, release_ = false, rearm_ = false;
  bool released_ = false;
  bool halted_ = false;  // by halt_now(): no goals until an activation
  bool read_everything_ = false;
  std::map<std::uint8_t, std::int32_t> present_;  // counts, the last measured
  std::recursive_mutex mutex_;
  std::vector<DynamixelGroup*> groups_;
  std::map<std::uint8_t, nlohmann::json> found_;
  std::vector<std::string> warnings_;
};

DynamixelGroup::DynamixelGroup(const ComponentContext& ctx, DynamixelBackend& backend) : JointGroup(ctx.name), backend_(backend) {
  const Params joints = ctx.params.section("joints");
  if (!joints.node().IsMap() || joints.node().size() == 0) {
    ctx.params.fail("joints", "expected a map of joint name to {id, sign, offset, gear_ratio, lower, upper, max_velocity, goal_current}");
  }
  for (const auto& kv : joints.node()) {
    ServoJoint j;
    j.name = kv.first.as<std::string>();
    j.section = joints.section(j.name);
    const int id = j.section.require<int>("id");
    if (id < 0 || id > 252) j.section.fail("id", "expected a servo ID in 0..252, got " + std::to_string(id));
    j.id = static_cast<std::uint8_t>(id);
    j.map = device::read_mapping(j.section);
    j.max_velocity = j.section.get<double>("max_velocity", 0.0);
    j.prismatic = j.section.get<bool>("prismatic", false);
    if (!(j.max_velocity >= 0)) j.section.fail("max_velocity", "expected >= 0 rad/s");
    j.goal_current = j.section.get_in<double>("goal_current", 0.0, 0.0, 10.0, "A");
    j.section.accept("lower");
    j.section.accept("upper");
    j.section.finish();
    for (const auto& other : joints_) {
      if (other.id == j.id) j.section.fail("id", "servo ID " + std::to_string(id) + " is also joint '" + other.name + "'");
    }
    joints_.push_back(std::move(j));
  }
  disarmed_.assign(joints_.size(), false);
  ctx.params.finish();
  backend_.add(this);
}

DynamixelGroup::~DynamixelGroup() { backend_.remove(this); }

namespace {
std::string milliseconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", s * 1e3);
  return b;
}

// Reads what a servo is set to; writes nothing. Throws naming the servo and, for a servo
// that answers PING but not READ, its status return level.
ServoFound read_servo(Bus& bus, const ServoJoint& j, ServoReply& limits, ServoReply& vlimit) {
  ServoFound f;
  const std::string who = "servo ID " + std::to_string(j.id) + " (" + j.name + ")";
  if (Status s = bus.ping(j.id, f.model_number, f.firmware); !s) {
    throw std::runtime_error(s.message() + "; check its ID, the bus's baud rate (eyehand scan --port " + bus.options().port +
                             " finds both), its power and its cable");
  }
  ServoReply eeprom, ram, current;
  Status s = bus.read(j.id, kModelNumber, 12, eeprom);
  if (!s) {
    throw std::runtime_error(bus.where() + ": " + who + " answers PING but not READ: its Status Return Level (address 68) is 0; "
                             "set it to 2 (DYNAMIXEL Wizard, or a WRITE of 2 to address 68 after each power-up)");
  }
  f.baud_index = eeprom.data[kBaudRate];
  f.return_delay = eeprom.data[kReturnDelayTime];
  f.mode = eeprom.data[kOperatingMode];
  if (s) s = bus.read(j.id, kCurrentLimit, 2, current);
  if (s) s = bus.read(j.id, kVelocityLimit, 4, vlimit);
  if (s) s = bus.read(j.id, kMaxPositionLimit, 8, limits);
  if (s) s = bus.read(j.id, kTorqueEnable, 7, ram);
  if (!s) throw std::runtime_error(who + ": " + s.message());
  f.current_limit = get_u16(current.data, 0);
  f.torque = ram.data[0];
  f.status_level = ram.data[kStatusReturnLevel - kTorqueEnable];
  f.hardware_error = ram.data[kHardwareErrorStatus - kTorqueEnable];
  return f;
}
}  // namespace

void DynamixelGroup::do_configure() {
  std::lock_guard lock(backend_.mutex());
  Bus& bus = backend_.bus();
  if (Status s = bus.open(); !s) throw std::runtime_error("joint group '" + name() + "': " + s.message());
  JointGroupSpec spec;
  for (const auto& j : joints_) {
    ServoReply limits, vlimit;
    ServoFound f;
    try {
      f = read_servo(bus, j, limits, vlimit);
    } catch (const std::exception& e) {
      throw std::runtime_error("joint group '" + name() + "', joint '" + j.name + "': " + e.what());
    }
    bus.set_status_return_level(j.id, f.status_level);
    const std::string who = "servo ID " + std::to_string(j.id) + " (" + j.name + ")";
    backend_.found(j.id, {{"joint", j.name}, {"model_number", f.model_number}, {"firmware", f.firmware},
                          {"operating_mode", f.mode}, {"return_delay_us", 2.0 * f.return_delay}, {"status_return_level", f.status_level},
                          {"torque", f.torque != 0}, {"hardware_error", f.hardware_error}});
    if (f.return_delay > 0) {
      backend_.warn(bus.where() + ": " + who + " waits " + std::to_string(2 * f.return_delay) +
                    " us before every reply (Return Delay Time " + std::to_string(f.return_delay) + (f.return_delay == 250 ? ", the factory's" : "") +
                    "), paid twice a tick; set address 9 to 0 (DYNAMIXEL Wizard, torque off)");
    }
    if (f.status_level < 2) {
      backend_.warn(bus.where() + ": " + who + " has Status Return Level " + std::to_string(f.status_level) +
                    " (replies to PING and READ only): its writes go unconfirmed; set address 68 to 2");
    }
    if (f.hardware_error) {
      const std::string names = hardware_error_names(f.hardware_error);
      backend_.warn(bus.where() + ": " + who + " has a latched hardware error 0x" + [&] {
        std::ostringstream o;
        o << std::hex << int(f.hardware_error);
        return o.str();
      }() + (names.empty() ? "" : " (" + names + ")") + "; clear it with eyehand probe --rig RIG --reboot " + std::to_string(j.id));
    }
    if (f.mode != j.mode()) {
      backend_.warn(bus.where() + ": " + who + " is in operating mode " + std::to_string(f.mode) + " (" + operating_mode_name(f.mode) +
                    "); activation sets " + std::to_string(j.mode()) + " (" + operating_mode_name(j.mode()) + ")" +
                    (f.torque ? ", which needs its torque off first: eyehand will not switch it off" : ""));
    }
    if (j.goal_current > 0 && j.goal_current >= f.current_limit * kCurrentUnit) {
      throw std::runtime_error(bus.where() + ": " + who + ": goal_current " + std::to_string(j.goal_current) +
                               " A is not below the servo's Current Limit " + std::to_string(f.current_limit * kCurrentUnit) +
                               " A: holding an object would be an overload");
    }
    JointSpec js;
    js.name = j.name;
    js.kind = j.prismatic ? JointKind::kPrismatic : JointKind::kRevolute;
    const auto hi = static_cast<std::int32_t>(get_u32(limits.data, 0)), lo = static_cast<std::int32_t>(get_u32(limits.data, 4));
    device::device_limits(j.map, (lo - kCentreCount) * kRadPerCount, (hi - kCentreCount) * kRadPerCount, js.lower, js.upper);
    device::narrow_limits(j.section, js.lower, js.upper);
    const double servo_v = get_u32(vlimit.data, 0) * kVelocityUnit / j.map.gear_ratio;
    js.max_velocity = j.max_velocity > 0 ? std::min(j.max_velocity, servo_v) : servo_v;
    spec.joints.push_back(js);
  }
  const double tick = tick_bus_seconds(joints_.size(), bus.options().baud, 0, 0);
  if (tick > backend_.tick_seconds()) {
    backend_.warn(bus.where() + ": one tick of this group's bus traffic takes " + milliseconds(tick) + " ms at " +
                  std::to_string(bus.options().baud) + " baud, longer than the " + milliseconds(backend_.tick_seconds()) +
                  " ms tick; raise the servos' and the bus's baud rate (1000000 or more)");
  }
  set_spec(std::move(spec));
  backend_.configuring_ = this;
  const Status s = backend_.cycle(false);
  backend_.configuring_ = nullptr;
  // A latched alert is reported (the warning above, every tick's status), not a reason
  // the rig cannot open: probe must show it, and reboot it.
  if (!s && !backend_.read_everything()) throw std::runtime_error("joint group '" + name() + "': cannot read the servos: " + s.message());
}

// One servo taken into the group's command: its mode if it differs (only while its torque
// is off: that is EEPROM), its goal set to where it stands, its profile velocity and goal
// current, then torque on. A servo already holding keeps holding throughout.
void DynamixelGroup::arm(std::size_t index, const ServoFound& f, std::int32_t present) {
  Bus& bus = backend_.bus();
  const ServoJoint& j = joints_[index];
  const std::string who = "servo ID " + std::to_string(j.id) + " (" + j.name + ")";
  Status s;
  if (f.mode != j.mode()) {
    if (f.torque) {
      throw std::runtime_error(bus.where() + ": " + who + " is in operating mode " + std::to_string(f.mode) + " (" +
                               operating_mode_name(f.mode) + ") with its torque on; changing it to " + std::to_string(j.mode()) +
                               " needs the torque off, which would let the joint fall: support the joint and power-cycle the servo "
                               "(it comes up with torque off), then run again");
    }
    s = bus.write_u8(j.id, kOperatingMode, j.mode());
  }
  Bytes here;
  put_u32(here, static_cast<std::uint32_t>(present));
  if (s) s = bus.write(j.id, kGoalPosition, here);
  const auto units = static_cast<std::uint32_t>(std::ceil(spec().joints[index].max_velocity * j.map.gear_ratio / kVelocityUnit));
  if (s) s = bus.write_u32(j.id, kProfileVelocity, std::max<std::uint32_t>(1, units));
  if (s && j.goal_current > 0) {
    Bytes current;
    put_u16(current, static_cast<std::uint16_t>(std::lround(j.goal_current / kCurrentUnit)));
    s = bus.write(j.id, kGoalCurrent, current);
  }
  if (s && !f.torque) s = bus.write_u8(j.id, kTorqueEnable, 1);
  if (!s) throw std::runtime_error("joint group '" + name() + "', " + who + ": cannot arm: " + s.message());
}

void DynamixelGroup::do_activate() {
  std::lock_guard lock(backend_.mutex());
  backend_.resume();
  if (Status s = backend_.cycle(false); !s) throw std::runtime_error("joint group '" + name() + "': " + s.message());
  JointGroup::do_activate();  // goal = measured position
  disarmed_.assign(joints_.size(), false);
  Bus& bus = backend_.bus();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    ServoReply mode, ram;
    Status s = bus.read(joints_[i].id, kOperatingMode, 1, mode);
    if (s) s = bus.read(joints_[i].id, kTorqueEnable, 1, ram);
    if (!s) throw std::runtime_error("joint group '" + name() + "': " + s.message());
    ServoFound f;
    f.mode = mode.data[0];
    f.torque = ram.data[0];
    arm(i, f, goal_[i]);
  }
}

void DynamixelGroup::do_cleanup() {
  // The servos hold where they are unless the rig file asks to let go: an arm released
  // under gravity falls.
  if (backend_.release_on_cleanup()) {
    std::lock_guard lock(backend_.mutex());
    for (const auto& j : joints_) (void)backend_.bus().write_u8(j.id, kTorqueEnable, 0);
  }
  goal_.clear();
  have_sample_ = false;
}

void DynamixelGroup::publish(const std::vector<double>& position, const std::vector<double>& velocity, const std::vector<double>& effort,
                             std::int64_t stamp_ns) {
  sample_.position = position;
  sample_.velocity = velocity;
  sample_.effort = effort;
  sample_.stamp.time_ns = stamp_ns;
  sample_.stamp.domain = ClockDomain::kHostSteady;
  ++sample_.stamp.sequence;
  have_sample_ = true;
}

Status DynamixelGroup::do_read(JointGroupState& state) {
  if (!have_sample_) return {StatusCode::kNoData, "joint group '" + name() + "': no measurement yet"};
  state = sample_;
  if (!health_) return {health_.code(), "joint group '" + name() + "': " + health_.message()};
  return Status::ok();
}

Status DynamixelGroup::do_write(const std::vector<double>& targets) {
  std::vector<std::int32_t> goal(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    goal[i] = static_cast<std::int32_t>(std::lround(joints_[i].map.to_motor(targets[i]) / kRadPerCount)) + kCentreCount;
  }
  goal_ = std::move(goal);
  return Status::ok();
}

Status DynamixelGroup::do_halt(const std::vector<double>& hold) {
  // Sent now, not at the next step: the run may end before there is one.
  if (Status s = do_write(hold); !s) return s;
  std::lock_guard lock(backend_.mutex());
  std::vector<std::uint8_t> ids;
  Bytes data;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (disarmed_[i]) continue;
    ids.push_back(joints_[i].id);
    put_u32(data, static_cast<std::uint32_t>(goal_[i]));
  }
  if (ids.empty()) return Status::ok();
  return backend_.bus().sync_write(kGoalPosition, 4, ids, data);
}

}  // namespace

std::unique_ptr<Backend> make_dynamixel_backend(const BackendContext& context) {
  return std::make_unique<DynamixelBackend>(context);
}

}  // namespace eyehand::rig

#include "rig/backends/dynamixel/dynamixel_backend.h"

#include "rig/backends/common/device_joints.h"
#include "rig/backends/common/tick_pacer.h"
#include "rig/backends/dynamixel/dynamixel_bus.h"

#include <algorithm>
#include <cmath>
#include <map>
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
};

class DynamixelBackend;

class DynamixelGroup : public JointGroup {
 public:
  DynamixelGroup(const ComponentContext& ctx, DynamixelBackend& backend);
  ~DynamixelGroup() override;

  const std::vector<ServoJoint>& joints() const { return joints_; }
  // The bus's latest measurement for this group (backend thread of control: step()).
  void publish(const std::vector<double>& position, const std::vector<double>& velocity, std::int64_t stamp_ns);
  void set_health(Status s) { health_ = std::move(s); }
  bool has_goal() const { return !goal_.empty(); }
  const std::vector<std::int32_t>& goal_counts() const { return goal_; }
  // The servo was re-armed at `counts`: make that its goal until the next command.
  void hold_counts(std::size_t joint, std::int32_t counts) {
    if (joint < goal_.size()) goal_[joint] = counts;
  }

 protected:
  void do_configure() override;
  void do_activate() override;
  void do_cleanup() override;
  Status do_read(JointGroupState& state) override;
  Status do_write(const std::vector<double>& targets) override;

 private:
  DynamixelBackend& backend_;
  std::vector<ServoJoint> joints_;
  JointGroupState sample_;
  bool have_sample_ = false;
  Status health_;
  std::vector<std::int32_t> goal_;
};

class DynamixelBackend : public Backend {
 public:
  explicit DynamixelBackend(const BackendContext& ctx) : bus_(read_options(ctx.params)), pacer_(ctx.tick_seconds) {
    pace_ = ctx.params.get<bool>("pace", true);
    ctx.params.finish();
  }

  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    return std::make_unique<DynamixelGroup>(ctx, *this);
  }

  // The goals written this tick go out, then the state is read (one tick of wall time
  // after the last, when pacing).
  Status step() override {
    if (pace_) pacer_.wait();
    return cycle(true);
  }

  void add(DynamixelGroup* g) { groups_.push_back(g); }
  void remove(DynamixelGroup* g) { groups_.erase(std::remove(groups_.begin(), groups_.end(), g), groups_.end()); }
  Bus& bus() { return bus_; }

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

  Status torque(const std::vector<ServoJoint>& joints, bool on) {
    for (const auto& j : joints) {
      if (Status s = bus_.write_u8(j.id, kTorqueEnable, on ? 1 : 0); !s) return s;
    }
    return Status::ok();
  }

  // Set while a group configures, so that cycle() reads it before it is inactive.
  DynamixelGroup* configuring_ = nullptr;

  std::string info_json() const override {
    nlohmann::json j{{"port", bus_.options().port}, {"baud", bus_.options().baud}};
    for (const auto& [id, found] : found_) j["servos"][std::to_string(id)] = found;
    return j.dump();
  }
  // What a servo said about itself (model number, firmware), for probe and manifests.
  void found(std::uint8_t id, nlohmann::json info) { found_[id] = std::move(info); }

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

  Status exchange(const std::vector<DynamixelGroup*>& live, bool write_goals) {
    if (write_goals) {
      std::vector<std::uint8_t> ids;
      Bytes data;
      for (DynamixelGroup* g : live) {
        if (!g->is_active() || !g->has_goal()) continue;
        for (std::size_t i = 0; i < g->joints().size(); ++i) {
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
    Status problem;
    for (DynamixelGroup* g : live) {
      std::vector<double> q, v;
      for (const auto& j : g->joints()) {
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
              << std::hex << int(hw) << (names.empty() ? "" : " (" + names + ")") << "; reboot the servo to clear it";
          problem = Status(StatusCode::kDeviceError, msg.str());
        }
        const auto pos = static_cast<std::int32_t>(get_u32(r.data, 4));
        if (g->is_active() && f.data[0] == 0) {
          // The servo lost power or rebooted: it holds where it is now, torque back on.
          if (problem.is_ok()) {
            problem = Status(StatusCode::kDeviceError, bus_.where() + ": servo ID " + std::to_string(j.id) + " (" + j.name +
                                                           ") had torque off while active (power cycle or reboot); holding where it is");
          }
          Bytes here;
          put_u32(here, static_cast<std::uint32_t>(pos));
          if (Status w = bus_.write(j.id, kGoalPosition, here); w) (void)bus_.write_u8(j.id, kTorqueEnable, 1);
          g->hold_counts(static_cast<std::size_t>(&j - g->joints().data()), pos);
        }
        const auto vel = static_cast<std::int32_t>(get_u32(r.data, 0));
        q.push_back(j.map.to_joint((pos - kCentreCount) * kRadPerCount));
        v.push_back(j.map.sign * vel * kVelocityUnit / j.map.gear_ratio);
      }
      g->publish(q, v, stamp);
    }
    return problem;
  }

  Bus bus_;
  device::TickPacer pacer_;
  bool pace_ = true;
  std::vector<DynamixelGroup*> groups_;
  std::map<std::uint8_t, nlohmann::json> found_;
};

DynamixelGroup::DynamixelGroup(const ComponentContext& ctx, DynamixelBackend& backend) : JointGroup(ctx.name), backend_(backend) {
  const Params joints = ctx.params.section("joints");
  if (!joints.node().IsMap() || joints.node().size() == 0) {
    ctx.params.fail("joints", "expected a map of joint name to {id, sign, offset, gear_ratio, lower, upper, max_velocity}");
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
    j.section.accept("lower");
    j.section.accept("upper");
    j.section.finish();
    for (const auto& other : joints_) {
      if (other.id == j.id) j.section.fail("id", "servo ID " + std::to_string(id) + " is also joint '" + other.name + "'");
    }
    joints_.push_back(std::move(j));
  }
  ctx.params.finish();
  backend_.add(this);
}

DynamixelGroup::~DynamixelGroup() { backend_.remove(this); }

void DynamixelGroup::do_configure() {
  Bus& bus = backend_.bus();
  if (Status s = bus.open(); !s) throw std::runtime_error("joint group '" + name() + "': " + s.message());
  JointGroupSpec spec;
  for (const auto& j : joints_) {
    ServoReply limits, vlimit, model, firmware;
    Status s = bus.read(j.id, kModelNumber, 2, model);
    if (s) s = bus.read(j.id, kFirmwareVersion, 1, firmware);
    if (s) {
      backend_.found(j.id, {{"joint", j.name}, {"model_number", get_u16(model.data, 0)}, {"firmware", firmware.data[0]}});
    }
    if (s) s = bus.read(j.id, kMaxPositionLimit, 8, limits);
    if (s) s = bus.read(j.id, kVelocityLimit, 4, vlimit);
    // Position control, with the profile velocity the rig file allows (EEPROM writes need torque off).
    if (s) s = bus.write_u8(j.id, kTorqueEnable, 0);
    if (s) s = bus.write_u8(j.id, kOperatingMode, 3);
    JointSpec js;
    js.name = j.name;
    js.kind = j.prismatic ? JointKind::kPrismatic : JointKind::kRevolute;
    if (s) {
      const auto hi = static_cast<std::int32_t>(get_u32(limits.data, 0)), lo = static_cast<std::int32_t>(get_u32(limits.data, 4));
      device::device_limits(j.map, (lo - kCentreCount) * kRadPerCount, (hi - kCentreCount) * kRadPerCount, js.lower, js.upper);
      device::narrow_limits(j.section, js.lower, js.upper);
      const double servo_v = get_u32(vlimit.data, 0) * kVelocityUnit / j.map.gear_ratio;
      js.max_velocity = j.max_velocity > 0 ? std::min(j.max_velocity, servo_v) : servo_v;
      const auto units = static_cast<std::uint32_t>(std::ceil(js.max_velocity * j.map.gear_ratio / kVelocityUnit));
      s = bus.write_u32(j.id, kProfileVelocity, std::max<std::uint32_t>(1, units));
    }
    if (!s) throw std::runtime_error("joint group '" + name() + "', joint '" + j.name + "': " + s.message());
    spec.joints.push_back(js);
  }
  set_spec(std::move(spec));
  backend_.configuring_ = this;
  const Status s = backend_.cycle(false);
  backend_.configuring_ = nullptr;
  if (!s) throw std::runtime_error("joint group '" + name() + "': cannot read the servos: " + s.message());
}

void DynamixelGroup::do_activate() {
  if (Status s = backend_.cycle(false); !s) throw std::runtime_error("joint group '" + name() + "': " + s.message());
  JointGroup::do_activate();  // goal = measured position
  Bytes data;
  std::vector<std::uint8_t> ids;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    ids.push_back(joints_[i].id);
    put_u32(data, static_cast<std::uint32_t>(goal_[i]));
  }
  Status s = backend_.bus().sync_write(kGoalPosition, 4, ids, data);
  if (s) s = backend_.torque(joints_, true);
  if (!s) throw std::runtime_error("joint group '" + name() + "': cannot enable torque: " + s.message());
}

void DynamixelGroup::do_cleanup() {
  // Torque off: the servos are released as they were found.
  (void)backend_.torque(joints_, false);
  goal_.clear();
  have_sample_ = false;
}

void DynamixelGroup::publish(const std::vector<double>& position, const std::vector<double>& velocity, std::int64_t stamp_ns) {
  sample_.position = position;
  sample_.velocity = velocity;
  sample_.effort.assign(position.size(), 0.0);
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

}  // namespace

std::unique_ptr<Backend> make_dynamixel_backend(const BackendContext& context) {
  return std::make_unique<DynamixelBackend>(context);
}

}  // namespace eyehand::rig

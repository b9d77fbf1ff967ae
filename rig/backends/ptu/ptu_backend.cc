#include "rig/backends/ptu/ptu_backend.h"

#include "rig/backends/common/device_joints.h"
#include "rig/backends/common/tick_pacer.h"
#include "rig/backends/ptu/ptu_session.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace eyehand::rig {
namespace {

using namespace ptu;

struct AxisJoint {
  std::string name;
  device::JointMapping map;
  Params section;
  double max_velocity = 0, acceleration = 0;  // rad/s, rad/s^2 of the joint; 0: the unit's
};

class PtuBackend;

class PtuHead : public JointGroup {
 public:
  PtuHead(const ComponentContext& ctx, PtuBackend& backend);
  ~PtuHead() override;
  Session* session() { return session_.get(); }

 protected:
  void do_configure() override;
  void do_activate() override;
  void do_cleanup() override;
  Status do_read(JointGroupState& state) override;
  Status do_write(const std::vector<double>& targets) override;
  Status do_halt(const std::vector<double>& hold) override;

 private:
  double rad_per_count(int axis) const { return arcsec_to_rad(session_->info().resolution_arcsec[axis]); }
  PtuBackend& backend_;
  AxisJoint axes_[2];
  std::unique_ptr<Session> session_;
};

class PtuBackend : public Backend {
 public:
  explicit PtuBackend(const BackendContext& ctx) : pacer_(ctx.tick_seconds), tick_s_(ctx.tick_seconds) {
    const Params& p = ctx.params;
    pace_ = p.get<bool>("pace", true);
    options_.port = p.require<std::string>("port");
    options_.baud = static_cast<unsigned>(p.get<int>("baud", 9600));
    try {
      serial::check_baud_rate(options_.baud);
    } catch (const std::invalid_argument& e) {
      p.fail("baud", e.what());
    }
    options_.timeout_s = p.get<double>("timeout", 0.25);
    if (!(options_.timeout_s > 0 && options_.timeout_s <= 10)) {
      p.fail("timeout", "expected a deadline in (0, 10] s, got " + std::to_string(options_.timeout_s));
    }
    p.finish();
    // The loop's tick against the wire: a goal and a measurement of both axes per tick.
    const double wire = tick_wire_seconds(options_.baud, 0.0);
    if (wire > tick_s_) {
      char ms[64];
      std::snprintf(ms, sizeof ms, "%.1f ms at %u baud, longer than the %.1f ms tick", wire * 1e3, options_.baud, tick_s_ * 1e3);
      warnings_.push_back("PTU on '" + options_.port + "': a tick's commands and position query take " + ms +
                          ": every position is a tick old; set the unit's host port to 115200 with @(115200,0,T) "
                          "(PTU manual 4.7.1) and baud: 115200 here");
      std::cerr << "eyehand: warning: " << warnings_.back() << "\n";
    }
  }

  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    if (head_) ctx.params.fail("backend", "one PTU drives one joint group; '" + head_->name() + "' already uses it");
    auto g = std::make_unique<PtuHead>(ctx, *this);
    head_ = g.get();
    return g;
  }

  // The tick's commands are written; wait for a measurement that follows them.
  Status step() override {
    if (!head_ || !head_->session() || !head_->is_active()) return Status::ok();
    if (pace_) pacer_.wait();
    const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (!head_->session()->wait_for_sample(now, options_.timeout_s * 3)) {
      Sample s;
      const Status why = head_->session()->latest(s);
      return {StatusCode::kDeviceError, "PTU on '" + options_.port + "': no new position within " +
                                            std::to_string(options_.timeout_s * 3) + " s" + (why ? "" : ": " + why.message())};
    }
    return Status::ok();
  }

  std::string info_json() const override {
    nlohmann::json j{{"port", options_.port}, {"baud", options_.baud}};
    j["tick_wire_ms"] = tick_wire_seconds(options_.baud, 0.0) * 1e3;
    j["tick_ms"] = tick_s_ * 1e3;
    j["warnings"] = warnings_;
    if (head_ && head_->session()) {
      const UnitInfo& u = head_->session()->info();
      j["firmware"] = u.version;
      for (int a = 0; a < 2; ++a) {
        const char* axis = a == 0 ? "pan" : "tilt";
        j[axis] = {{"resolution_arcsec", u.resolution_arcsec[a]}, {"min_counts", u.min_counts[a]},
                   {"max_counts", u.max_counts[a]}, {"max_speed_counts_per_s", u.max_speed[a]}};
      }
    }
    return j.dump();
  }

  void halt_now() noexcept override {
    try {
      if (head_ && head_->session()) (void)head_->session()->halt(options_.timeout_s * 2);
    } catch (...) {
    }
  }

  void forget(PtuHead* g) {
    if (head_ == g) head_ = nullptr;
  }
  const SessionOptions& options() const { return options_; }

 private:
  SessionOptions options_;
  PtuHead* head_ = nullptr;
  device::TickPacer pacer_;
  double tick_s_;
  std::vector<std::string> warnings_;
  bool pace_ = true;
};

PtuHead::PtuHead(const ComponentContext& ctx, PtuBackend& backend) : JointGroup(ctx.name), backend_(backend) {
  const Params joints = ctx.params.section("joints");
  if (!joints.node().IsMap() || joints.node().size() != 2) {
    ctx.params.fail("joints", "expected two joints, pan then tilt, each {sign, offset, lower, upper, max_velocity, acceleration}");
  }
  int i = 0;
  for (const auto& kv : joints.node()) {
    AxisJoint& a = axes_[i++];
    a.name = kv.first.as<std::string>();
    a.section = joints.section(a.name);
    a.map = device::read_mapping(a.section);
    a.max_velocity = a.section.get<double>("max_velocity", 0.0);
    a.acceleration = a.section.get<double>("acceleration", 0.0);
    if (!(a.max_velocity >= 0)) a.section.fail("max_velocity", "expected >= 0 rad/s");
    if (!(a.acceleration >= 0)) a.section.fail("acceleration", "expected >= 0 rad/s^2");
    if (a.map.gear_ratio != 1.0) a.section.fail("gear_ratio", "a PTU reports its axes' own angles: gear_ratio must be 1");
    a.section.accept("lower");
    a.section.accept("upper");
    a.section.finish();
  }
  ctx.params.finish();
}

PtuHead::~PtuHead() { backend_.forget(this); }

void PtuHead::do_configure() {
  SessionOptions o = backend_.options();
  // Speeds and accelerations need the resolution: open once to learn it, then set them.
  session_ = std::make_unique<Session>(o);
  bool set_any = false;
  for (int a = 0; a < 2; ++a) {
    if (axes_[a].max_velocity > 0) {
      o.speed[a] = std::max(1L, std::min(session_->info().max_speed[a], std::lround(axes_[a].max_velocity / rad_per_count(a))));
      set_any = true;
    }
    if (axes_[a].acceleration > 0) {
      o.acceleration[a] = std::max(1L, std::lround(axes_[a].acceleration / rad_per_count(a)));
      set_any = true;
    }
  }
  if (set_any) {
    session_.reset();
    session_ = std::make_unique<Session>(o);
  }
  JointGroupSpec spec;
  for (int a = 0; a < 2; ++a) {
    const UnitInfo& u = session_->info();
    JointSpec j;
    j.name = axes_[a].name;
    device::device_limits(axes_[a].map, u.min_counts[a] * rad_per_count(a), u.max_counts[a] * rad_per_count(a), j.lower, j.upper);
    device::narrow_limits(axes_[a].section, j.lower, j.upper);
    j.max_velocity = (o.speed[a] > 0 ? o.speed[a] : u.max_speed[a]) * rad_per_count(a);
    spec.joints.push_back(j);
  }
  set_spec(std::move(spec));
  session_->start();
}

void PtuHead::do_activate() {
  session_->resume();  // goals again after a halt
  JointGroup::do_activate();
}

void PtuHead::do_cleanup() { session_.reset(); }

Status PtuHead::do_read(JointGroupState& state) {
  Sample s;
  const Status health = session_->latest(s);
  for (int a = 0; a < 2; ++a) {
    state.position[a] = axes_[a].map.to_joint(s.counts[a] * rad_per_count(a));
    state.velocity[a] = 0.0;  // the unit does not report it
    state.effort[a] = 0.0;
  }
  state.stamp.time_ns = s.stamp_ns;
  state.stamp.domain = ClockDomain::kHostSteady;
  state.stamp.sequence = s.sequence;
  if (!health) return {health.code(), "joint group '" + name() + "': " + health.message()};
  return Status::ok();
}

Status PtuHead::do_write(const std::vector<double>& targets) {
  long c[2];
  for (int a = 0; a < 2; ++a) {
    c[a] = std::lround(axes_[a].map.to_motor(targets[a]) / rad_per_count(a));
    c[a] = std::clamp(c[a], session_->info().min_counts[a], session_->info().max_counts[a]);
  }
  session_->set_goal(c[0], c[1]);
  return Status::ok();
}

Status PtuHead::do_halt(const std::vector<double>&) {
  // H stops the axes where they are now; a goal at the last measured position would
  // send them back by up to a tick's motion.
  return session_->halt(backend_.options().timeout_s * 2);
}

}  // namespace

std::unique_ptr<Backend> make_ptu_backend(const BackendContext& context) { return std::make_unique<PtuBackend>(context); }

}  // namespace eyehand::rig

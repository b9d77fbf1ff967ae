#include "rig/backends/mock/mock_joint_group.h"

#include <algorithm>
#include <cmath>

namespace eyehand::rig::mock {

namespace {

// Defaults for our rig's groups, so that a mock rig needs no joint lists.
JointGroupSpec default_spec(const std::string& group) {
  JointGroupSpec s;
  auto add = [&](const std::string& name, JointKind kind, double lo, double hi) {
    s.joints.push_back({name, kind, lo, hi, kind == JointKind::kPrismatic ? 0.1 : 1.0, 0.0});
  };
  if (group == "arm") {
    // The simulated rig's limits: +-170 deg on roll joints, +-115 deg on pitch joints.
    for (int i = 1; i <= 7; ++i) {
      const double limit = i % 2 == 1 ? 2.96705973 : 2.00712864;
      add("arm_joint_" + std::to_string(i), JointKind::kRevolute, -limit, limit);
    }
  } else if (group == "head") {
    add("head_pan_joint", JointKind::kRevolute, -2.96705973, 2.96705973);
    add("head_tilt_joint", JointKind::kRevolute, -1.04719755, 1.04719755);
  } else if (group == "gripper") {
    add("gripper_finger_left_joint", JointKind::kPrismatic, 0.0, 0.04);
    add("gripper_finger_right_joint", JointKind::kPrismatic, 0.0, 0.04);
  }
  return s;
}

std::vector<double> default_initial(const std::string& group, const JointGroupSpec& spec) {
  std::vector<double> q(spec.size(), 0.0);
  if (group == "arm" && q.size() >= 2) q[0] = -0.6, q[1] = 1.2;  // hand in front of the head
  if (group == "head" && q.size() >= 2) q[1] = -0.55;  // looking down at the table
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = std::clamp(q[i], spec.joints[i].lower, spec.joints[i].upper);
  return q;
}

}  // namespace

MockJointGroup::MockJointGroup(const ComponentContext& ctx, MockWorld& world, double tick_seconds)
    : JointGroup(ctx.name), world_(world), tick_seconds_(tick_seconds), seed_(ctx.seed) {
  const Params& p = ctx.params;
  spec_ = default_spec(ctx.name);
  if (p.has("joints") || spec_.joints.empty()) {
    const auto names = p.require<std::vector<std::string>>("joints");
    if (names.empty()) p.fail("joints", "expected at least one joint name");
    spec_.joints.clear();
    for (const auto& n : names) spec_.joints.push_back({n, JointKind::kRevolute, -M_PI, M_PI, 1.0, 0.0});
  }
  auto per_joint = [&](const std::string& key, auto setter) {
    if (!p.has(key)) {
      p.accept(key);
      return;
    }
    const auto v = p.require<std::vector<double>>(key);
    if (v.size() != spec_.size()) {
      p.fail(key, "expected " + std::to_string(spec_.size()) + " numbers (one per joint), got " + std::to_string(v.size()));
    }
    for (std::size_t i = 0; i < v.size(); ++i) setter(spec_.joints[i], v[i]);
  };
  per_joint("lower", [](JointSpec& j, double v) { j.lower = v; });
  per_joint("upper", [](JointSpec& j, double v) { j.upper = v; });
  if (p.has("prismatic")) {
    const auto prismatic = p.require<std::vector<bool>>("prismatic");
    if (prismatic.size() != spec_.size()) p.fail("prismatic", "expected one true/false per joint");
    for (std::size_t i = 0; i < prismatic.size(); ++i) spec_.joints[i].kind = prismatic[i] ? JointKind::kPrismatic : JointKind::kRevolute;
  }
  for (const auto& j : spec_.joints) {
    if (!(j.lower <= j.upper)) p.fail("lower", "joint '" + j.name + "' has lower > upper");
  }
  initial_ = default_initial(ctx.name, spec_);
  per_joint("initial", [&, i = std::size_t{0}](JointSpec& j, double v) mutable {
    (void)j;
    initial_[i++] = v;
  });
  time_constant_ = p.get<double>("time_constant", time_constant_);
  if (!(time_constant_ >= 0)) p.fail("time_constant", "must be >= 0 s (0: targets reached within one tick)");
  faults_ = FaultOptions::read(p.section("faults"), false);
  p.finish();
}

MockJointGroup::~MockJointGroup() = default;

void MockJointGroup::do_configure() {
  set_spec(spec_);
  rng_.seed(seed_);
  position_ = initial_;
  velocity_.assign(spec_.size(), 0.0);
  target_ = initial_;
  history_.clear();
  sequence_ = 0;
  ticks_ = 0;
  measure();
}

void MockJointGroup::do_cleanup() { history_.clear(); }

void MockJointGroup::publish() {
  if (name() == "arm") world_.arm = position_;
  if (name() == "head") world_.head = position_;
}

void MockJointGroup::measure() {
  publish();
  if (faults_.freeze_after_ticks >= 0 && static_cast<std::int64_t>(ticks_) > faults_.freeze_after_ticks &&
      !history_.empty()) {
    return;  // frozen: the last sample stays, sequence and stamp included
  }
  JointGroupState s;
  s.stamp.time_ns = world_.time_ns;
  s.stamp.domain = ClockDomain::kSimulation;
  s.stamp.sequence = sequence_++;
  s.position = position_;
  s.velocity = velocity_;
  s.effort.assign(position_.size(), 0.0);
  if (faults_.noise_stddev > 0) {
    std::normal_distribution<double> noise(0.0, faults_.noise_stddev);
    for (double& x : s.position) x += noise(rng_);
  }
  history_.push_back(std::move(s));
  while (history_.size() > static_cast<std::size_t>(faults_.latency_ticks) + 1) history_.pop_front();
}

void MockJointGroup::advance() {
  if (lifecycle_state() == LifecycleState::kUnconfigured) return;
  ++ticks_;
  const double alpha = time_constant_ > 0 ? 1.0 - std::exp(-tick_seconds_ / time_constant_) : 1.0;
  for (std::size_t i = 0; i < position_.size(); ++i) {
    const double before = position_[i];
    position_[i] += alpha * (target_[i] - position_[i]);
    velocity_[i] = (position_[i] - before) / tick_seconds_;
  }
  measure();
}

Status MockJointGroup::fault_status() const {
  if (faults_.fail_after_ticks >= 0 && static_cast<std::int64_t>(ticks_) >= faults_.fail_after_ticks) {
    return {StatusCode::kDeviceError, "mock joint group '" + name() + "': injected device fault after " +
                                          std::to_string(faults_.fail_after_ticks) + " ticks"};
  }
  return Status::ok();
}

Status MockJointGroup::do_read(JointGroupState& state) {
  if (Status f = fault_status(); !f) return f;
  // With latency L the oldest kept sample is L ticks old (fewer at the start).
  state = history_.front();
  return Status::ok();
}

Status MockJointGroup::do_write(const std::vector<double>& targets) {
  if (Status f = fault_status(); !f) return f;
  target_ = targets;
  return Status::ok();
}

}  // namespace eyehand::rig::mock

// A vendor's arm as a plugin, with one planted bug chosen in its section, or with legitimate
// device behaviour (latency, dropped reads, a clock of its own): what the contract kit
// (rig/contract/contract.h) is tested against. Backend "buggy": joint groups of first-order
// joints (time constant 0.08 s) that follow their set points each step, stamped on the
// rig's clock (BackendContext::clock).
//
//   components:
//     arm: {backend: buggy, bug: latency_stamped_now}   # or none (the default)
//     # legitimate: latency_ticks: N (samples N ticks old, stamped when measured),
//     # drop_every: N (every Nth read has no data), device_clock: true (stamps of its own)
//     # joints: [..] (default arm_joint_1..7), limit: L (rad, default 2.9)
#include "rig/plugin_api.h"

#include <chrono>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <thread>

namespace {

using namespace eyehand::rig;

// The bugs, each a mistake a driver makes.
enum class Bug {
  kNone,
  kLimitsBeyondUrdf,       // limits of the motor, not of the robot
  kLimitsInDegrees,        // +-170 "rad"
  kLatencyStampedNow,      // samples 5 ticks old stamped when read
  kDuplicateNewSequence,   // every other tick the sample before, with a new sequence number
  kHangingRead,            // the 8th read never returns
  kThrowingRead,           // the 8th read throws
  kHangingStep,            // the 3rd step never returns
  kNanPosition,            // the 8th read gives NaN
  kWrongSize,              // the 8th read gives one position too few
  kIgnoresCommands,        // writes change nothing
  kWrongDirection,         // moves to the mirror of the command
  kJumpOnActivate,         // activation moves the joints
  kSequenceNeverAdvances,  // every sample carries the same sequence number
};

Bug parse_bug(const Params& p) {
  const std::string name = p.get<std::string>("bug", "none");
  const std::pair<const char*, Bug> names[] = {
      {"none", Bug::kNone}, {"limits_beyond_urdf", Bug::kLimitsBeyondUrdf}, {"limits_in_degrees", Bug::kLimitsInDegrees},
      {"latency_stamped_now", Bug::kLatencyStampedNow}, {"duplicate_new_sequence", Bug::kDuplicateNewSequence},
      {"hanging_read", Bug::kHangingRead}, {"throwing_read", Bug::kThrowingRead}, {"hanging_step", Bug::kHangingStep},
      {"nan_position", Bug::kNanPosition}, {"wrong_size", Bug::kWrongSize}, {"ignores_commands", Bug::kIgnoresCommands},
      {"wrong_direction", Bug::kWrongDirection}, {"jump_on_activate", Bug::kJumpOnActivate},
      {"sequence_never_advances", Bug::kSequenceNeverAdvances}};
  for (const auto& [n, bug] : names)
    if (name == n) return bug;
  p.fail("bug", "unknown bug '" + name + "'");
}

class BuggyJointGroup final : public JointGroup {
 public:
  BuggyJointGroup(const ComponentContext& ctx, const RigClock* clock, double tick)
      : JointGroup(ctx.name), clock_(clock), alpha_(1.0 - std::exp(-tick / 0.08)), tick_ns_(seconds_to_ns(tick)) {
    const Params& p = ctx.params;
    bug_ = parse_bug(p);
    names_ = p.get<std::vector<std::string>>("joints", {"arm_joint_1", "arm_joint_2", "arm_joint_3", "arm_joint_4",
                                                        "arm_joint_5", "arm_joint_6", "arm_joint_7"});
    limit_ = p.get<double>("limit", 2.0);
    latency_ticks_ = p.get<int>("latency_ticks", 0);
    drop_every_ = p.get<int>("drop_every", 0);
    device_clock_ = p.get<bool>("device_clock", false);
    p.finish();
    if (bug_ == Bug::kLatencyStampedNow) latency_ticks_ = 5;
  }

  // Once per rig tick (the backend's step): the joints move and a new sample is taken.
  void advance() {
    ++ticks_;
    for (std::size_t i = 0; i < q_.size(); ++i) q_[i] += alpha_ * (setpoint_[i] - q_[i]);
    take_sample();
  }

 protected:
  void do_configure() override {
    JointGroupSpec spec;
    double limit = limit_;
    if (bug_ == Bug::kLimitsBeyondUrdf) limit = 3.2;
    if (bug_ == Bug::kLimitsInDegrees) limit = 170.0;
    for (const auto& n : names_) spec.joints.push_back({n, JointKind::kRevolute, -limit, limit, 1.0, 5.0});
    set_spec(spec);
    q_.assign(names_.size(), 0.0);
    setpoint_ = q_;
    // A device that has been running: the samples of the ticks before, each stamped when
    // it was measured, so that a latency has old samples to deliver.
    history_.clear();
    for (int k = kHistory - 1; k >= 0; --k) take_sample(-k * tick_ns_);
  }
  void do_activate() override {
    if (bug_ == Bug::kJumpOnActivate) {
      for (double& q : q_) q += 0.3;
      take_sample();
    }
    JointGroup::do_activate();
  }
  Status do_read(JointGroupState& state) override {
    ++reads_;
    if (reads_ >= 8 && bug_ == Bug::kHangingRead) std::this_thread::sleep_for(std::chrono::hours(1000));
    if (reads_ >= 8 && bug_ == Bug::kThrowingRead) throw std::runtime_error("buggy arm: the bus went away");
    if (drop_every_ > 0 && reads_ % drop_every_ == 0) return {StatusCode::kNoData, "buggy arm: no reply this tick"};
    // The sample `latency_ticks_` old: a legitimate device stamps it when it was measured,
    // the bug stamps it when it is read.
    const std::size_t back = std::min<std::size_t>(latency_ticks_, history_.size() - 1);
    state = history_[history_.size() - 1 - back];
    if (bug_ == Bug::kLatencyStampedNow) state.stamp.time_ns = history_.back().stamp.time_ns;
    if (bug_ == Bug::kDuplicateNewSequence && ticks_ % 2 == 1 && history_.size() >= 2) {
      state = history_[history_.size() - 2];
      state.stamp = history_.back().stamp;
    }
    if (reads_ >= 8 && bug_ == Bug::kNanPosition) state.position[0] = std::nan("");
    if (reads_ >= 8 && bug_ == Bug::kWrongSize) state.position.pop_back();
    return Status::ok();
  }
  Status do_write(const std::vector<double>& targets) override {
    if (bug_ == Bug::kIgnoresCommands) return Status::ok();
    setpoint_ = targets;
    if (bug_ == Bug::kWrongDirection)
      for (double& q : setpoint_) q = -q;
    return Status::ok();
  }

 private:
  void take_sample(std::int64_t shift_ns = 0) {
    JointGroupState s;
    s.position = q_;
    s.velocity.assign(q_.size(), 0.0);
    s.effort.assign(q_.size(), 0.0);
    if (device_clock_) {
      // The device counts real time of its own, from a power-up the host never saw.
      const auto host = std::chrono::steady_clock::now().time_since_epoch();
      s.stamp = {std::chrono::duration_cast<std::chrono::nanoseconds>(host).count() + 7'000'000'000, ClockDomain::kDevice, 0,
                 "buggy arm"};
    } else {
      s.stamp = clock_ ? clock_->now() : SampleStamp{};
    }
    s.stamp.time_ns += shift_ns;
    s.stamp.sequence = bug_ == Bug::kSequenceNeverAdvances ? 1 : ++sequence_;
    history_.push_back(std::move(s));
    if (history_.size() > kHistory) history_.pop_front();
  }
  static constexpr int kHistory = 16;

  const RigClock* clock_;
  double alpha_;
  std::int64_t tick_ns_;
  Bug bug_ = Bug::kNone;
  std::vector<std::string> names_;
  double limit_ = 2.0;
  int latency_ticks_ = 0, drop_every_ = 0;
  bool device_clock_ = false;
  std::vector<double> q_, setpoint_;
  std::deque<JointGroupState> history_;
  std::uint64_t sequence_ = 0;
  long reads_ = 0, ticks_ = 0;
};

class BuggyBackend final : public Backend {
 public:
  explicit BuggyBackend(const BackendContext& ctx) : clock_(ctx.clock), tick_(ctx.tick_seconds) { ctx.params.finish(); }
  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    auto g = std::make_unique<BuggyJointGroup>(ctx, clock_, tick_);
    hanging_step_ |= ctx.params.get<std::string>("bug", "none") == "hanging_step";
    groups_.push_back(g.get());
    return g;
  }
  Status step() override {
    if (++steps_ >= 3 && hanging_step_) std::this_thread::sleep_for(std::chrono::hours(1000));
    for (BuggyJointGroup* g : groups_) g->advance();
    return Status::ok();
  }

 private:
  const RigClock* clock_;
  double tick_;
  bool hanging_step_ = false;
  long steps_ = 0;
  std::vector<BuggyJointGroup*> groups_;  // owned by the rig, destroyed before this backend
};

Backend* create(const BackendContext& context) { return new BuggyBackend(context); }

const EyehandRigPluginV1 kDescriptor{kRigPluginAbiVersion, "buggy", "a vendor's arm with a planted bug, for the contract kit",
                                     &create, EYEHAND_RIG_BUILD_FINGERPRINT};

}  // namespace

extern "C" __attribute__((visibility("default"))) const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) {
  return &kDescriptor;
}

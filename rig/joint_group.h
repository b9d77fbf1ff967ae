// A joint group: a set of joints commanded together (the arm, the head's pan and
// tilt, the gripper), as YARP's encoders + position control or a ros2_control
// hardware interface. Read gives time-stamped state; write gives position targets, or
// velocities or efforts where the group offers them (JointGroupSpec::control_modes).
#pragma once

#include "rig/lifecycle.h"
#include "rig/stamp.h"
#include "rig/status.h"

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace eyehand::rig {

enum class JointKind { kRevolute, kPrismatic };  // revolute in rad, prismatic in m
// What a command's values are: position targets (rad or m), velocities (rad/s or m/s), or
// efforts (N m or N), as ros2_control's command interfaces.
enum class ControlMode { kPosition, kVelocity, kEffort };

const char* control_mode_name(ControlMode mode);

struct JointSpec {
  std::string name;
  JointKind kind = JointKind::kRevolute;
  double lower = 0.0, upper = 0.0;  // position limits, rad or m
  double max_velocity = 0.0;        // rad/s or m/s, 0 when unknown
  double max_effort = 0.0;          // N m or N, 0 when unknown
};

struct JointGroupSpec {
  std::vector<JointSpec> joints;                       // the layout of every vector below
  std::vector<ControlMode> control_modes{ControlMode::kPosition};
  std::size_t size() const { return joints.size(); }
  std::vector<std::string> names() const;
  // Index of a joint by name; throws std::out_of_range naming it and the group's joints.
  std::size_t index(const std::string& joint) const;
};

struct JointGroupState {
  SampleStamp stamp;              // when the state was measured
  std::vector<double> position;   // rad or m, one per joint in spec order
  std::vector<double> velocity;   // rad/s or m/s
  std::vector<double> effort;     // N m or N (0 when the device does not measure it)
  // Time from the sample the previous read returned to this one, on their clock, s: what a
  // controller integrating over the sample needs. 0 for the first read, a repeat, or a
  // change of clock. Set by JointGroup::read.
  double period_s = 0.0;
};

struct JointCommand {
  ControlMode mode = ControlMode::kPosition;
  std::vector<double> values;  // in `mode`'s unit, one per joint in spec order

  static JointCommand position(std::vector<double> targets) { return {ControlMode::kPosition, std::move(targets)}; }
  static JointCommand velocity(std::vector<double> velocities) { return {ControlMode::kVelocity, std::move(velocities)}; }
  static JointCommand effort(std::vector<double> efforts) { return {ControlMode::kEffort, std::move(efforts)}; }
};

// Checks and forwarding live here; backends implement the protected do_*() hooks.
class JointGroup : public Component {
 public:
  using Component::Component;

  // Valid from configure until cleanup.
  const JointGroupSpec& spec() const { return spec_; }

  // Fills `state` (resized to the group's size). Allowed while inactive or active;
  // kNotActive when unconfigured, kDeviceError / kStale as the device reports. What the
  // backend returns is checked like a command: vectors of the group's size, finite
  // values; a violation is kDeviceError naming the group and the joint. Every new
  // sample goes into a short history (for read_at).
  Status read(JointGroupState& state);

  // The state at `when`: read() first, then, when `when` lies between two recorded
  // samples of its clock domain, the linear interpolation between them, stamped
  // `when` (sequence of the later sample). A time past the newest sample gives the
  // newest, one before the oldest the oldest, with their own stamps: the caller
  // compares stamps as with read(). Devices sample on their own clock, cameras on
  // theirs; this is what puts both at the frame's instant.
  Status read_at(const SampleStamp& when, JointGroupState& state);

  // Sends position targets. Rejected, with nothing applied, when the group is not
  // active (kNotActive), the size differs from spec().size(), a value is NaN or
  // infinite, or the mode is not offered (kInvalidArgument, naming the joint and the
  // value). Targets outside a joint's limits are clamped to them: a hardware
  // controller saturates the same way. The clamped targets become the goal; with a
  // step limit (limit_steps) the backend receives a set point no further from the
  // one of the tick before than max velocity x tick per joint, and advance_tick()
  // moves it on toward the goal every tick: no command jumps, on any backend.
  // Velocities are clamped to each joint's step limit (or its spec's max_velocity),
  // efforts to its max_effort (when known), and go to the backend as they are; the group
  // then holds that mode until the next command. A position command after another mode
  // starts its steps from the measured position.
  Status write(const JointCommand& command);
  // The mode of the last command accepted (position after activate and emergency stop).
  ControlMode active_mode() const { return mode_; }

  // The set point last sent to the backend, rad or m; after activate it is the
  // measured position at activation time.
  const std::vector<double>& last_command() const { return last_command_; }
  // Where the set point is heading: the last targets accepted (after clamping).
  const std::vector<double>& goal() const { return goal_; }

  // Limits every commanded step: joint i's set point moves at most
  // max_velocity[i] * tick_seconds per tick (rad/s or m/s). Rig::configure sets it from
  // the rig file or the model. Throws std::invalid_argument naming the joint for a
  // wrong size or a limit that is not finite and > 0, or a tick that is not > 0.
  void limit_steps(std::vector<double> max_velocity, double tick_seconds);
  // The velocity limit in force per joint; empty when no limit was set.
  const std::vector<double>& step_velocity_limit() const { return max_velocity_; }
  // Emergency stop: the joints hold their last measured position and every write is
  // refused with kEmergencyStop (saying `reason`) until the group is deactivated and
  // activated again. Returns the status of reading and holding the position (when the
  // device cannot be read, the last sample read is held, or else the last set point).
  Status emergency_stop(const std::string& reason);
  bool emergency_stopped() const { return !stop_reason_.empty(); }

  // Once per control tick, before the backends step (Rig::step does it): when the
  // last write left the set point short of the goal, sends the next step toward it.
  // Returns do_write's status; kOk when inactive or nothing is left to move.
  Status advance_tick();

 protected:
  // The backend fills spec in do_configure (set_spec) before anything else is called.
  void set_spec(JointGroupSpec spec) { spec_ = std::move(spec); }
  virtual Status do_read(JointGroupState& state) = 0;
  // Receives a checked, clamped position command of the right size.
  virtual Status do_write(const std::vector<double>& targets) = 0;
  // An emergency stop: stop at once and hold `hold` (the last measured position, clamped).
  // The default sends it as a set point; a device with a halt of its own (the PTU's H)
  // uses that, so that it stops where it is rather than where it was last measured.
  virtual Status do_halt(const std::vector<double>& hold) { return do_write(hold); }
  // Receive checked, clamped velocities (rad/s or m/s) or efforts (N m or N), when the
  // spec offers the mode. The defaults say the backend does not.
  // Defined here, not in the library: a plugin whose std::vector differs (_GLIBCXX_DEBUG)
  // must still load, so that the build fingerprint refuses it by name instead of dlopen
  // failing on an undefined symbol.
  virtual Status do_write_velocity(const std::vector<double>& /*velocities*/) {
    return {StatusCode::kUnsupported, "joint group '" + name() + "': the backend takes no velocity commands"};
  }
  virtual Status do_write_effort(const std::vector<double>& /*efforts*/) {
    return {StatusCode::kUnsupported, "joint group '" + name() + "': the backend takes no effort commands"};
  }
  // Holds the measured position: every backend starts from where the joints are.
  // Clears an emergency stop. Throws std::runtime_error when the state cannot be read.
  void do_activate() override;

 private:
  Status check_output(const JointGroupState& state) const;
  Status write_rate_or_effort(const JointCommand& command);  // a checked velocity or effort command

  // The set point one step from `from` toward `goal` (`goal` itself without a limit).
  std::vector<double> step_toward(const std::vector<double>& from, const std::vector<double>& goal) const;

  JointGroupSpec spec_;
  std::vector<double> last_command_;
  std::vector<double> goal_;
  std::vector<double> tick_start_;     // the set point in force during the last tick
  std::vector<double> max_velocity_;   // rad/s or m/s per joint, empty: no step limit
  double tick_seconds_ = 0.0;
  bool written_this_tick_ = false;
  ControlMode mode_ = ControlMode::kPosition;
  std::string stop_reason_;            // non-empty: emergency stop
  std::deque<JointGroupState> history_;  // distinct samples, oldest first
  static constexpr std::size_t kHistoryLength = 32;
};

}  // namespace eyehand::rig

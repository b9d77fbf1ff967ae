// A rig: the named components of one rig description, driven tick by tick.
//
//   auto rig = eyehand::rig::open_rig("assets/rigs/sim.yaml");   // rig/load.h
//   rig->activate();                                             // commands = measured positions
//   Observation obs;
//   for (;;) {
//     rig->arm().write(JointCommand::position(q));               // targets, rad / m
//     if (Status s = rig->step(); !s) break;                      // one 40 ms tick
//     Status s = rig->observe(obs);                               // frame + joint states
//     if (!s) { /* dropped frame, stale state, device error: decide */ }
//   }
//   rig->deactivate();
#pragma once

#include "rig/backend.h"
#include "rig/backend_registry.h"
#include "rig/lifecycle.h"
#include "rig/observation.h"
#include "rig/rig_config.h"

#include <atomic>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace eyehand::model {
struct RobotModel;
}

namespace eyehand::rig {

class Recorder;
class RigTime;

class Rig {
 public:
  // An unconfigured rig. Throws std::invalid_argument when config.validate() does.
  explicit Rig(RigConfig config);
  ~Rig();
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  const RigConfig& config() const { return config_; }
  // The robot the rig names (RigConfig::model), whatever drives it: loaded with its
  // meshes on first use and shared afterwards. Throws std::runtime_error naming the
  // rig when it names no model, or naming the file and element when the URDF is bad.
  std::shared_ptr<const model::RobotModel> model() const;
  double tick_seconds() const { return config_.tick_seconds; }
  LifecycleState lifecycle_state() const { return state_; }

  // unconfigured -> inactive: finds plugins, creates the backends and components and
  // configures them, and limits each joint group's steps (rig/step_limit.h). Throws ConfigError (file, line, key) for an unknown backend or a
  // bad section, std::runtime_error when a device cannot be opened; on failure
  // everything created is released and the rig stays unconfigured.
  void configure();
  // inactive -> active (configures first when unconfigured): every joint group holds
  // its measured position. Starts recording when the description asks for it. When a
  // component fails to activate, those already active are deactivated again, the
  // rig stays inactive and a recording it began stays incomplete.
  void activate();
  // active -> inactive: finishes a recording (marks it complete) and clears an
  // emergency stop.
  void deactivate();
  // -> unconfigured: deactivates first when active, releases every component and
  // backend. The destructor cleans up too, but leaves a recording incomplete: only
  // deactivate() ends one.
  void cleanup();

  // Every joint group holds its measured position and refuses commands
  // (kEmergencyStop); step() goes on stepping the backends, so devices stay served,
  // and returns kEmergencyStop until deactivate(). Returns the first group's failure
  // to read or hold its position; kNotActive unless active.
  Status emergency_stop(const std::string& reason);
  bool emergency_stopped() const { return !stop_reason_.empty(); }
  // Thread-safe (a signal's watcher calls it): every backend stops its devices at once
  // (Backend::halt_now: the PTU halts, servos hold their measured position), and
  // emergency_stop(reason) follows on the control loop's thread at the end of the step()
  // it is in, or at the next; that step() returns kEmergencyStop. A recording is then left
  // incomplete, even by deactivate(). False, and nothing asked, unless active.
  bool request_stop(const std::string& reason);
  // Thread-safe: every backend lets go of its devices at once (Backend::release_now: the
  // servos' torque off), whatever the control loop is doing. Never throws.
  void release_now() noexcept;

  // Components (valid between configure and cleanup). Throw std::out_of_range naming
  // the missing component and the rig's components.
  std::vector<std::string> joint_group_names() const;
  bool has_joint_group(const std::string& name) const;
  JointGroup& joint_group(const std::string& name);
  JointGroup& arm() { return joint_group("arm"); }
  JointGroup& head() { return joint_group("head"); }
  JointGroup& gripper() { return joint_group("gripper"); }
  bool has_stereo() const;
  StereoCamera& stereo();
  // Mono cameras (kind camera), in file order; any number beside the stereo pair. They
  // are read on demand (camera(name).read), not by observe(), and not recorded.
  std::vector<std::string> camera_names() const;
  Camera& camera(const std::string& name);

  // Sim-only capabilities, nullptr on rigs without them (hardware, replay).
  SimClock* clock() { return clock_; }
  TargetPlacer* target_placer() { return target_; }
  GroundTruth* ground_truth() { return ground_truth_; }

  // Shorthand for joint_group(group).write(command); kInvalidArgument for an unknown group.
  Status write(const std::string& group, const JointCommand& command);
  // One control tick: every joint group's set point moves one step on toward its
  // goal (JointGroup::advance_tick), then every backend steps once (simulated:
  // physics for one tick; hardware: waits for the next frame). kNotActive unless active.
  // A backend with deadlines (every plugin; a built-in one when its `backends:` section
  // sets `step_deadline`, `read_deadline` or `configure_deadline`) is created, called and
  // destroyed on a thread of its own, every call bounded (rig/backend_thread.h): past a
  // deadline the call returns kDeviceError naming the backend, the call and the deadline,
  // and from then on the rig never enters that backend again, by any call (its components'
  // reads and writes, its clock, target and ground truth return the same error) until
  // cleanup; a backend that never returns is not destroyed.
  Status step();
  // The stereo frame and every joint group's state at its time. Returns the first
  // problem: the camera's status (kNoData: no frame this tick; kStale: repeated
  // frame), a group's status, or kStale when a group's stamp is further than
  // stale_tolerance from the frame's. `obs` holds what could be read either way.
  Status observe(Observation& obs);
  // Rig::step() calls since activate.
  std::uint64_t tick() const { return tick_; }

  // Records every observation into `dir` from the next activate on (see
  // rig/recording.h). Throws std::logic_error when already active.
  void record_to(const std::filesystem::path& dir);
  // True while a recording is being written.
  bool recording() const { return recorder_ != nullptr; }

  // {"backend name": {info...}} for manifests, as JSON text.
  std::string backend_info_json() const;
  // The registry used by the last configure (plugins and why some did not load).
  const BackendRegistry* registry() const { return registry_.get(); }

 private:
  struct BackendSlot;
  struct GroupSlot;
  struct CameraSlot;
  struct MonoSlot;
  // Releases everything configure made; returns the first exception a component's cleanup
  // threw (after releasing the rest).
  std::exception_ptr release();
  std::size_t backend_slot(const ComponentConfig& component);
  void take_sim_parts();
  bool hung(std::size_t backend) const;
  // Marks the components of every backend that missed a deadline unreachable and drops
  // the clock, target and ground truth it gave: nothing of it is called again.
  void cut_off_hung_backends();
  void record_initial_if_pending();
  bool serve_stop_request();  // true when it stopped the rig now
  // Throws ConfigError naming the component for a joint two groups claim, a joint the
  // rig's model does not have, or device limits wider than the model's (unless the group
  // says allow_wider_limits, then a warning).
  void check_joint_claims(const model::RobotModel* robot) const;
  // Hardware in the loop: which joints of other backends' groups the simulator shows
  // (Backend::joint_playback), and showing their measured positions (each tick).
  struct ShownGroup;
  void plan_playback();
  void show_external_joints();

  RigConfig config_;
  std::atomic<LifecycleState> state_{LifecycleState::kUnconfigured};  // atomic: request_stop reads it
  std::filesystem::path record_dir_;
  std::unique_ptr<BackendRegistry> registry_;
  std::vector<std::unique_ptr<BackendSlot>> backends_;
  std::vector<std::unique_ptr<GroupSlot>> groups_;
  std::unique_ptr<CameraSlot> camera_;
  std::vector<std::unique_ptr<MonoSlot>> cameras_;
  // Sim parts, and which backend gave each (recorded at configure, so that a hung backend
  // is never asked again).
  SimClock* clock_ = nullptr;
  TargetPlacer* target_ = nullptr;
  GroundTruth* ground_truth_ = nullptr;
  std::size_t clock_owner_ = 0, target_owner_ = 0, truth_owner_ = 0;
  JointPlayback* playback_ = nullptr;
  std::size_t playback_owner_ = 0;
  std::vector<ShownGroup> shown_;
  std::unique_ptr<RigTime> time_;  // what backends read as BackendContext::clock
  std::unique_ptr<Recorder> recorder_;
  mutable std::shared_ptr<const model::RobotModel> model_;  // loaded by model()
  bool initial_record_pending_ = false;  // tick 0 not recorded yet
  std::string stop_reason_;              // non-empty: emergency stop
  std::atomic<bool> stop_requested_{false};
  std::mutex stop_mutex_;                // guards requested_reason_
  std::string requested_reason_;
  std::mutex devices_mutex_;             // backends_ while release_now() walks it
  std::uint64_t tick_ = 0;
};

}  // namespace eyehand::rig

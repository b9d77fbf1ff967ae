#include "rig/rig.h"

#include "rig/rig_slots.h"
#include "rig/backend_contexts.h"
#include "rig/plugin_loader.h"
#include "rig/backend_thread.h"
#include "rig/bounded_components.h"
#include "rig/load.h"
#include "rig/recording.h"
#include "rig/rig_time.h"
#include "rig/step_limit.h"

#include "model/robot_model.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace eyehand::rig {

namespace {

// "backend 'NAME': message", unless the message names the backend already (the backend
// thread's errors do).
Status named(const std::string& backend, const Status& s) {
  const std::string prefix = "backend '" + backend + "'";
  if (s.message().rfind(prefix, 0) == 0) return s;
  return {s.code(), prefix + ": " + s.message()};
}

}  // namespace

Rig::Rig(RigConfig config) : config_(std::move(config)), time_(std::make_unique<RigTime>()) {
  config_.validate();
  record_dir_ = config_.record_dir;
}

Rig::~Rig() {
  // A recording still open here was not ended by deactivate(): the run stopped
  // early (an exception, a failed activation). It stays incomplete, never complete.
  recorder_.reset();
  try {
    cleanup();
  } catch (...) {
  }
}

namespace {

// The deadlines of a backend's calls, from its `backends:` section: every plugin has them
// (defaults: configure 30 s, step 1 s, reads and writes half a tick but at least 0.25 s); a
// built-in backend only when the section sets one (its device waits have their own).
std::optional<CallDeadlines> call_deadlines(const RigConfig& rig, const std::string& backend, bool plugin) {
  const auto it = rig.backends.find(backend);
  const Params* p = it != rig.backends.end() ? &it->second : nullptr;
  const bool set = p && (p->has("step_deadline") || p->has("read_deadline") || p->has("configure_deadline"));
  if (!plugin && !set) return std::nullopt;
  // A deadline guards against a hang, it is no timing check: a loaded host's scheduler alone
  // holds a thread for tens of milliseconds, and a missed deadline cuts the backend off.
  CallDeadlines d;
  d.io_s = std::max(0.5 * rig.tick_seconds, 0.25);
  if (p) {
    d.step_s = p->get_in<double>("step_deadline", d.step_s, 1e-3, 600.0, "s");
    d.io_s = p->get_in<double>("read_deadline", d.io_s, 1e-3, 600.0, "s");
    d.configure_s = p->get_in<double>("configure_deadline", d.configure_s, 1e-3, 3600.0, "s");
  }
  return d;
}

}  // namespace

std::size_t Rig::backend_slot(const ComponentConfig& c) {
  for (std::size_t i = 0; i < backends_.size(); ++i)
    if (backends_[i]->name == c.backend) return i;
  const BackendEntry* entry = registry_->find(c.backend);
  if (!entry) {
    throw ConfigError(config_.source, c.backend_line, "components." + c.name + ".backend",
                      "unknown backend '" + c.backend + "' (known: " + registry_->known_names() + ")");
  }
  auto slot = std::make_unique<BackendSlot>();
  slot->name = c.backend;
  BackendContext context = make_backend_context(config_, c.backend);
  context.clock = time_.get();
  if (const auto deadlines = call_deadlines(config_, c.backend, entry->library != nullptr)) {
    slot->thread = std::make_shared<BackendThread>(c.backend, *deadlines);
    // The entry is copied: a late create must not reach into the registry.
    slot->backend = slot->thread->get<std::shared_ptr<Backend>>(
        CallKind::kConfigure, "create", [e = *entry, context] { return create_backend(e, context); });
  } else {
    slot->backend = create_backend(*entry, context);
  }
  std::lock_guard lock(devices_mutex_);  // request_stop() may be walking backends_
  backends_.push_back(std::move(slot));
  return backends_.size() - 1;
}

// The rig's clock, target placer and ground truth come from the stereo camera's backend
// when it has them (its frames are stamped on that clock and show that target), else from
// the first backend that has each.
void Rig::take_sim_parts() {
  std::vector<std::size_t> order;
  if (camera_) order.push_back(camera_->backend);
  for (std::size_t i = 0; i < backends_.size(); ++i)
    if (!camera_ || i != camera_->backend) order.push_back(i);
  for (std::size_t i : order) {
    BackendSlot& slot = *backends_[i];
    SimClock* clock = nullptr;
    TargetPlacer* target = nullptr;
    GroundTruth* truth = nullptr;
    JointPlayback* playback = nullptr;
    if (slot.thread) {
      slot.sim = bounded_sim_parts(slot.backend, slot.thread);
      clock = slot.sim.clock.get(), target = slot.sim.target.get(), truth = slot.sim.truth.get();
      playback = slot.sim.playback.get();
    } else {
      clock = slot.backend->clock(), target = slot.backend->target_placer(), truth = slot.backend->ground_truth();
      playback = slot.backend->joint_playback();
    }
    if (!clock_ && clock) clock_ = clock, clock_owner_ = i;
    if (!target_ && target) target_ = target, target_owner_ = i;
    if (!ground_truth_ && truth) ground_truth_ = truth, truth_owner_ = i;
    if (!playback_ && playback) playback_ = playback, playback_owner_ = i;
  }
}

void Rig::configure() {
  if (state_ != LifecycleState::kUnconfigured) {
    throw std::logic_error("rig '" + config_.name + "': configure needs state unconfigured, it is " +
                           lifecycle_state_name(state_));
  }
  try {
    std::vector<std::string> names;
    for (const auto& c : config_.components) names.push_back(c.backend);
    registry_ = std::make_unique<BackendRegistry>(plugin_search_path(config_.plugin_path), names);
    for (const auto& [name, section] : config_.backends) {
      bool used = false;
      for (const auto& c : config_.components) used |= c.backend == name;
      if (!used) {
        throw ConfigError(config_.source, section.line(), "backends." + name,
                          "no component uses backend '" + name + "'");
      }
    }
    for (const auto& c : config_.components) {
      const std::size_t bi = backend_slot(c);
      BackendSlot& slot = *backends_[bi];
      Backend* b = slot.backend.get();
      const ComponentContext ctx = make_component_context(config_, c);
      auto none = [&] { return std::runtime_error("backend '" + c.backend + "' made no component for '" + c.name + "'"); };
      if (c.kind == ComponentKind::kJointGroup) {
        auto slot_g = std::make_unique<GroupSlot>();
        slot_g->backend = bi;
        if (slot.thread) {
          auto made = slot.thread->get<std::unique_ptr<JointGroup>>(CallKind::kConfigure, "make_joint_group",
                                                                    [b, ctx] { return b->make_joint_group(ctx); });
          if (!made) throw none();
          slot_g->group = bounded(std::move(made), slot.thread);
        } else {
          slot_g->group = b->make_joint_group(ctx);
        }
        if (!slot_g->group) throw none();
        groups_.push_back(std::move(slot_g));
      } else if (c.kind == ComponentKind::kCamera) {
        auto slot_m = std::make_unique<MonoSlot>();
        slot_m->backend = bi;
        if (slot.thread) {
          auto made = slot.thread->get<std::unique_ptr<Camera>>(CallKind::kConfigure, "make_camera",
                                                                [b, ctx] { return b->make_camera(ctx); });
          if (!made) throw none();
          slot_m->camera = bounded(std::move(made), slot.thread);
        } else {
          slot_m->camera = b->make_camera(ctx);
        }
        if (!slot_m->camera) throw none();
        cameras_.push_back(std::move(slot_m));
      } else {
        camera_ = std::make_unique<CameraSlot>();
        camera_->backend = bi;
        if (slot.thread) {
          auto made = slot.thread->get<std::unique_ptr<StereoCamera>>(CallKind::kConfigure, "make_stereo_camera",
                                                                      [b, ctx] { return b->make_stereo_camera(ctx); });
          if (!made) throw none();
          camera_->camera = bounded(std::move(made), slot.thread);
        } else {
          camera_->camera = b->make_stereo_camera(ctx);
        }
        if (!camera_->camera) throw none();
      }
    }
    take_sim_parts();
    // Components stamp on the rig's clock from their configure on.
    if (clock_) time_->set_simulated(clock_->now_ns());
    for (auto& g : groups_) g->group->configure();
    if (camera_) camera_->camera->configure();
    for (auto& m : cameras_) m->camera->configure();
    // Every backend gets the same step limit: nothing a protocol writes jumps.
    std::shared_ptr<const model::RobotModel> robot = model_;
    if (!robot && !config_.model.empty()) {
      // The joint limits are all that is needed here: no meshes.
      robot = std::make_shared<const model::RobotModel>(load_model(config_, false));
    }
    // base: auto is the simulator's choice (it knows the collision shapes and the start
    // posture): the model, recordings and every later reader of the base take it.
    if (config_.base_mode == BaseMode::kAuto && ground_truth_ && robot) {
      Eigen::Isometry3d root;
      if (ground_truth_->link_pose(robot->links[robot->root_link].name, root)) {
        config_.base = root;
        model_.reset();
      }
    }
    for (auto& g : groups_) {
      const ComponentConfig* c = config_.find(g->group->name());
      g->group->limit_steps(step_velocity_limits(c->params, g->group->spec(), robot.get()), config_.tick_seconds);
    }
    check_joint_claims(robot.get());
    plan_playback();
    show_external_joints();
  } catch (...) {
    (void)release();  // the configure error is the one to report
    throw;
  }
  state_ = LifecycleState::kInactive;
}

void Rig::check_joint_claims(const model::RobotModel* robot) const {
  std::map<std::string, std::string> claimed;  // joint -> component
  std::string movable;
  if (robot) {
    for (int j : robot->movable_joints()) movable += (movable.empty() ? "" : ", ") + robot->joints[j].name;
  }
  for (const auto& g : groups_) {
    const ComponentConfig* c = config_.find(g->group->name());
    auto fail = [&](const std::string& problem) {
      throw ConfigError(config_.source, c->backend_line, "components." + c->name, problem);
    };
    const bool allow_wider = c->params.get<bool>("allow_wider_limits", false);
    for (const JointSpec& j : g->group->spec().joints) {
      if (const auto [it, fresh] = claimed.emplace(j.name, c->name); !fresh)
        fail("joint '" + j.name + "' is driven by components." + it->second + " too: one joint, one group");
      if (!robot) continue;
      const auto movable_joints = robot->movable_joints();
      const bool known = robot->has_joint(j.name) &&
                         std::find(movable_joints.begin(), movable_joints.end(), robot->joint_index(j.name)) != movable_joints.end();
      if (!known) {
        fail("joint '" + j.name + "' (backend " + c->backend + ") is not a movable joint of the model '" + config_.model.string() +
             "' (its movable joints: " + (movable.empty() ? std::string("none") : movable) + ")");
      }
      const model::Joint& m = robot->joints[robot->joint_index(j.name)];
      constexpr double kSlack = 1e-6;  // rad or m: a limit copied from the URDF at printing precision
      if ((std::isfinite(m.lower) && j.lower < m.lower - kSlack) || (std::isfinite(m.upper) && j.upper > m.upper + kSlack)) {
        const bool angle = j.kind == JointKind::kRevolute;
        auto range = [&](double lo, double hi) {
          std::ostringstream out;
          out << "[" << lo << ", " << hi << "] " << (angle ? "rad" : "m");
          if (angle) out << " ([" << lo * 180 / M_PI << ", " << hi * 180 / M_PI << "] deg)";
          return out.str();
        };
        const std::string problem = "joint '" + j.name + "': the device's limits " + range(j.lower, j.upper) +
                                    " are wider than the model's " + range(m.lower, m.upper);
        if (!allow_wider) fail(problem + "; narrow them on the device or in the rig file, or set allow_wider_limits: true");
        std::cerr << "warning: " << config_.source << ": components." << c->name << ": " << problem
                  << " (allow_wider_limits: commands are still clamped to the device's limits)\n";
      }
    }
  }
}

void Rig::plan_playback() {
  shown_.clear();
  if (!playback_) return;
  const std::vector<std::string> showable = playback_->showable_joints();
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    if (groups_[gi]->backend == playback_owner_) continue;
    ShownGroup shown;
    shown.group = gi;
    const JointGroupSpec& spec = groups_[gi]->group->spec();
    for (std::size_t k = 0; k < spec.size(); ++k) {
      if (std::find(showable.begin(), showable.end(), spec.joints[k].name) == showable.end()) continue;
      shown.joints.push_back(k);
      shown.names.push_back(spec.joints[k].name);
    }
    if (!shown.joints.empty()) shown_.push_back(std::move(shown));
  }
}

void Rig::show_external_joints() {
  if (!playback_) return;
  for (const ShownGroup& shown : shown_) {
    JointGroupState state;
    const Status read = groups_[shown.group]->group->read(state);
    if (!read && read.code() != StatusCode::kStale) continue;  // the simulator keeps the last posture shown
    std::vector<double> positions;
    for (std::size_t k : shown.joints) positions.push_back(state.position[k]);
    (void)playback_->show(shown.names, positions);  // refused only for joints it did not offer
  }
}

bool Rig::hung(std::size_t backend) const {
  return backend < backends_.size() && backends_[backend]->thread && backends_[backend]->thread->hung();
}

void Rig::cut_off_hung_backends() {
  for (std::size_t i = 0; i < backends_.size(); ++i) {
    BackendSlot& slot = *backends_[i];
    if (slot.cut_off || !hung(i)) continue;
    const std::string& why = slot.thread->hung_message();
    for (auto& g : groups_)
      if (g->backend == i) g->group->mark_unreachable(why);
    if (camera_ && camera_->backend == i) camera_->camera->mark_unreachable(why);
    for (auto& m : cameras_)
      if (m->backend == i) m->camera->mark_unreachable(why);
    if (clock_ && clock_owner_ == i) clock_ = nullptr;
    if (target_ && target_owner_ == i) target_ = nullptr;
    if (ground_truth_ && truth_owner_ == i) ground_truth_ = nullptr;
    if (playback_ && playback_owner_ == i) playback_ = nullptr;
    slot.cut_off = true;
  }
}

std::exception_ptr Rig::release() {
  std::lock_guard lock(devices_mutex_);
  recorder_.reset();
  std::exception_ptr first;
  auto clean = [&](Component* c) {
    try {
      c->cleanup();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  };
  // Components first (each bounded one is destroyed on its backend's thread, or kept for
  // good when its backend hung), then the sim parts that point into the backends, then the
  // backends themselves, each on its thread.
  for (auto& g : groups_)
    if (g->group) clean(g->group.get());
  if (camera_ && camera_->camera) clean(camera_->camera.get());
  for (auto& m : cameras_)
    if (m->camera) clean(m->camera.get());
  groups_.clear();
  camera_.reset();
  cameras_.clear();
  clock_ = nullptr;
  target_ = nullptr;
  ground_truth_ = nullptr;
  playback_ = nullptr;
  shown_.clear();
  time_->follow_host();
  for (auto& slot : backends_) {
    slot->sim = {};
    if (slot->thread) slot->thread->dispose(std::move(slot->backend));
    slot.reset();  // joins the thread, or leaves a hung one running
  }
  backends_.clear();
  // The registry goes last: it holds the plugin libraries.
  registry_.reset();
  return first;
}

void Rig::activate() {
  if (state_ == LifecycleState::kUnconfigured) configure();
  if (state_ == LifecycleState::kActive) return;
  // The recording folder is checked first: a refused folder leaves the rig inactive.
  if (!record_dir_.empty() && !recorder_) {
    RecordingLayout layout;
    layout.rig_name = config_.name;
    layout.seed = config_.seed;
    layout.tick_seconds = config_.tick_seconds;
    layout.model = config_.model;
    layout.model_attachments = config_.attachments;
    layout.model_base = config_.base;
    layout.model_fixed_joints = config_.fixed_joints;
    layout.model_package_path = config_.package_path;
    for (auto& g : groups_) layout.groups.emplace_back(g->group->name(), g->group->spec());
    if (camera_) {
      layout.camera = camera_->camera->name();
      layout.stereo = camera_->camera->spec();
    }
    layout.backend_info_json = backend_info_json();
    recorder_ = std::make_unique<Recorder>(record_dir_, std::move(layout), config_.text);
  }
  // What was activated is deactivated again when a later component fails, as
  // configure releases what it made: a failed activate leaves the rig inactive.
  std::vector<Component*> activated;
  std::size_t streaming = 0;
  try {
    if (camera_) {
      camera_->camera->activate();
      activated.push_back(camera_->camera.get());
    }
    for (auto& m : cameras_) {
      m->camera->activate();
      activated.push_back(m->camera.get());
    }
    for (auto& g : groups_) {
      g->group->activate();
      activated.push_back(g->group.get());
    }
    for (auto& slot : backends_) {
      Backend* b = slot->backend.get();
      if (slot->thread) {
        slot->thread->run_or_throw(CallKind::kStep, "on_rig_activate", [b] { b->on_rig_activate(); });
      } else {
        b->on_rig_activate();
      }
      ++streaming;
    }
  } catch (...) {
    for (std::size_t i = streaming; i > 0; --i) {
      try {
        BackendSlot& slot = *backends_[i - 1];
        Backend* b = slot.backend.get();
        if (!slot.thread) {
          b->on_rig_deactivate();
        } else if (!slot.thread->hung()) {
          slot.thread->run_or_throw(CallKind::kStep, "on_rig_deactivate", [b] { b->on_rig_deactivate(); });
        }
      } catch (...) {
      }
    }
    for (auto it = activated.rbegin(); it != activated.rend(); ++it) {
      try {
        (*it)->deactivate();
      } catch (...) {
      }
    }
    recorder_.reset();  // left incomplete: nothing was run
    throw;
  }
  stop_reason_.clear();
  tick_ = 0;
  state_ = LifecycleState::kActive;
  show_external_joints();  // the first frame shows the devices' joints as activated
  // A recording starts with the state at activation (tick 0), so that a replay can
  // activate from it as the live rig did. It is taken at the first step() unless the
  // loop observes tick 0 itself, so tick 0 is recorded exactly once.
  initial_record_pending_ = recorder_ != nullptr;
}

void Rig::record_initial_if_pending() {
  if (!initial_record_pending_) return;
  Observation initial;
  (void)observe(initial);  // clears the flag
}

void Rig::deactivate() {
  if (state_ != LifecycleState::kActive) return;
  const bool stopped = emergency_stopped();
  stop_reason_.clear();
  stop_requested_ = false;
  for (auto& slot : backends_) {
    Backend* b = slot->backend.get();
    if (!slot->thread) {
      b->on_rig_deactivate();
    } else if (!slot->thread->hung()) {
      slot->thread->run_or_throw(CallKind::kStep, "on_rig_deactivate", [b] { b->on_rig_deactivate(); });
    }
  }
  for (auto& g : groups_) g->group->deactivate();
  if (camera_) camera_->camera->deactivate();
  for (auto& m : cameras_) m->camera->deactivate();
  if (recorder_) {
    record_initial_if_pending();
    if (!stopped) recorder_->finish();  // an emergency stop is no normal end: left incomplete
    recorder_.reset();
    record_dir_.clear();  // a second activate must not overwrite the finished recording
  }
  state_ = LifecycleState::kInactive;
}

void Rig::cleanup() {
  if (state_ == LifecycleState::kUnconfigured) return;
  if (state_ == LifecycleState::kActive) deactivate();
  const std::exception_ptr failed = release();
  state_ = LifecycleState::kUnconfigured;
  if (failed) std::rethrow_exception(failed);
}

std::vector<std::string> Rig::joint_group_names() const {
  std::vector<std::string> out;
  for (const auto& g : groups_) out.push_back(g->group->name());
  return out;
}

bool Rig::has_joint_group(const std::string& name) const {
  for (const auto& g : groups_) {
    if (g->group->name() == name) return true;
  }
  return false;
}

JointGroup& Rig::joint_group(const std::string& name) {
  for (auto& g : groups_) {
    if (g->group->name() == name) return *g->group;
  }
  std::string known;
  for (const auto& g : groups_) known += (known.empty() ? "" : ", ") + g->group->name();
  throw std::out_of_range("rig '" + config_.name + "' has no joint group '" + name + "' (joint groups: " +
                          (known.empty() ? std::string("none") : known) +
                          (state_ == LifecycleState::kUnconfigured ? "; the rig is not configured" : "") + ")");
}

bool Rig::has_stereo() const { return camera_ != nullptr; }

StereoCamera& Rig::stereo() {
  if (!camera_) throw std::out_of_range("rig '" + config_.name + "' has no stereo camera");
  return *camera_->camera;
}

std::vector<std::string> Rig::camera_names() const {
  std::vector<std::string> out;
  for (const auto& m : cameras_) out.push_back(m->camera->name());
  return out;
}

Camera& Rig::camera(const std::string& name) {
  for (auto& m : cameras_) {
    if (m->camera->name() == name) return *m->camera;
  }
  std::string known;
  for (const auto& m : cameras_) known += (known.empty() ? "" : ", ") + m->camera->name();
  throw std::out_of_range("rig '" + config_.name + "' has no camera '" + name + "' (cameras: " +
                          (known.empty() ? std::string("none") : known) +
                          (state_ == LifecycleState::kUnconfigured ? "; the rig is not configured" : "") + ")");
}

Status Rig::write(const std::string& group, const JointCommand& command) {
  if (!has_joint_group(group)) return {StatusCode::kInvalidArgument, "rig has no joint group '" + group + "'"};
  return joint_group(group).write(command);
}

Status Rig::step() {
  if (state_ != LifecycleState::kActive) {
    return {StatusCode::kNotActive, std::string("rig is ") + lifecycle_state_name(state_) + ", not active"};
  }
  record_initial_if_pending();
  serve_stop_request();
  Status first;
  for (auto& g : groups_) {
    Status s = g->group->advance_tick();
    if (!s && first.is_ok()) first = s;
  }
  // During the step a backend reading the rig's clock sees the instant the tick ends at.
  if (clock_) time_->set_simulated(time_->now().time_ns + seconds_to_ns(config_.tick_seconds));
  for (auto& slot : backends_) {
    Backend* b = slot->backend.get();
    const Status s = slot->thread ? slot->thread->run(CallKind::kStep, "step", [b] { return b->step(); }) : b->step();
    if (!s && first.is_ok()) first = named(slot->name, s);
  }
  cut_off_hung_backends();
  if (clock_) time_->set_simulated(clock_->now_ns());
  show_external_joints();
  // A backend at the end of its data does not advance: the tick count stays honest.
  if (first.code() == StatusCode::kEndOfStream) return first;
  ++tick_;
  if (recorder_) {
    for (auto& g : groups_) recorder_->record_commands(tick_, g->group->name(), g->group->last_command());
  }
  // A stop asked for while the backends stepped acts now, not a tick later.
  if (serve_stop_request() || (!stop_reason_.empty() && first.is_ok())) {
    return {StatusCode::kEmergencyStop, "rig '" + config_.name + "' is in emergency stop (" + stop_reason_ +
                                            "): joints hold their position; deactivate and activate to resume"};
  }
  return first;
}

Status Rig::emergency_stop(const std::string& reason) {
  if (state_ != LifecycleState::kActive) {
    return {StatusCode::kNotActive, std::string("rig is ") + lifecycle_state_name(state_) + ", not active"};
  }
  stop_reason_ = reason.empty() ? std::string("emergency stop") : reason;
  Status first;
  for (auto& g : groups_) {
    Status s = g->group->emergency_stop(stop_reason_);
    if (!s && first.is_ok()) first = s;
  }
  return first;
}

Status Rig::observe(Observation& obs) {
  if (state_ == LifecycleState::kUnconfigured) return {StatusCode::kNotActive, "rig is not configured"};
  obs.tick = tick_;
  Status first;
  obs.has_frame = false;
  if (camera_) {
    obs.frame_status = camera_->camera->read(obs.frame);
    if (obs.frame_status.code() == StatusCode::kDeviceError) {
      obs.frame_status = named(backends_[camera_->backend]->name, obs.frame_status);
    }
    obs.has_frame = obs.frame_status.is_ok() || obs.frame_status.code() == StatusCode::kStale;
    if (!obs.frame_status) first = obs.frame_status;
  } else {
    obs.frame_status = Status::ok();
  }
  obs.joints.resize(groups_.size());
  const std::int64_t tolerance_ns = seconds_to_ns(config_.stale_tolerance);
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    GroupObservation& g = obs.joints[i];
    g.name = groups_[i]->group->name();
    // At the frame's instant when there is a frame: devices and cameras sample apart.
    g.status = obs.has_frame ? groups_[i]->group->read_at(obs.frame.stamp, g.state) : groups_[i]->group->read(g.state);
    if (!g.status && first.is_ok()) first = g.status;
    if (g.status && obs.has_frame && first.is_ok() &&
        (!same_clock(g.state.stamp, obs.frame.stamp) ||
         std::llabs(g.state.stamp.time_ns - obs.frame.stamp.time_ns) > tolerance_ns)) {
      std::ostringstream msg;
      msg << "joint group '" << g.name << "' state at " << g.state.stamp.seconds() << " s ("
          << clock_name(g.state.stamp) << ") is not at the frame's time " << obs.frame.stamp.seconds()
          << " s (" << clock_name(obs.frame.stamp) << ")";
      first = Status(StatusCode::kStale, msg.str());
    }
  }
  cut_off_hung_backends();
  if (recorder_) {
    recorder_->record(obs);
    if (obs.tick == 0) initial_record_pending_ = false;
  }
  return first;
}

void Rig::record_to(const std::filesystem::path& dir) {
  if (state_ == LifecycleState::kActive) throw std::logic_error("rig '" + config_.name + "': record_to() must come before activate()");
  record_dir_ = dir;
}

std::string Rig::backend_info_json() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& slot : backends_) {
    const std::string& name = slot->name;
    const Backend* b = slot->backend.get();
    std::string info;
    if (slot->thread) {
      auto text = std::make_shared<std::string>();
      const Status s = slot->thread->run(CallKind::kStep, "info_json", [b, text] { return *text = b->info_json(), Status::ok(); });
      if (slot->thread->hung()) {
        out[name] = {{"hung", slot->thread->hung_message()}};
        continue;
      }
      if (!s) throw std::runtime_error(s.message());
      info = *text;
    } else {
      info = b->info_json();
    }
    auto parsed = nlohmann::ordered_json::parse(info, nullptr, false);
    if (parsed.is_discarded()) {
      throw std::runtime_error("backend '" + name + "': info_json() is not valid JSON: " + info.substr(0, 200));
    }
    out[name] = std::move(parsed);
  }
  return out.dump();
}

std::shared_ptr<const model::RobotModel> Rig::model() const {
  if (!model_) model_ = std::make_shared<const model::RobotModel>(load_model(config_));
  return model_;
}

}  // namespace eyehand::rig

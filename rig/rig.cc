#include "rig/rig.h"

#include "rig/backend_contexts.h"
#include "rig/plugin_loader.h"
#include "rig/step_deadline.h"
#include "rig/load.h"
#include "rig/recording.h"
#include "rig/step_limit.h"

#include "model/robot_model.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace eyehand::rig {

// Members are destroyed in reverse order: the component before the backend that
// made it (and the backend before the plugin library its deleter holds).
struct Rig::GroupSlot {
  std::shared_ptr<Backend> backend;
  std::unique_ptr<JointGroup> group;
};
struct Rig::CameraSlot {
  std::string backend_name;
  std::shared_ptr<Backend> backend;
  std::unique_ptr<StereoCamera> camera;
};
struct Rig::MonoSlot {
  std::shared_ptr<Backend> backend;
  std::unique_ptr<Camera> camera;
};

Rig::Rig(RigConfig config) : config_(std::move(config)) {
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

void Rig::configure() {
  if (state_ != LifecycleState::kUnconfigured) {
    throw std::logic_error("rig '" + config_.name + "': configure needs state unconfigured, it is " +
                           lifecycle_state_name(state_));
  }
  try {
    std::vector<std::string> names;
    for (const auto& c : config_.components) names.push_back(c.backend);
    registry_ = std::make_unique<BackendRegistry>(plugin_search_path(config_.plugin_path), names);
    auto backend_for = [&](const ComponentConfig& c) -> std::shared_ptr<Backend> {
      for (const auto& [name, b] : backends_) {
        if (name == c.backend) return b;
      }
      if (!registry_->find(c.backend)) {
        throw ConfigError(config_.source, c.backend_line, "components." + c.name + ".backend",
                          "unknown backend '" + c.backend + "' (known: " + registry_->known_names() + ")");
      }
      std::shared_ptr<Backend> b = registry_->create(c.backend, make_backend_context(config_, c.backend));
      backends_.emplace_back(c.backend, b);
      return b;
    };
    for (const auto& [name, section] : config_.backends) {
      bool used = false;
      for (const auto& c : config_.components) used |= c.backend == name;
      if (!used) {
        throw ConfigError(config_.source, section.line(), "backends." + name,
                          "no component uses backend '" + name + "'");
      }
    }
    for (const auto& c : config_.components) {
      std::shared_ptr<Backend> b = backend_for(c);
      const ComponentContext ctx = make_component_context(config_, c);
      if (c.kind == ComponentKind::kJointGroup) {
        auto slot = std::make_unique<GroupSlot>();
        slot->backend = b;
        slot->group = b->make_joint_group(ctx);
        if (!slot->group) throw std::runtime_error("backend '" + c.backend + "' made no joint group for '" + c.name + "'");
        groups_.push_back(std::move(slot));
      } else if (c.kind == ComponentKind::kCamera) {
        auto slot = std::make_unique<MonoSlot>();
        slot->backend = b;
        slot->camera = b->make_camera(ctx);
        if (!slot->camera) throw std::runtime_error("backend '" + c.backend + "' made no camera for '" + c.name + "'");
        cameras_.push_back(std::move(slot));
      } else {
        camera_ = std::make_unique<CameraSlot>();
        camera_->backend_name = c.backend;
        camera_->backend = b;
        camera_->camera = b->make_stereo_camera(ctx);
        if (!camera_->camera) throw std::runtime_error("backend '" + c.backend + "' made no camera for '" + c.name + "'");
      }
    }
    for (const auto& [name, b] : backends_) {
      if (!clock_) clock_ = b->clock();
      if (!target_) target_ = b->target_placer();
      if (!ground_truth_) ground_truth_ = b->ground_truth();
    }
    make_steppers();
    for (auto& g : groups_) g->group->configure();
    if (camera_) camera_->camera->configure();
    for (auto& m : cameras_) m->camera->configure();
    // Every backend gets the same step limit: nothing a protocol writes jumps.
    std::shared_ptr<const model::RobotModel> robot = model_;
    if (!robot && !config_.model.empty()) {
      // The joint limits are all that is needed here: no meshes.
      robot = std::make_shared<const model::RobotModel>(load_model(config_, false));
    }
    for (auto& g : groups_) {
      const ComponentConfig* c = config_.find(g->group->name());
      g->group->limit_steps(step_velocity_limits(c->params, g->group->spec(), robot.get()), config_.tick_seconds);
    }
  } catch (...) {
    release();
    throw;
  }
  state_ = LifecycleState::kInactive;
}

void Rig::make_steppers() {
  steppers_.clear();
  for (const auto& [name, b] : backends_) {
    const BackendEntry* entry = registry_->find(name);
    const double fallback = entry && entry->library ? 1.0 : 0.0;  // plugins: 1 s
    double deadline = fallback;
    if (const auto it = config_.backends.find(name); it != config_.backends.end() && it->second.has("step_deadline"))
      deadline = it->second.get_in<double>("step_deadline", fallback, 1e-3, 600.0, "s");
    steppers_.push_back(deadline > 0 ? std::make_unique<DeadlineStepper>(b, name, deadline) : nullptr);
  }
}

bool Rig::hung(std::size_t backend) const {
  return backend < steppers_.size() && steppers_[backend] && steppers_[backend]->hung();
}

void Rig::release() {
  recorder_.reset();
  // The components of a backend whose late step is still running are left alone: the
  // step may be inside them.
  auto of_hung = [&](const std::shared_ptr<Backend>& b) {
    for (std::size_t i = 0; i < backends_.size(); ++i)
      if (backends_[i].second == b && hung(i) && steppers_[i]->step_running()) return true;
    return false;
  };
  for (auto& g : groups_) {
    if (!g->group) continue;
    if (of_hung(g->backend)) {
      keep_forever(std::shared_ptr<JointGroup>(std::move(g->group)));
    } else {
      g->group->cleanup();
    }
  }
  if (camera_ && camera_->camera) {
    if (of_hung(camera_->backend)) {
      keep_forever(std::shared_ptr<StereoCamera>(std::move(camera_->camera)));
    } else {
      camera_->camera->cleanup();
    }
  }
  for (auto& m : cameras_) {
    if (!m->camera) continue;
    if (of_hung(m->backend)) {
      keep_forever(std::shared_ptr<Camera>(std::move(m->camera)));
    } else {
      m->camera->cleanup();
    }
  }
  steppers_.clear();  // joins each thread, or leaves a hung one running
  groups_.clear();
  camera_.reset();
  cameras_.clear();
  clock_ = nullptr;
  target_ = nullptr;
  ground_truth_ = nullptr;
  backends_.clear();
  // The registry goes last: it holds the plugin libraries.
  registry_.reset();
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
    for (auto& [name, b] : backends_) {
      b->on_rig_activate();
      ++streaming;
    }
  } catch (...) {
    for (std::size_t i = streaming; i > 0; --i) {
      try {
        backends_[i - 1].second->on_rig_deactivate();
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
  stop_reason_.clear();
  for (std::size_t i = 0; i < backends_.size(); ++i)
    if (!hung(i)) backends_[i].second->on_rig_deactivate();
  for (auto& g : groups_) g->group->deactivate();
  if (camera_) camera_->camera->deactivate();
  for (auto& m : cameras_) m->camera->deactivate();
  if (recorder_) {
    record_initial_if_pending();
    recorder_->finish();
    recorder_.reset();
    record_dir_.clear();  // a second activate must not overwrite the finished recording
  }
  state_ = LifecycleState::kInactive;
}

void Rig::cleanup() {
  if (state_ == LifecycleState::kUnconfigured) return;
  if (state_ == LifecycleState::kActive) deactivate();
  release();
  state_ = LifecycleState::kUnconfigured;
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
  Status first;
  for (auto& g : groups_) {
    Status s = g->group->advance_tick();
    if (!s && first.is_ok()) first = s;
  }
  for (std::size_t i = 0; i < backends_.size(); ++i) {
    const auto& [name, b] = backends_[i];
    const bool was_hung = hung(i);
    Status s = steppers_[i] ? steppers_[i]->step() : b->step();
    if (!was_hung && hung(i)) {
      // Nothing of this backend is called again: its step may still be running.
      for (auto& g : groups_)
        if (g->backend == b) g->group->mark_unreachable(s.message());
      if (camera_ && camera_->backend == b) camera_->camera->mark_unreachable(s.message());
      for (auto& m : cameras_)
        if (m->backend == b) m->camera->mark_unreachable(s.message());
      if (ground_truth_ == b->ground_truth()) ground_truth_ = nullptr;
      if (target_ == b->target_placer()) target_ = nullptr;
      if (clock_ == b->clock()) clock_ = nullptr;
    }
    if (!s && first.is_ok()) first = hung(i) ? s : Status(s.code(), "backend '" + name + "': " + s.message());
  }
  // A backend at the end of its data does not advance: the tick count stays honest.
  if (first.code() == StatusCode::kEndOfStream) return first;
  ++tick_;
  if (recorder_) {
    for (auto& g : groups_) recorder_->record_commands(tick_, g->group->name(), g->group->last_command());
  }
  if (!stop_reason_.empty() && first.is_ok()) {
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
      obs.frame_status = Status(StatusCode::kDeviceError, "backend '" + camera_->backend_name + "': " + obs.frame_status.message());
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
  for (std::size_t i = 0; i < backends_.size(); ++i) {
    const auto& [name, b] = backends_[i];
    if (hung(i)) {
      out[name] = {{"hung", "step() missed its step_deadline"}};
      continue;
    }
    const std::string info = b->info_json();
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

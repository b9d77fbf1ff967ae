#include "rig/bounded_components.h"

#include <utility>

namespace eyehand::rig {

namespace {

// The lifecycle of a stand-in, forwarded to the backend's component on its thread. A
// backend that hung is not entered again: deactivate and cleanup then only change state.
template <typename Base, typename Inner>
class BoundedComponent : public Base {
 public:
  BoundedComponent(std::unique_ptr<Inner> inner, std::shared_ptr<BackendThread> thread)
      : Base(inner->name()), inner_(std::move(inner)), thread_(std::move(thread)) {}
  ~BoundedComponent() override { thread_->dispose(std::shared_ptr<Inner>(std::move(inner_))); }

 protected:
  Inner* inner() const { return inner_.get(); }
  BackendThread& thread() const { return *thread_; }
  void configure_inner() {
    Inner* in = inner_.get();
    thread_->run_or_throw(CallKind::kConfigure, "configure", [in] { in->configure(); });
  }
  void activate_inner() {
    Inner* in = inner_.get();
    thread_->run_or_throw(CallKind::kStep, "activate", [in] { in->activate(); });
  }
  void do_deactivate() override {
    if (thread_->hung()) return;
    Inner* in = inner_.get();
    thread_->run_or_throw(CallKind::kStep, "deactivate", [in] {
      if (in->is_active()) in->deactivate();
    });
  }
  void do_cleanup() override {
    if (thread_->hung()) return;
    Inner* in = inner_.get();
    thread_->run_or_throw(CallKind::kStep, "cleanup", [in] { in->cleanup(); });
  }

 private:
  std::unique_ptr<Inner> inner_;
  std::shared_ptr<BackendThread> thread_;
};

class BoundedJointGroup final : public BoundedComponent<JointGroup, JointGroup> {
 public:
  using BoundedComponent::BoundedComponent;

 protected:
  void do_configure() override {
    configure_inner();
    JointGroup* in = inner();
    set_spec(thread().get<JointGroupSpec>(CallKind::kConfigure, "spec", [in] { return in->spec(); }));
  }
  void do_activate() override {
    activate_inner();
    JointGroup::do_activate();  // holds the measured position through the stand-in's own checks
  }
  Status do_read(JointGroupState& state) override {
    JointGroup* in = inner();
    auto buffer = std::make_shared<JointGroupState>();
    const Status s = thread().run(CallKind::kIo, "read", [in, buffer] { return in->read(*buffer); });
    if (s || s.code() == StatusCode::kStale) state = *buffer;
    return s;
  }
  Status do_write(const std::vector<double>& targets) override {
    JointGroup* in = inner();
    return thread().run(CallKind::kIo, "write", [in, targets] { return in->write(JointCommand::position(targets)); });
  }
  Status do_write_velocity(const std::vector<double>& velocities) override {
    JointGroup* in = inner();
    return thread().run(CallKind::kIo, "write", [in, velocities] { return in->write(JointCommand::velocity(velocities)); });
  }
  Status do_write_effort(const std::vector<double>& efforts) override {
    JointGroup* in = inner();
    return thread().run(CallKind::kIo, "write", [in, efforts] { return in->write(JointCommand::effort(efforts)); });
  }
};

class BoundedStereoCamera final : public BoundedComponent<StereoCamera, StereoCamera> {
 public:
  using BoundedComponent::BoundedComponent;
  bool supports_regions() const override { return regions_; }

 protected:
  void do_configure() override {
    configure_inner();
    StereoCamera* in = inner();
    set_spec(thread().get<StereoSpec>(CallKind::kConfigure, "spec", [in] { return in->spec(); }));
    regions_ = thread().get<bool>(CallKind::kConfigure, "supports_regions", [in] { return in->supports_regions(); });
  }
  void do_activate() override { activate_inner(); }
  Status do_read(StereoFrame& frame) override {
    StereoCamera* in = inner();
    auto buffer = std::make_shared<StereoFrame>();
    const cv::Rect left = requested_left(), right = requested_right();
    const Status s = thread().run(CallKind::kIo, "read", [in, buffer, left, right] {
      in->request_regions(left, right);
      return in->read(*buffer);
    });
    if (s || s.code() == StatusCode::kStale) frame = *buffer;
    return s;
  }

 private:
  bool regions_ = false;
};

class BoundedCamera final : public BoundedComponent<Camera, Camera> {
 public:
  using BoundedComponent::BoundedComponent;

 protected:
  void do_configure() override {
    configure_inner();
    Camera* in = inner();
    set_spec(thread().get<CameraSpec>(CallKind::kConfigure, "spec", [in] { return in->spec(); }));
  }
  void do_activate() override { activate_inner(); }
  Status do_read(CameraFrame& frame) override {
    Camera* in = inner();
    auto buffer = std::make_shared<CameraFrame>();
    const Status s = thread().run(CallKind::kIo, "read", [in, buffer] { return in->read(*buffer); });
    if (s || s.code() == StatusCode::kStale) frame = *buffer;
    return s;
  }
};

// The sim parts hold the backend (disposed on its thread by the rig) by raw pointer: they
// are destroyed before it.
class BoundedClock final : public SimClock {
 public:
  BoundedClock(SimClock* inner, std::shared_ptr<BackendThread> thread) : inner_(inner), thread_(std::move(thread)) {
    tick_seconds_ = thread_->get<double>(CallKind::kConfigure, "tick_seconds", [inner] { return inner->tick_seconds(); });
    last_ns_ = thread_->get<std::int64_t>(CallKind::kConfigure, "now_ns", [inner] { return inner->now_ns(); });
  }
  Status step() override {
    SimClock* in = inner_;
    return thread_->run(CallKind::kStep, "clock step", [in] { return in->step(); });
  }
  // The last time read once the backend hung: a clock has no status to say so.
  std::int64_t now_ns() const override {
    SimClock* in = inner_;
    auto out = std::make_shared<std::int64_t>(last_ns_);
    if (thread_->run(CallKind::kIo, "now_ns", [in, out] { return *out = in->now_ns(), Status::ok(); })) last_ns_ = *out;
    return last_ns_;
  }
  double tick_seconds() const override { return tick_seconds_; }

 private:
  SimClock* inner_;
  std::shared_ptr<BackendThread> thread_;
  double tick_seconds_ = 0.0;
  mutable std::int64_t last_ns_ = 0;
};

class BoundedTargetPlacer final : public TargetPlacer {
 public:
  BoundedTargetPlacer(TargetPlacer* inner, std::shared_ptr<BackendThread> thread) : inner_(inner), thread_(std::move(thread)) {}
  Status place(const Eigen::Vector3d& world_position) override {
    TargetPlacer* in = inner_;
    const Eigen::Vector3d p = world_position;
    return thread_->run(CallKind::kIo, "place", [in, p] { return in->place(p); });
  }
  Status hide() override {
    TargetPlacer* in = inner_;
    return thread_->run(CallKind::kIo, "hide", [in] { return in->hide(); });
  }
  // Nothing once the backend hung.
  std::optional<Eigen::Vector3d> position() const override {
    TargetPlacer* in = inner_;
    auto out = std::make_shared<std::optional<Eigen::Vector3d>>();
    if (!thread_->run(CallKind::kIo, "position", [in, out] { return *out = in->position(), Status::ok(); })) return {};
    return *out;
  }

 private:
  TargetPlacer* inner_;
  std::shared_ptr<BackendThread> thread_;
};

class BoundedGroundTruth final : public GroundTruth {
 public:
  BoundedGroundTruth(GroundTruth* inner, std::shared_ptr<BackendThread> thread) : inner_(inner), thread_(std::move(thread)) {
    left_ = thread_->get<std::string>(CallKind::kConfigure, "left_camera_frame", [inner] { return inner->left_camera_frame(); });
    right_ = thread_->get<std::string>(CallKind::kConfigure, "right_camera_frame", [inner] { return inner->right_camera_frame(); });
  }
  Status link_pose(const std::string& link, Eigen::Isometry3d& world_T_link) const override {
    GroundTruth* in = inner_;
    auto out = std::make_shared<Eigen::Isometry3d>(Eigen::Isometry3d::Identity());
    const Status s = thread_->run(CallKind::kIo, "link_pose", [in, link, out] { return in->link_pose(link, *out); });
    if (s) world_T_link = *out;
    return s;
  }
  // Empty once the backend hung.
  std::vector<std::string> link_names() const override {
    GroundTruth* in = inner_;
    auto out = std::make_shared<std::vector<std::string>>();
    if (!thread_->run(CallKind::kIo, "link_names", [in, out] { return *out = in->link_names(), Status::ok(); })) return {};
    return *out;
  }
  std::string left_camera_frame() const override { return left_; }
  std::string right_camera_frame() const override { return right_; }
  std::string camera_frame(const std::string& component) const override {
    GroundTruth* in = inner_;
    auto out = std::make_shared<std::string>();
    if (!thread_->run(CallKind::kIo, "camera_frame", [in, component, out] { return *out = in->camera_frame(component), Status::ok(); }))
      return "";
    return *out;
  }

 private:
  GroundTruth* inner_;
  std::shared_ptr<BackendThread> thread_;
  std::string left_, right_;
};

class BoundedJointPlayback final : public JointPlayback {
 public:
  BoundedJointPlayback(JointPlayback* inner, std::shared_ptr<BackendThread> thread) : inner_(inner), thread_(std::move(thread)) {}
  // Empty once the backend hung.
  std::vector<std::string> showable_joints() const override {
    JointPlayback* in = inner_;
    auto out = std::make_shared<std::vector<std::string>>();
    if (!thread_->run(CallKind::kConfigure, "showable_joints", [in, out] { return *out = in->showable_joints(), Status::ok(); }))
      return {};
    return *out;
  }
  Status show(const std::vector<std::string>& joints, const std::vector<double>& positions) override {
    JointPlayback* in = inner_;
    return thread_->run(CallKind::kIo, "show", [in, joints, positions] { return in->show(joints, positions); });
  }

 private:
  JointPlayback* inner_;
  std::shared_ptr<BackendThread> thread_;
};

}  // namespace

std::unique_ptr<JointGroup> bounded(std::unique_ptr<JointGroup> inner, std::shared_ptr<BackendThread> thread) {
  return std::make_unique<BoundedJointGroup>(std::move(inner), std::move(thread));
}
std::unique_ptr<StereoCamera> bounded(std::unique_ptr<StereoCamera> inner, std::shared_ptr<BackendThread> thread) {
  return std::make_unique<BoundedStereoCamera>(std::move(inner), std::move(thread));
}
std::unique_ptr<Camera> bounded(std::unique_ptr<Camera> inner, std::shared_ptr<BackendThread> thread) {
  return std::make_unique<BoundedCamera>(std::move(inner), std::move(thread));
}

BoundedSimParts bounded_sim_parts(const std::shared_ptr<Backend>& backend, const std::shared_ptr<BackendThread>& thread) {
  Backend* b = backend.get();
  BoundedSimParts parts;
  if (SimClock* c = thread->get<SimClock*>(CallKind::kConfigure, "clock", [b] { return b->clock(); }))
    parts.clock = std::make_unique<BoundedClock>(c, thread);
  if (TargetPlacer* t = thread->get<TargetPlacer*>(CallKind::kConfigure, "target_placer", [b] { return b->target_placer(); }))
    parts.target = std::make_unique<BoundedTargetPlacer>(t, thread);
  if (GroundTruth* g = thread->get<GroundTruth*>(CallKind::kConfigure, "ground_truth", [b] { return b->ground_truth(); }))
    parts.truth = std::make_unique<BoundedGroundTruth>(g, thread);
  if (JointPlayback* p = thread->get<JointPlayback*>(CallKind::kConfigure, "joint_playback", [b] { return b->joint_playback(); }))
    parts.playback = std::make_unique<BoundedJointPlayback>(p, thread);
  return parts;
}

}  // namespace eyehand::rig

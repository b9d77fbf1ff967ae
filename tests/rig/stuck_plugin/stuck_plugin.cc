// A plugin that stops returning in the entry point it is told to: the mock backend
// (rig/backends/mock) behind wrappers that count every call the rig makes into the plugin
// (backend, components, clock, target placer, ground truth, destructors) and, at the
// (hang_after + 1)-th call of entry `hang_in`, sleep `hang_seconds` inside it, as a
// driver blocked on a device that went silent does. What the rig's deadlines are tested
// against (step_deadline_test.cc): besides its entry point it exports
//   long eyehand_stuck_plugin_calls(void);          calls entered since the last create
//   long eyehand_stuck_plugin_calls_at_hang(void);  calls entered when the hang began, -1 before
//   long eyehand_stuck_plugin_calls_of(const char*); calls of one entry
//
//   backends:
//     stuck: {hang_in: read, hang_after: 2, hang_seconds: 1e6}   # defaults: step, 3, 1e6
#include "rig/backends/mock/mock_backend.h"
#include "rig/plugin_api.h"

#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>

namespace {

using namespace eyehand::rig;

// Every entry point the wrappers count, by the name `hang_in` takes.
constexpr const char* kEntries[] = {
    "create", "make_joint_group", "make_stereo_camera", "clock", "target_placer", "ground_truth", "step",
    "on_rig_activate", "on_rig_deactivate", "info_json", "configure", "activate", "deactivate", "cleanup", "read",
    "write", "frame_read", "supports_regions", "now_ns", "tick_seconds", "clock_step", "link_pose", "link_names",
    "left_camera_frame", "right_camera_frame", "camera_frame", "place", "hide", "position", "destroy"};
constexpr int kEntryCount = sizeof kEntries / sizeof kEntries[0];

struct Counters {
  std::atomic<long> total{0};
  std::atomic<long> at_hang{-1};
  std::atomic<long> of[kEntryCount] = {};
  std::string hang_in;
  long hang_after = 0;
  double hang_seconds = 1e6;
};
Counters& counters() {
  static Counters c;
  return c;
}

int entry_index(const char* name) {
  for (int i = 0; i < kEntryCount; ++i)
    if (std::strcmp(kEntries[i], name) == 0) return i;
  return -1;
}

// Counts a call of `name` and hangs in it when it is the one chosen.
void enter(const char* name) {
  Counters& c = counters();
  const long total = ++c.total;
  const long n = ++c.of[entry_index(name)];
  if (c.hang_in == name && n == c.hang_after + 1) {
    c.at_hang = total;
    std::this_thread::sleep_for(std::chrono::duration<double>(c.hang_seconds));
  }
}

class StuckJointGroup final : public JointGroup {
 public:
  explicit StuckJointGroup(std::unique_ptr<JointGroup> inner) : JointGroup(inner->name()), inner_(std::move(inner)) {}
  ~StuckJointGroup() override { enter("destroy"); }

 protected:
  void do_configure() override {
    enter("configure");
    inner_->configure();
    set_spec(inner_->spec());
  }
  void do_activate() override {
    enter("activate");
    inner_->activate();
  }
  void do_deactivate() override {
    enter("deactivate");
    inner_->deactivate();
  }
  void do_cleanup() override {
    enter("cleanup");
    inner_->cleanup();
  }
  Status do_read(JointGroupState& state) override {
    enter("read");
    return inner_->read(state);
  }
  Status do_write(const std::vector<double>& targets) override {
    enter("write");
    return inner_->write(JointCommand::position(targets));
  }

 private:
  std::unique_ptr<JointGroup> inner_;
};

class StuckStereoCamera final : public StereoCamera {
 public:
  explicit StuckStereoCamera(std::unique_ptr<StereoCamera> inner) : StereoCamera(inner->name()), inner_(std::move(inner)) {}
  ~StuckStereoCamera() override { enter("destroy"); }
  bool supports_regions() const override {
    enter("supports_regions");
    return false;
  }

 protected:
  void do_configure() override {
    enter("configure");
    inner_->configure();
    set_spec(inner_->spec());
  }
  void do_activate() override {
    enter("activate");
    inner_->activate();
  }
  void do_deactivate() override {
    enter("deactivate");
    inner_->deactivate();
  }
  void do_cleanup() override {
    enter("cleanup");
    inner_->cleanup();
  }
  Status do_read(StereoFrame& frame) override {
    enter("frame_read");
    return inner_->read(frame);
  }

 private:
  std::unique_ptr<StereoCamera> inner_;
};

class StuckClock final : public SimClock {
 public:
  explicit StuckClock(SimClock* inner) : inner_(inner) {}
  Status step() override {
    enter("clock_step");
    return inner_->step();
  }
  std::int64_t now_ns() const override {
    enter("now_ns");
    return inner_->now_ns();
  }
  double tick_seconds() const override {
    enter("tick_seconds");
    return inner_->tick_seconds();
  }

 private:
  SimClock* inner_;
};

class StuckTargetPlacer final : public TargetPlacer {
 public:
  explicit StuckTargetPlacer(TargetPlacer* inner) : inner_(inner) {}
  Status place(const Eigen::Vector3d& p) override {
    enter("place");
    return inner_->place(p);
  }
  Status hide() override {
    enter("hide");
    return inner_->hide();
  }
  std::optional<Eigen::Vector3d> position() const override {
    enter("position");
    return inner_->position();
  }

 private:
  TargetPlacer* inner_;
};

class StuckGroundTruth final : public GroundTruth {
 public:
  explicit StuckGroundTruth(GroundTruth* inner) : inner_(inner) {}
  Status link_pose(const std::string& link, Eigen::Isometry3d& pose) const override {
    enter("link_pose");
    return inner_->link_pose(link, pose);
  }
  std::vector<std::string> link_names() const override {
    enter("link_names");
    return inner_->link_names();
  }
  std::string left_camera_frame() const override {
    enter("left_camera_frame");
    return inner_->left_camera_frame();
  }
  std::string right_camera_frame() const override {
    enter("right_camera_frame");
    return inner_->right_camera_frame();
  }
  std::string camera_frame(const std::string& component) const override {
    enter("camera_frame");
    return inner_->camera_frame(component);
  }

 private:
  GroundTruth* inner_;
};

class StuckBackend final : public Backend {
 public:
  explicit StuckBackend(const BackendContext& ctx) : mock_(make_mock_backend(mock_context(ctx))) {
    clock_ = std::make_unique<StuckClock>(mock_->clock());
    target_ = std::make_unique<StuckTargetPlacer>(mock_->target_placer());
    truth_ = std::make_unique<StuckGroundTruth>(mock_->ground_truth());
  }
  ~StuckBackend() override { enter("destroy"); }

  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    enter("make_joint_group");
    return std::make_unique<StuckJointGroup>(mock_->make_joint_group(ctx));
  }
  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    enter("make_stereo_camera");
    return std::make_unique<StuckStereoCamera>(mock_->make_stereo_camera(ctx));
  }
  Status step() override {
    enter("step");
    return mock_->step();
  }
  void on_rig_activate() override {
    enter("on_rig_activate");
    mock_->on_rig_activate();
  }
  void on_rig_deactivate() override {
    enter("on_rig_deactivate");
    mock_->on_rig_deactivate();
  }
  SimClock* clock() override {
    enter("clock");
    return clock_.get();
  }
  TargetPlacer* target_placer() override {
    enter("target_placer");
    return target_.get();
  }
  GroundTruth* ground_truth() override {
    enter("ground_truth");
    return truth_.get();
  }
  std::string info_json() const override {
    enter("info_json");
    return mock_->info_json();
  }

 private:
  // The section less this plugin's own keys, read here, so that the mock's finish() passes.
  static BackendContext mock_context(const BackendContext& ctx) {
    Counters& c = counters();
    c.hang_in = ctx.params.get<std::string>("hang_in", "step");
    if (entry_index(c.hang_in.c_str()) < 0) ctx.params.fail("hang_in", "not an entry point of this plugin");
    c.hang_after = ctx.params.get<int>("hang_after", 3);
    c.hang_seconds = ctx.params.get<double>("hang_seconds", 1e6);
    return ctx;
  }

  std::unique_ptr<Backend> mock_;
  std::unique_ptr<SimClock> clock_;
  std::unique_ptr<TargetPlacer> target_;
  std::unique_ptr<GroundTruth> truth_;
};

Backend* create(const BackendContext& context) {
  Counters& c = counters();
  c.total = 0;
  c.at_hang = -1;
  for (auto& n : c.of) n = 0;
  c.hang_in.clear();  // no hang while the section is read
  auto* backend = new StuckBackend(context);
  enter("create");  // after reading the section, so that a hang in create is one
  return backend;
}

const EyehandRigPluginV1 kDescriptor{kRigPluginAbiVersion, "stuck", "the mock backend, with an entry point that stops returning",
                                     &create, EYEHAND_RIG_BUILD_FINGERPRINT};

}  // namespace

extern "C" {
__attribute__((visibility("default"))) const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) { return &kDescriptor; }
__attribute__((visibility("default"))) long eyehand_stuck_plugin_calls(void) { return counters().total; }
__attribute__((visibility("default"))) long eyehand_stuck_plugin_calls_at_hang(void) { return counters().at_hang; }
__attribute__((visibility("default"))) long eyehand_stuck_plugin_calls_of(const char* entry) {
  const int i = entry_index(entry);
  return i < 0 ? -1 : counters().of[i].load();
}
}

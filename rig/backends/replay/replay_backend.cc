#include "rig/backends/replay/replay_backend.h"

#include "rig/recording.h"

#include <algorithm>

namespace eyehand::rig {

namespace {

struct ReplayCursor {
  std::uint64_t tick = 0;
};

// Index of the last sample at or before `tick`, or -1.
template <typename Sample>
std::ptrdiff_t at_or_before(const std::vector<Sample>& samples, std::uint64_t tick) {
  auto it = std::upper_bound(samples.begin(), samples.end(), tick,
                             [](std::uint64_t t, const Sample& s) { return t < s.tick; });
  return static_cast<std::ptrdiff_t>(it - samples.begin()) - 1;
}

class ReplayJointGroup final : public JointGroup {
 public:
  ReplayJointGroup(const std::string& name, const std::shared_ptr<const RecordingReader>& rec,
                   const std::string& source, const ReplayCursor& cursor)
      : JointGroup(name), rec_(rec), source_(source), cursor_(cursor), samples_(&rec->group(source)) {
    for (const auto& [n, spec] : rec->layout().groups) {
      if (n == source) spec_ = spec;
    }
  }
  std::size_t commands_received() const { return commands_; }

 protected:
  void do_configure() override {
    set_spec(spec_);
    commands_ = 0;
  }
  Status do_read(JointGroupState& state) override {
    const std::ptrdiff_t i = at_or_before(*samples_, cursor_.tick);
    if (i < 0) return {StatusCode::kNoData, "recording has no state of '" + source_ + "' at or before tick " + std::to_string(cursor_.tick)};
    const RecordedGroupSample& s = (*samples_)[static_cast<std::size_t>(i)];
    state = s.state;
    return s.status;
  }
  Status do_write(const std::vector<double>&) override {
    ++commands_;  // accepted and counted; a recording cannot be changed
    return Status::ok();
  }

 private:
  std::shared_ptr<const RecordingReader> rec_;
  std::string source_;
  const ReplayCursor& cursor_;
  const std::vector<RecordedGroupSample>* samples_;
  JointGroupSpec spec_;
  std::size_t commands_ = 0;
};

class ReplayStereoCamera final : public StereoCamera {
 public:
  ReplayStereoCamera(const std::string& name, const std::shared_ptr<const RecordingReader>& rec, const ReplayCursor& cursor)
      : StereoCamera(name), rec_(rec), cursor_(cursor) {}

 protected:
  void do_configure() override {
    if (!rec_->layout().stereo) throw std::runtime_error("recording '" + rec_->dir().string() + "' has no stereo camera");
    set_spec(*rec_->layout().stereo);
    loaded_ = -1;
  }
  void do_cleanup() override { frame_ = StereoFrame{}; }
  Status do_read(StereoFrame& frame) override {
    const auto& frames = rec_->frames();
    const std::ptrdiff_t i = at_or_before(frames, cursor_.tick);
    if (i < 0 || frames[static_cast<std::size_t>(i)].tick != cursor_.tick) {
      return {StatusCode::kNoData, "recording has no frame at tick " + std::to_string(cursor_.tick)};
    }
    const RecordedSample& s = frames[static_cast<std::size_t>(i)];
    if (s.status.code() != StatusCode::kOk && s.status.code() != StatusCode::kStale) return s.status;
    if (loaded_ != i) {
      try {
        rec_->load_frame(s.index, frame_);
      } catch (const std::exception& e) {
        return {StatusCode::kDeviceError, e.what()};
      }
      frame_.stamp = s.stamp;
      loaded_ = i;
    }
    frame = frame_;
    return s.status;
  }

 private:
  std::shared_ptr<const RecordingReader> rec_;
  const ReplayCursor& cursor_;
  StereoFrame frame_;
  std::ptrdiff_t loaded_ = -1;
};

class ReplayBackend final : public Backend {
 public:
  explicit ReplayBackend(const BackendContext& ctx) {
    const std::filesystem::path dir = ctx.params.require_path("recording");
    ctx.params.finish();
    rec_ = std::make_shared<const RecordingReader>(dir);
  }

  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    const std::string source = ctx.params.get<std::string>("source", ctx.name);
    ctx.params.finish();
    bool found = false;
    for (const auto& [n, spec] : rec_->layout().groups) found |= n == source;
    if (!found) {
      std::string known;
      for (const auto& [n, spec] : rec_->layout().groups) known += (known.empty() ? "" : ", ") + n;
      ctx.params.fail("source", "recording '" + rec_->dir().string() + "' has no joint group '" + source +
                                    "' (it has: " + known + ")");
    }
    return std::make_unique<ReplayJointGroup>(ctx.name, rec_, source, cursor_);
  }
  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    ctx.params.accept("source");
    ctx.params.finish();
    if (rec_->layout().camera.empty()) ctx.params.fail("backend", "recording '" + rec_->dir().string() + "' has no stereo camera");
    return std::make_unique<ReplayStereoCamera>(ctx.name, rec_, cursor_);
  }

  Status step() override {
    if (cursor_.tick >= rec_->last_tick()) {
      return {StatusCode::kEndOfStream, "recording '" + rec_->dir().string() + "' ends at tick " + std::to_string(rec_->last_tick())};
    }
    ++cursor_.tick;
    return Status::ok();
  }
  void on_rig_activate() override { cursor_.tick = 0; }
  std::string info_json() const override { return rec_->layout().backend_info_json; }

 private:
  std::shared_ptr<const RecordingReader> rec_;
  ReplayCursor cursor_;
};

}  // namespace

std::unique_ptr<Backend> make_replay_backend(const BackendContext& context) {
  return std::make_unique<ReplayBackend>(context);
}

}  // namespace eyehand::rig

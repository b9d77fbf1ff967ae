#include "tools/serve/watch_observer.h"

#include "rig/rig.h"

namespace eyehand::serve {

namespace {

using rig::Status;
using rig::StatusCode;

void mark(const vision::StereoLedObservation& seen, std::optional<Eigen::Vector2d>& left,
          std::optional<Eigen::Vector2d>& right) {
  if (seen.left.seen) left = seen.left.pixel;
  if (seen.right.seen) right = seen.right.pixel;
}

constexpr std::chrono::milliseconds kStatePeriod{33}, kImagePeriod{66};

}  // namespace

WatchObserver::WatchObserver(rig::Rig& rig, LiveFeed& feed, std::string activity)
    : publisher_(rig, feed, ViewerMode::kWatch), activity_(std::move(activity)) {}

void WatchObserver::on_tick(rig::Rig& rig, const rig::Observation& observation, const protocols::TickView& view) {
  if (stop_requested_.exchange(false)) {
    std::lock_guard<std::mutex> lock(reason_mutex_);
    (void)rig.emergency_stop(stop_reason_);  // its status is the next tick's, which the protocol sees
  }
  const auto now = std::chrono::steady_clock::now();
  if (now < next_state_) return;
  next_state_ = now + kStatePeriod;
  const bool images = now >= next_images_;
  if (images) next_images_ = now + kImagePeriod;

  StateExtras extras;
  extras.status = view.status.to_string();
  extras.activity = activity_;
  if (rig.has_stereo()) {
    const rig::StereoSpec& spec = rig.stereo().spec();
    extras.left.fixation = extras.right.fixation = {spec.cx, spec.cy};
  }
  mark(view.red, extras.left.red, extras.right.red);
  mark(view.blue, extras.left.blue, extras.right.blue);
  if (view.fixation.valid) extras.fixation_error_px = view.fixation.error_px;
  publisher_.publish(rig, observation, extras, images);
}

Status WatchObserver::emergency_stop(const std::string& reason) {
  {
    std::lock_guard<std::mutex> lock(reason_mutex_);
    stop_reason_ = reason;
  }
  stop_requested_ = true;
  return Status::ok();
}

Status WatchObserver::command_joint(const std::string&, const std::string&, double) {
  return {StatusCode::kUnsupported, activity_ + " drives the rig: the viewer only watches"};
}
Status WatchObserver::resume() { return {StatusCode::kUnsupported, activity_ + " drives the rig: it cannot be resumed from the viewer"}; }
Status WatchObserver::play(bool) { return {StatusCode::kUnsupported, "only a recording plays back"}; }
Status WatchObserver::seek(std::uint64_t) { return {StatusCode::kUnsupported, "only a recording has a timeline"}; }

WatchServer::WatchServer(rig::Rig& rig, const std::string& activity, const ServerOptions& options)
    : observer_(std::make_unique<WatchObserver>(rig, feed_, activity)),
      server_(std::make_unique<ViewerServer>(describe_scene(observer_->scene()), feed_, *observer_, options)) {}

}  // namespace eyehand::serve

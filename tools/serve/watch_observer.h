// The viewer of a protocol's run (`eyehand train --serve`): a TickObserver that publishes
// what every hand-eye tick measured, LED detections and fixation error included, without
// touching the run: the page may only watch, and stop the rig.
#pragma once

#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/tick_observer.h"
#include "tools/serve/feed_publisher.h"
#include "tools/serve/viewer_control.h"
#include "tools/serve/viewer_server.h"

#include <atomic>
#include <memory>
#include <chrono>
#include <mutex>
#include <string>

namespace eyehand::serve {

class WatchObserver final : public protocols::TickObserver, public ViewerControl {
 public:
  // On the thread that will drive the rig, before the run starts (the rig configured).
  // `activity` says what runs ("train"), shown on the page.
  WatchObserver(rig::Rig& rig, LiveFeed& feed, std::string activity);

  const SceneDescription& scene() const { return publisher_.scene(); }

  void on_tick(rig::Rig& rig, const rig::Observation& observation, const protocols::TickView& view) override;

  // The emergency stop is carried out at the end of the tick that runs now (the protocol's
  // next commands are then refused, and it ends with their error). The rest is refused:
  // the protocol drives the rig.
  rig::Status emergency_stop(const std::string& reason) override;
  rig::Status command_joint(const std::string& group, const std::string& joint, double position) override;
  rig::Status resume() override;
  rig::Status play(bool playing) override;
  rig::Status seek(std::uint64_t tick) override;

 private:
  FeedPublisher publisher_;
  std::string activity_;
  // A protocol ticks faster than real time: the page gets at most ~30 states and ~15 frames
  // per second of wall-clock time, so that watching costs the run little.
  std::chrono::steady_clock::time_point next_state_{}, next_images_{};
  std::atomic<bool> stop_requested_{false};
  std::mutex reason_mutex_;
  std::string stop_reason_;
};

// A protocol's viewer in one piece: the feed, the observer and the server, stopped in that
// order's reverse when destroyed. Give observer() to the HandEyeLoop.
class WatchServer {
 public:
  // Throws what WatchObserver and ViewerServer throw.
  WatchServer(rig::Rig& rig, const std::string& activity, const ServerOptions& options);
  protocols::TickObserver& observer() { return *observer_; }
  std::string url() const { return server_->url(); }

 private:
  LiveFeed feed_;
  std::unique_ptr<WatchObserver> observer_;
  std::unique_ptr<ViewerServer> server_;
};

}  // namespace eyehand::serve

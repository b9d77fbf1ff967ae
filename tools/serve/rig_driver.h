// `eyehand serve`'s own loop: one thread that owns the rig and ticks it in real time,
// carries out what the page asks (ViewerControl) between ticks, finds the LEDs in the
// stereo pair, and publishes every tick to the feed. A recording is played back the same
// way, with a timeline: run, pause, and seek to any tick.
//
// Every call of the rig, from opening it to destroying it, is made on that one thread:
// the simulator's EGL context, for one, is current on the thread that made it only.
#pragma once

#include "rig/rig.h"
#include "tools/serve/feed_publisher.h"
#include "tools/serve/live_feed.h"
#include "tools/serve/viewer_control.h"
#include "vision/led_detector.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <optional>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace eyehand::serve {

struct DriverOptions {
  // Tick at the rig's tick (s of wall-clock time per tick), as the real rig would; false
  // ticks as fast as the rig steps (a hardware rig's step waits for its frame anyway).
  bool real_time = true;
  // LED detection as the hand-eye experiments configure it (tools/protocols/hand_eye_loop.h).
  vision::LedDetectorConfig detector;
  // Set: the rig replays a recording whose last tick this is (rig::RecordingReader::
  // last_tick): a timeline instead of commands. Playback starts running, or paused at 0.
  std::optional<std::uint64_t> recording_last_tick;
  bool play_on_start = true;
};

// Makes the rig (configured or not), e.g. [&] { return rig::open_rig(path); }.
using RigFactory = std::function<std::unique_ptr<rig::Rig>()>;

class RigDriver final : public ViewerControl {
 public:
  // Starts the loop's thread, which opens the rig with `open` and activates it (every
  // joint holds where it is: nothing moves unless the page asks), then ticks. Returns once
  // the rig is active; throws what `open`, Rig::activate and FeedPublisher throw, the
  // thread ended.
  RigDriver(RigFactory open, LiveFeed& feed, DriverOptions options = {});
  // stop()
  ~RigDriver() override;
  RigDriver(const RigDriver&) = delete;
  RigDriver& operator=(const RigDriver&) = delete;

  // Constant once constructed.
  const SceneDescription& scene() const { return publisher_->scene(); }

  // Ends the loop within a tick; the loop deactivates the rig (a recording it makes is
  // completed) and destroys it, and the thread is joined. Jobs still queued are answered
  // kNotActive.
  void stop();

  // Runs `job` on the loop's thread before the next tick and waits for its status; kNotActive
  // when the loop is not running or stops first, kDeviceError when it does not answer
  // within `patience` (a device that does not return): the job may still run later, so it
  // must not refer to what the caller's frame holds unless the patience is ample.
  rig::Status run_on_loop(std::function<rig::Status(rig::Rig&)> job,
                          std::chrono::milliseconds patience = std::chrono::seconds(5));

  rig::Status command_joint(const std::string& group, const std::string& joint, double position) override;
  rig::Status emergency_stop(const std::string& reason) override;
  rig::Status resume() override;
  rig::Status play(bool playing) override;
  rig::Status seek(std::uint64_t tick) override;

  // Ticks stepped since start, and the status of the last one.
  std::uint64_t ticks() const { return ticks_.load(); }

 private:
  struct Job {
    std::function<rig::Status(rig::Rig&)> run;
    std::promise<rig::Status> done;
  };
  void run(const RigFactory& open, LiveFeed& feed);
  void loop();
  void run_jobs();
  void tick_once();
  void observe_and_publish(const rig::Status& stepped);
  rig::Status seek_on_loop(std::uint64_t tick);

  std::unique_ptr<rig::Rig> rig_;  // the loop's thread only
  DriverOptions options_;
  bool recording_;
  std::uint64_t last_tick_;      // a recording's
  std::optional<FeedPublisher> publisher_;
  vision::LedTracker tracker_;
  bool playing_ = true;          // loop thread only
  rig::Observation observation_;
  std::string last_error_;       // what the last tick threw, "" when none

  std::mutex jobs_mutex_;
  std::condition_variable wake_;  // a job queued, or stop
  std::deque<Job> jobs_;
  bool accepting_ = false;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> ticks_{0};
  std::thread thread_;
};

}  // namespace eyehand::serve

#include "tools/serve/rig_driver.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <stdexcept>

namespace eyehand::serve {

namespace {

using rig::Status;
using rig::StatusCode;

}  // namespace

RigDriver::RigDriver(RigFactory open, LiveFeed& feed, DriverOptions options)
    : options_(std::move(options)),
      recording_(options_.recording_last_tick.has_value()),
      last_tick_(options_.recording_last_tick.value_or(0)),
      tracker_(options_.detector),
      playing_(!recording_ || options_.play_on_start) {
  // The thread opens the rig and says so (or what it threw) before it starts ticking.
  std::exception_ptr failed;
  bool opened = false;
  std::mutex opening;
  std::condition_variable said;
  thread_ = std::thread([this, open = std::move(open), &feed, &failed, &opened, &opening, &said] {
    std::exception_ptr error;
    try {
      run(open, feed);
    } catch (...) {
      rig_.reset();  // on this thread, as everything of the rig
      error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(opening);
      failed = error;
      opened = true;
      said.notify_one();  // under the lock: the waiting constructor may return at once
    }
    if (error) return;
    loop();
    if (rig_->lifecycle_state() == rig::LifecycleState::kActive) rig_->deactivate();
    rig_.reset();
  });
  std::unique_lock<std::mutex> lock(opening);
  said.wait(lock, [&] { return opened; });
  if (failed) {
    lock.unlock();
    thread_.join();
    std::rethrow_exception(failed);
  }
}

void RigDriver::run(const RigFactory& open, LiveFeed& feed) {
  rig_ = open();
  if (!rig_) throw std::invalid_argument("viewer: no rig to drive");
  if (rig_->lifecycle_state() != rig::LifecycleState::kActive) rig_->activate();
  publisher_.emplace(*rig_, feed, recording_ ? ViewerMode::kPlayback : ViewerMode::kLive);
  publisher_->scene().last_tick = last_tick_;
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    accepting_ = true;
  }
  observe_and_publish(Status::ok());  // the page's first state, before any tick
}

RigDriver::~RigDriver() { stop(); }

void RigDriver::stop() {
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    accepting_ = false;
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::deque<Job> left;
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    left.swap(jobs_);
  }
  for (Job& job : left) job.done.set_value({StatusCode::kNotActive, "the viewer is stopping"});
}

Status RigDriver::run_on_loop(std::function<Status(rig::Rig&)> job, std::chrono::milliseconds patience) {
  std::future<Status> answer;
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    if (!accepting_) return {StatusCode::kNotActive, "the viewer's rig loop is not running"};
    jobs_.push_back(Job{std::move(job), {}});
    answer = jobs_.back().done.get_future();
  }
  wake_.notify_all();
  if (answer.wait_for(patience) != std::future_status::ready) {
    return {StatusCode::kDeviceError, "the rig's loop did not answer within " + std::to_string(patience.count()) +
                                          " ms (a device that does not return?)"};
  }
  return answer.get();
}

void RigDriver::run_jobs() {
  std::deque<Job> jobs;
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    jobs.swap(jobs_);
  }
  for (Job& job : jobs) {
    Status s;
    try {
      s = job.run(*rig_);
    } catch (const std::exception& e) {
      s = {StatusCode::kDeviceError, e.what()};
    } catch (...) {
      s = {StatusCode::kDeviceError, "the request threw something that is not an exception"};
    }
    job.done.set_value(s);
  }
}

void RigDriver::loop() {
  using clock = std::chrono::steady_clock;
  const auto tick = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(rig_->tick_seconds()));
  auto next = clock::now();
  while (!stop_) {
    run_jobs();
    if (stop_) break;
    if (playing_) {
      last_error_.clear();
      try {
        tick_once();
      } catch (const std::exception& e) {
        // What a rig throws in its loop is a bug or a device gone wrong; the page says it,
        // and the viewer stays up to say it.
        last_error_ = e.what();
      }
    }
    next += tick;
    const auto now = clock::now();
    if (!options_.real_time || next < now - tick) next = now;  // behind by a tick: catch up, do not race
    std::unique_lock<std::mutex> lock(jobs_mutex_);
    // A job (a stop button, a slider) wakes the loop at once; it runs before the next tick.
    wake_.wait_until(lock, next, [&] { return stop_.load() || !jobs_.empty(); });
  }
}

void RigDriver::tick_once() {
  const Status stepped = rig_->step();
  ++ticks_;
  if (stepped.code() == StatusCode::kEndOfStream) playing_ = false;
  observe_and_publish(stepped);
}

void RigDriver::observe_and_publish(const Status& stepped) {
  const Status observed = rig_->observe(observation_);
  StateExtras extras;
  extras.status = !last_error_.empty() ? "error: " + last_error_ : !stepped ? stepped.to_string() : observed.to_string();
  if (observation_.has_frame) {
    const rig::StereoSpec& spec = rig_->stereo().spec();
    extras.left.fixation = extras.right.fixation = {spec.cx, spec.cy};
    for (vision::Led led : {vision::Led::kRed, vision::Led::kBlue}) {
      const vision::StereoLedObservation seen = tracker_.update(observation_.frame.left, observation_.frame.right, led);
      auto& left = led == vision::Led::kRed ? extras.left.red : extras.left.blue;
      auto& right = led == vision::Led::kRed ? extras.right.red : extras.right.blue;
      if (seen.left.seen) left = seen.left.pixel;
      if (seen.right.seen) right = seen.right.pixel;
    }
  }
  extras.playback = recording_;
  extras.playing = playing_;
  extras.last_tick = last_tick_;
  publisher_->publish(*rig_, observation_, extras, true);
  for (const std::string& name : rig_->camera_names()) {
    rig::CameraFrame frame;
    if (rig_->camera(name).read(frame)) publisher_->publish_image(name, frame.image);
  }
}

Status RigDriver::command_joint(const std::string& group, const std::string& joint, double position) {
  if (recording_) return {StatusCode::kUnsupported, "a recording plays back: it takes no commands"};
  return run_on_loop([group, joint, position](rig::Rig& rig) -> Status {
    if (!rig.has_joint_group(group)) return {StatusCode::kInvalidArgument, "the rig has no joint group '" + group + "'"};
    rig::JointGroup& g = rig.joint_group(group);
    const auto names = g.spec().names();
    const auto at = std::find(names.begin(), names.end(), joint);
    if (at == names.end()) {
      return {StatusCode::kInvalidArgument, "joint group '" + group + "' has no joint '" + joint + "'"};
    }
    std::vector<double> targets = g.goal();
    if (targets.size() != names.size()) targets = g.last_command();
    targets[static_cast<std::size_t>(at - names.begin())] = position;
    return g.write(rig::JointCommand::position(targets));
  });
}

Status RigDriver::emergency_stop(const std::string& reason) {
  return run_on_loop([reason](rig::Rig& rig) { return rig.emergency_stop(reason); });
}

Status RigDriver::resume() {
  return run_on_loop([this](rig::Rig& rig) -> Status {
    if (!rig.emergency_stopped()) return Status::ok();
    if (rig.recording()) {
      return {StatusCode::kUnsupported, "the rig records: a stop ends its recording's run (start the viewer again)"};
    }
    rig.deactivate();
    rig.activate();  // every joint holds its measured position
    tracker_.reset();
    return Status::ok();
  });
}

Status RigDriver::play(bool playing) {
  if (!recording_) return {StatusCode::kUnsupported, "only a recording plays back"};
  return run_on_loop([this, playing](rig::Rig& rig) -> Status {
    // Play at the end starts again from the beginning.
    if (playing && rig.tick() >= last_tick_) {
      if (Status s = seek_on_loop(0); !s) return s;
    }
    playing_ = playing;
    return Status::ok();
  });
}

Status RigDriver::seek(std::uint64_t tick) {
  if (!recording_) return {StatusCode::kUnsupported, "only a recording has a timeline"};
  return run_on_loop([this, tick](rig::Rig&) { return seek_on_loop(tick); });
}

Status RigDriver::seek_on_loop(std::uint64_t tick) {
  if (tick > last_tick_) {
    return {StatusCode::kInvalidArgument,
            "tick " + std::to_string(tick) + " is past the recording's last, " + std::to_string(last_tick_)};
  }
  if (tick < rig_->tick()) {
    rig_->deactivate();
    rig_->activate();  // the replay starts again at tick 0
    tracker_.reset();
  }
  Status stepped;
  while (rig_->tick() < tick) {
    stepped = rig_->step();
    if (!stepped) break;
  }
  observe_and_publish(stepped);
  return stepped;
}

}  // namespace eyehand::serve

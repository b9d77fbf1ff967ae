// A conversation with one PTU over a serial port, on a thread of its own: at 9600
// baud commanding and querying both axes takes ~42 bytes (~44 ms), longer than a
// 40 ms tick, so the control loop must not wait on the wire. The thread sends the
// newest goal, queries both positions ("PP TP " in one write), stamps them at the
// midpoint of the round trip on the host's steady clock, and recovers from what the
// unit can do: reopens a port that went away, redoes the set-up after a power-up
// banner, drops what is left after a corrupted or late reply.
#pragma once

#include "rig/backends/ptu/ptu_protocol.h"
#include "rig/serial/serial_port.h"
#include "rig/status.h"

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace eyehand::rig::ptu {

struct SessionOptions {
  std::string port;
  unsigned baud = 9600;
  double timeout_s = 0.25;      // per reply
  long speed[2] = {0, 0};       // counts/s to set (PS, TS); 0 keeps the unit's
  long acceleration[2] = {0, 0};  // counts/s^2 (PA, TA); 0 keeps the unit's
};

// What the unit said about itself during set-up.
struct UnitInfo {
  std::string version;
  double resolution_arcsec[2] = {0, 0};  // pan, tilt
  long min_counts[2] = {0, 0}, max_counts[2] = {0, 0};
  long max_speed[2] = {0, 0};  // counts/s
};

struct Sample {
  double counts[2] = {0, 0};
  std::int64_t stamp_ns = 0;  // host steady clock, midpoint of the query's round trip
  std::uint64_t sequence = 0;
  std::int64_t sent_ns = 0;   // when the query went out
};

class Session {
 public:
  // Opens the port and runs the set-up (ft ed ci i, speeds, then pr tr pn px tn tx pu
  // tu). Throws std::runtime_error naming the port and what failed.
  explicit Session(SessionOptions options);
  ~Session();  // stops the thread, closes the port
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const UnitInfo& info() const { return info_; }
  const SessionOptions& options() const { return options_; }

  void start();  // the I/O thread
  void set_goal(long pan_counts, long tilt_counts);
  // Halts both axes (H) before anything else is sent, forgets the goal and ignores new
  // ones until resume(); waits until the unit acknowledged it or `timeout_s` passed.
  // Thread-safe.
  Status halt(double timeout_s);
  // Takes goals again (a new activation).
  void resume();
  // The newest sample; kDeviceError (once per event, or while it lasts) for faults.
  Status latest(Sample& out);
  // Waits until an exchange that began at or after `since_ns` has ended, or the
  // deadline; true when it brought a sample.
  bool wait_for_sample(std::int64_t since_ns, double timeout_s);

 private:
  // Sends `text` and reads `replies` replies that are not alerts; false with `error` set.
  bool converse(const std::string& text, int replies, std::vector<Reply>& out, std::string& error);
  void setup(bool first);
  void run();
  void fault(const std::string& message, bool lasting);

  SessionOptions options_;
  UnitInfo info_;
  std::unique_ptr<serial::SerialPort> port_;
  ReplyReader reader_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<std::array<long, 2>> goal_;
  std::optional<std::array<long, 2>> sent_goal_;
  Sample sample_;
  std::int64_t finished_attempt_ns_ = 0;  // start time of the last exchange that ended, well or not
  std::string event_;    // a one-shot fault to report at the next read
  std::string lasting_;  // a fault that lasts until the next good sample
  bool banner_seen_ = false;
  bool halt_requested_ = false;  // under mutex_
  bool halted_ = false;           // under mutex_: goals are ignored
  std::uint64_t halts_sent_ = 0;  // under mutex_
  std::string halt_error_;        // under mutex_: why the last H failed
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace eyehand::rig::ptu

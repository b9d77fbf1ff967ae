// A device emulated behind a pseudo-terminal: a thread serves the real protocol
// (through a DeviceModel), delays every reply by its wire time at the configured
// baud rate, and injects faults on request.
//
// The device's path is a symbolic link in a private folder that points at the
// current pseudo-terminal, as /dev/serial/by-id/... points at /dev/ttyUSBn: after
// disconnect() and reconnect() a backend finds the device again by the same path.
#pragma once

#include "rig/emulators/device_model.h"
#include "rig/emulators/pseudo_terminal.h"

#include <atomic>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

namespace eyehand::rig::emulators {

struct EmulatorFaults {
  double drop_probability = 0.0;    // each reply byte is lost with this probability
  double garble_probability = 0.0;  // each reply byte is replaced by a wrong one
  double late_reply_s = 0.0;        // extra delay before every reply, s
  bool no_reply = false;            // commands are read and ignored
  double alert_period_s = 0.0;      // > 0: an unsolicited alert this often, s

  // Throws std::invalid_argument naming the field (probabilities in [0, 1], times >= 0).
  void validate() const;
};

struct EmulatorOptions {
  // bit/s: the device's own rate (a host at another rate reaches nothing); a byte takes
  // 10 bits on the wire (8N1)
  unsigned baud = 9600;
  std::uint64_t seed = 1;  // drives every fault draw
  EmulatorFaults faults;
};

class SerialEmulator {
 public:
  // Opens a pseudo-terminal, links it and starts serving. Throws std::runtime_error.
  SerialEmulator(std::unique_ptr<DeviceModel> model, EmulatorOptions options);
  // Stops the thread, closes the pseudo-terminal and removes the link folder.
  ~SerialEmulator();
  SerialEmulator(const SerialEmulator&) = delete;
  SerialEmulator& operator=(const SerialEmulator&) = delete;

  // The path a backend opens (a symlink to the current /dev/pts/N).
  const std::filesystem::path& device_path() const { return link_; }
  std::string pty_path() const;

  void set_faults(const EmulatorFaults& faults);
  EmulatorFaults faults() const;
  // Power-cycles the unit: its settings reset and its banner goes out mid-run.
  void power_cycle();
  // Unplugs the cable: the backend's port reads EOF, writes fail.
  void disconnect();
  // Plugs it back: a new pseudo-terminal behind the same path.
  void reconnect();
  bool connected() const;
  // Bytes received / sent so far (for tests and the benchmark).
  std::uint64_t bytes_received() const { return received_; }

  // Runs `f(model)` under the emulator's lock (tests inspect the device's state).
  // Throws std::bad_cast when the model is not an M.
  template <typename M, typename F>
  auto with_model(F&& f) {
    std::lock_guard lock(mutex_);
    return f(dynamic_cast<M&>(*model_));
  }

 private:
  struct Pending {
    double due_s;
    std::string bytes;
  };
  void serve();
  void queue_reply(std::string bytes, double earliest_s, unsigned baud);  // under the lock
  void relink();                                           // under the lock
  double now_s() const;

  std::unique_ptr<DeviceModel> model_;
  EmulatorOptions options_;
  std::filesystem::path dir_, link_;
  mutable std::mutex mutex_;
  std::unique_ptr<PseudoTerminal> pty_;
  std::deque<Pending> outbox_;
  double line_free_s_ = 0.0;  // when the unit's transmitter is idle again
  unsigned line_baud_ = 0;    // the rate the host's side was last set to
  double next_alert_s_ = 0.0;
  std::mt19937_64 rng_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace eyehand::rig::emulators

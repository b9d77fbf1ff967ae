// The digital twin: a simulated rig served through the real protocols, so that the
// hardware path (ptu, dynamixel and opencv backends) runs end to end without hardware.
//
// The rig's head (a joint group named "head" of two joints: pan, tilt) becomes an
// emulated PTU, every other joint group servos of one emulated Dynamixel chain (IDs
// from 1 in group order), its stereo camera a frame stream (frame_stream.h). Paced in
// real time at the rig's tick: each tick the targets the devices received become the
// simulator's commands, the simulator steps, and the physics' joint positions and
// velocities become what the devices report; the rendered pair goes out stamped with
// that instant.
//
// The output folder holds what a user points a rig file at:
//   twin.yaml          the rig file: the source rig with only backend sections and
//                      device paths changed (written last: the twin is ready then)
//   ptu, dynamixel     the devices (symbolic links to their pseudo-terminals)
//   stereo.sock        the camera stream (a Unix-domain socket) and stereo.stamps beside it
//   calibration/       the stereo calibration of the twin's own camera (stereo.yml and
//                      its report), from chessboard views it renders
#pragma once

#include "rig/backends/common/duration_quantiles.h"
#include "rig/emulators/serial_emulator.h"
#include "rig/output_folder.h"
#include "rig/rig.h"
#include "tools/twin/frame_stream.h"

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::twin {

struct TwinOptions {
  std::string rig;                // a simulated rig (what open_rig takes)
  std::filesystem::path out;      // created; the files above go here
  bool force = false;             // empty a non-empty `out` first (else it is refused)
  FrameStreamOptions stream;
  unsigned ptu_baud = 115200;     // the serial lines' wire time follows these
  unsigned dynamixel_baud = 1000000;
  bool calibrate = true;          // false: the calibration file holds the exact camera
};

struct TwinStats {
  std::uint64_t ticks = 0;
  std::uint64_t late_ticks = 0;   // ticks that started more than a tick late
  // command + physics + render + publish, over the whole run (within 1 %: DurationQuantiles)
  double step_ms_median = 0, step_ms_p99 = 0;
  FrameStreamStats stream;
  double calibration_rms_px = 0;  // 0 without calibration
};

class DigitalTwin {
 public:
  // Opens the rig, starts the emulators and the stream, calibrates and writes twin.yaml.
  // Throws std::runtime_error (ConfigError for a bad rig) naming what is wrong: a rig
  // that is not simulated, a head that is not pan and tilt, no stereo camera.
  explicit DigitalTwin(TwinOptions options);
  ~DigitalTwin();
  DigitalTwin(const DigitalTwin&) = delete;
  DigitalTwin& operator=(const DigitalTwin&) = delete;

  // Runs until `stop` is set (or a tick fails: std::runtime_error naming it), calling
  // `every_second` about once a second from a thread of its own, so that neither the
  // statistics nor what the caller does with them take time from a tick.
  void run(const std::atomic<bool>& stop, const std::function<void(const TwinStats&)>& every_second = {});

  const std::filesystem::path& rig_file() const { return rig_file_; }
  // Safe to call from any thread while run() runs.
  TwinStats stats() const;
  // The emulators (tests inject faults through them).
  rig::emulators::SerialEmulator* ptu() { return ptu_.get(); }
  rig::emulators::SerialEmulator* dynamixel() { return dynamixel_.get(); }
  // A camera that stops: from the next tick on the stream is closed (its reader sees the
  // end of the stream) and nothing more is sent. Safe to call while run() runs.
  void unplug_camera() { camera_unplugged_ = true; }

 private:
  struct Served;  // a joint group and the device serving it
  void start_devices();
  void calibrate_camera(const std::filesystem::path& dir);
  void tick();

  TwinOptions options_;
  std::optional<rig::OutputFolder> out_;  // locked for the twin's life
  std::unique_ptr<rig::Rig> rig_;
  std::vector<Served> served_;
  std::unique_ptr<rig::emulators::SerialEmulator> ptu_, dynamixel_;
  std::unique_ptr<FrameStreamServer> stream_;
  std::vector<std::filesystem::path> links_;  // removed on destruction
  std::filesystem::path rig_file_;
  // The tick's counters and step times: written by the tick, read by stats() on any
  // thread; fixed in size however long the twin runs.
  mutable std::mutex stats_mutex_;
  rig::device::DurationQuantiles step_times_;
  TwinStats stats_;
  std::atomic<bool> camera_unplugged_{false};
};

}  // namespace eyehand::twin

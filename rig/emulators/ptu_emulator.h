// An emulated PTU-D46: both axes move at the commanded speed (PS/TS, counts/s) with
// the acceleration PA/TA (counts/s^2) to absolute targets within the limits
// PN..PX / TN..TX; it answers the ASCII protocol of rig/backends/ptu/ptu_protocol.h
// with terse or verbose feedback and echo, as the unit does after power-up.
#pragma once

#include "rig/emulators/device_model.h"
#include "rig/emulators/serial_emulator.h"

#include <array>
#include <memory>

namespace eyehand::rig::emulators {

struct PtuAxisConfig {
  double resolution_arcsec = 185.1428;  // per count (PTU-D46 at half-step)
  long min_counts = -3090, max_counts = 3090;
  long max_speed = 2900;    // counts/s (PU / TU)
  long speed = 1000;        // counts/s at power-up (PS / TS)
  long acceleration = 2000; // counts/s^2 at power-up (PA / TA)
};

struct PtuConfig {
  PtuAxisConfig pan;
  PtuAxisConfig tilt{185.1428, -907, 604, 2900, 1000, 2000};
  std::string version = "Pan-Tilt Controller v3.02 (eyehand PTU-D46 emulator)";
};

class PtuModel : public DeviceModel {
 public:
  explicit PtuModel(PtuConfig config);
  std::string receive(std::string_view bytes, double now_s) override;
  void advance(double now_s) override;
  std::string power_up(double now_s) override;
  std::string alert(double now_s) override;

  // The true axis positions, counts (tests compare the backend's readings with them).
  double pan_counts() const { return axes_[0].position; }
  double tilt_counts() const { return axes_[1].position; }
  bool terse() const { return terse_; }
  bool echo() const { return echo_; }

  // Driven by something else (the digital twin's physics): from the first call on, the
  // axes stop following their own profile. Each was at `counts` (pan, tilt) moving at
  // `counts_per_s` at `at_s` (steady clock, s); until the next call a query answers
  // that motion carried on (at most 0.1 s on), clamped to the limits, as a unit moving
  // between the driver's samples would.
  void drive(const std::array<double, 2>& counts, const std::array<double, 2>& counts_per_s, double at_s);
  // The commanded absolute targets, counts (pan, tilt).
  long pan_target() const { return axes_[0].target; }
  long tilt_target() const { return axes_[1].target; }

 private:
  struct Axis {
    PtuAxisConfig config;
    double position = 0, velocity = 0;
    long target = 0, speed = 0, acceleration = 0;
    double driven_position = 0, driven_velocity = 0;  // the driver's last sample
  };
  std::string execute(const std::string& token);
  std::string answer(const std::string& verbose_words, const std::string& value) const;

  PtuConfig config_;
  Axis axes_[2];
  bool terse_ = false, echo_ = true;
  bool driven_ = false;
  double driven_at_s_ = 0;
  double last_s_ = -1;
  std::string pending_;  // a command not yet ended by a space or CR
  unsigned alert_count_ = 0;
};

// An emulator serving a PtuModel on a pseudo-terminal.
std::unique_ptr<SerialEmulator> make_ptu_emulator(const PtuConfig& config, const EmulatorOptions& options);

}  // namespace eyehand::rig::emulators

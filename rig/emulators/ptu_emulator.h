// An emulated PTU-D46, written from the PTU-D46 User's Manual (v2.14, "Command
// Reference") and sharing no code with the backend's codec (rig/backends/ptu/): its own
// reader of the host's characters and its own reply wording, so that the backend is
// checked against the manual's words rather than against itself.
//
// Both axes move at the commanded speed (PS/TS, positions/s) with the acceleration
// PA/TA (positions/s^2) to absolute targets within PN..PX / TN..TX, at once in immediate
// mode (I, the power-up mode) or at the next A in slaved mode (S); H halts both axes.
// Feedback is verbose (FV) or terse (FT) and characters are echoed (EE) until ED, as after
// power-up. The unit listens at its own host-port rate (9600 from the factory), changed
// by @(<baud>,<delay>,<T|F>) (the manual's host-port command; T keeps it over a power
// cycle); a host at another rate reads nothing. Every command is logged.
#pragma once

#include "rig/emulators/device_model.h"
#include "rig/emulators/serial_emulator.h"

#include <array>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace eyehand::rig::emulators {

struct PtuAxisConfig {
  double resolution_arcsec = 185.1428;  // per position (PTU-D46 at half-step)
  long min_counts = -3090, max_counts = 3090;
  long max_speed = 2900;    // positions/s (PU / TU)
  long speed = 1000;        // positions/s at power-up (PS / TS)
  long acceleration = 2000; // positions/s^2 at power-up (PA / TA)
};

struct PtuConfig {
  PtuAxisConfig pan;
  PtuAxisConfig tilt{185.1428, -907, 604, 2900, 1000, 2000};
  std::string version = "Pan-Tilt Controller v2.14.0, (C)1991-2006 Directed Perception, Inc., All Rights Reserved";
  unsigned baud = 0;  // the unit's host-port rate, bit/s; 0: the emulator's line rate
};

// One command the unit read, as text ("PP1200", "H", "@(115200,0,T)").
struct PtuCommand {
  double at_s = 0;
  std::string text;
};

class PtuModel : public DeviceModel {
 public:
  PtuModel(PtuConfig config, unsigned line_baud);
  std::string receive(std::string_view bytes, double now_s, unsigned line_baud) override;
  void advance(double now_s) override;
  std::string power_up(double now_s) override;
  std::string alert(double now_s) override;

  // The true axis positions, positions (tests compare the backend's readings with them).
  double pan_counts() const { return axes_[0].position; }
  double tilt_counts() const { return axes_[1].position; }
  bool terse() const { return terse_; }
  bool echo() const { return echo_; }
  bool immediate() const { return immediate_; }
  unsigned baud() const { return baud_; }
  // The commands read so far, oldest first (the last kLogLength of them).
  std::vector<PtuCommand> commands() const { return {commands_.begin(), commands_.end()}; }
  static constexpr std::size_t kLogLength = 100000;

  // Driven by something else (the digital twin's physics): from the first call on, the
  // axes stop following their own profile. Each was at `counts` (pan, tilt) moving at
  // `counts_per_s` at `at_s` (steady clock, s); until the next call a query answers
  // that motion carried on (at most 0.1 s on), clamped to the limits, as a unit moving
  // between the driver's samples would.
  void drive(const std::array<double, 2>& counts, const std::array<double, 2>& counts_per_s, double at_s);
  // The commanded absolute targets, positions (pan, tilt).
  long pan_target() const { return axes_[0].target; }
  long tilt_target() const { return axes_[1].target; }
  // Where the unit's own speed and acceleration profile toward the target has got to,
  // positions (pan, tilt): what a driver follows so that PS/TS and PA/TA shape its motion.
  std::array<double, 2> profile_counts() const { return {axes_[0].profile, axes_[1].profile}; }

 private:
  struct Axis {
    PtuAxisConfig config;
    double position = 0, velocity = 0;
    long target = 0, pending = 0, speed = 0, acceleration = 0;
    double profile = 0, profile_velocity = 0;  // the unit's own motion toward target
    double driven_position = 0, driven_velocity = 0;  // the driver's last sample
  };
  std::string execute(const std::string& token, double now_s);
  std::string axis_command(Axis& a, const std::string& axis, char what, bool has_value, long value);
  // "*", "* <value>" (terse) or "* <verbose>" (verbose).
  std::string ok(const std::string& verbose, const std::string& terse) const;
  static void step_profile(Axis& a, double& position, double& velocity, double dt);

  PtuConfig config_;
  Axis axes_[2];
  bool terse_ = false, echo_ = true, immediate_ = true;
  bool driven_ = false;
  unsigned baud_ = 9600, startup_baud_ = 9600, switch_to_ = 0;
  double driven_at_s_ = 0;
  double last_s_ = -1;
  std::string pending_;  // a command not yet ended by a delimiter
  unsigned alert_count_ = 0;
  std::deque<PtuCommand> commands_;
};

// An emulator serving a PtuModel on a pseudo-terminal.
std::unique_ptr<SerialEmulator> make_ptu_emulator(const PtuConfig& config, const EmulatorOptions& options);

}  // namespace eyehand::rig::emulators

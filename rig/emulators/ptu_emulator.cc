#include "rig/emulators/ptu_emulator.h"

#include "rig/backends/ptu/ptu_protocol.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace eyehand::rig::emulators {

PtuModel::PtuModel(PtuConfig config) : config_(std::move(config)) {
  axes_[0].config = config_.pan;
  axes_[1].config = config_.tilt;
  power_up(0.0);
}

std::string PtuModel::power_up(double now_s) {
  for (Axis& a : axes_) {
    // The unit recalibrates on power-up and ends at its home position.
    a.position = 0;
    a.velocity = 0;
    a.target = 0;
    a.speed = a.config.speed;
    a.acceleration = a.config.acceleration;
  }
  terse_ = false;
  echo_ = true;
  pending_.clear();
  last_s_ = now_s;
  return "\r\n" + config_.version + "\r\nInitializing...\r\n";
}

std::string PtuModel::alert(double) {
  // Alternate the axes, as limit hits on both would.
  return (alert_count_++ % 2 == 0) ? "!P" : "!T";
}

void PtuModel::drive(const std::array<double, 2>& counts, const std::array<double, 2>& counts_per_s, double at_s) {
  const bool first = !driven_;
  driven_ = true;
  driven_at_s_ = at_s;
  for (int i = 0; i < 2; ++i) {
    axes_[i].driven_position = counts[i];
    axes_[i].driven_velocity = counts_per_s[i];
    if (first) axes_[i].target = std::lround(counts[i]);  // taken over where it stands, not sent home
  }
  advance(at_s);
}

void PtuModel::advance(double now_s) {
  if (last_s_ < 0) last_s_ = now_s;
  const double dt = std::max(0.0, now_s - last_s_);
  last_s_ = now_s;
  if (driven_) {  // the driver's motion, carried on from its last sample
    const double ahead = std::clamp(now_s - driven_at_s_, 0.0, 0.1);
    for (Axis& a : axes_) {
      a.position = std::clamp(a.driven_position + a.driven_velocity * ahead, static_cast<double>(a.config.min_counts),
                              static_cast<double>(a.config.max_counts));
      a.velocity = a.driven_velocity;
    }
    return;
  }
  for (Axis& a : axes_) {
    // Trapezoidal profile: accelerate up to the speed, brake in time to stop on target.
    const double err = static_cast<double>(a.target) - a.position;
    const double acc = std::max<double>(1.0, static_cast<double>(a.acceleration));
    const double vmax = std::min(static_cast<double>(a.speed), std::sqrt(2.0 * acc * std::abs(err)));
    const double want = std::copysign(vmax, err);
    const double dv = std::clamp(want - a.velocity, -acc * dt, acc * dt);
    a.velocity += dv;
    double step = a.velocity * dt;
    if (std::abs(step) >= std::abs(err) || std::abs(err) < 0.5) {
      a.position = static_cast<double>(a.target);
      a.velocity = 0;
    } else {
      a.position += step;
    }
  }
}

std::string PtuModel::answer(const std::string& words, const std::string& value) const {
  if (value.empty()) return "*\r\n";
  return terse_ ? "* " + value + "\r\n" : "* " + words + value + "\r\n";
}

std::string PtuModel::execute(const std::string& token) {
  const auto cmd = ptu::parse_command(token);
  if (!cmd) return "! Illegal command argument\r\n";
  const std::string& n = cmd->name;
  if (n == "FT") { terse_ = true; return answer("", ""); }
  if (n == "FV") { terse_ = false; return answer("", ""); }
  if (n == "EE") { echo_ = true; return answer("", ""); }
  if (n == "ED") { echo_ = false; return answer("", ""); }
  if (n == "CI" || n == "CV") return answer("", "");
  if (n == "V") return "* " + config_.version + "\r\n";
  if (n == "H") { for (Axis& a : axes_) a.target = static_cast<long>(std::lround(a.position)); return answer("", ""); }
  if (n == "R") {
    for (Axis& a : axes_) a.target = 0;
    return "!T!T!P!P*\r\n";
  }
  if (n.size() != 2 || (n[0] != 'P' && n[0] != 'T')) return "! Illegal command\r\n";
  Axis& a = axes_[n[0] == 'P' ? 0 : 1];
  const std::string axis = n[0] == 'P' ? "Pan" : "Tilt";
  const char what = n[1];
  std::ostringstream v;
  v.precision(10);
  switch (what) {
    case 'P':
      if (!cmd->value) return answer("Current " + axis + " position is ", std::to_string(std::lround(a.position)));
      if (*cmd->value > a.config.max_counts) return "! Maximum allowable " + axis + " position exceeded\r\n";
      if (*cmd->value < a.config.min_counts) return "! Minimum allowable " + axis + " position exceeded\r\n";
      a.target = *cmd->value;
      return answer("", "");
    case 'R':
      if (cmd->value) return "! Illegal command argument\r\n";
      v << a.config.resolution_arcsec;
      return answer(axis + " resolution is ", v.str());
    case 'N': return cmd->value ? "! Illegal command argument\r\n" : answer("Minimum " + axis + " position is ", std::to_string(a.config.min_counts));
    case 'X': return cmd->value ? "! Illegal command argument\r\n" : answer("Maximum " + axis + " position is ", std::to_string(a.config.max_counts));
    case 'U': return cmd->value ? "! Illegal command argument\r\n" : answer("Maximum " + axis + " speed is ", std::to_string(a.config.max_speed));
    case 'S':
      if (!cmd->value) return answer("Target " + axis + " speed is ", std::to_string(a.speed));
      if (*cmd->value <= 0 || *cmd->value > a.config.max_speed) return "! " + axis + " speed out of range\r\n";
      a.speed = *cmd->value;
      return answer("", "");
    case 'A':
      if (!cmd->value) return answer(axis + " acceleration is ", std::to_string(a.acceleration));
      if (*cmd->value <= 0) return "! " + axis + " acceleration out of range\r\n";
      a.acceleration = *cmd->value;
      return answer("", "");
    default: return "! Illegal command\r\n";
  }
}

std::string PtuModel::receive(std::string_view bytes, double now_s) {
  advance(now_s);
  std::string out;
  for (char c : bytes) {
    if (echo_) out.push_back(c);
    if (c == ' ' || c == '\r' || c == '\n') {
      if (!pending_.empty()) out += execute(pending_);
      pending_.clear();
    } else if (pending_.size() < 64) {
      pending_.push_back(c);
    }
  }
  return out;
}

std::unique_ptr<SerialEmulator> make_ptu_emulator(const PtuConfig& config, const EmulatorOptions& options) {
  return std::make_unique<SerialEmulator>(std::make_unique<PtuModel>(config), options);
}

}  // namespace eyehand::rig::emulators

// How a device's motor angle maps to a rig joint, read from the rig file:
//   joint = sign * motor / gear_ratio + offset      (rad, or m for a prismatic joint)
// so that a servo mounted the other way round (sign -1), zeroed elsewhere (offset) or
// behind a gearbox (gear_ratio) still gives the joint of the URDF.
#pragma once

#include "rig/joint_group.h"
#include "rig/params.h"

#include <algorithm>
#include <string>
#include <vector>

namespace eyehand::rig::device {

struct JointMapping {
  double sign = 1.0;
  double offset = 0.0;      // rad
  double gear_ratio = 1.0;  // motor turns per joint turn
  double to_joint(double motor) const { return sign * motor / gear_ratio + offset; }
  double to_motor(double joint) const { return sign * (joint - offset) * gear_ratio; }
};

// Reads sign (+1 or -1), offset, gear_ratio (> 0) from a joint's section; throws
// ConfigError naming the key.
inline JointMapping read_mapping(const Params& p) {
  JointMapping m;
  m.sign = p.get<double>("sign", 1.0);
  if (m.sign != 1.0 && m.sign != -1.0) p.fail("sign", "expected 1 or -1, got " + std::to_string(m.sign));
  m.offset = p.get<double>("offset", 0.0);
  m.gear_ratio = p.get<double>("gear_ratio", 1.0);
  if (!(m.gear_ratio > 0.0)) p.fail("gear_ratio", "expected > 0, got " + std::to_string(m.gear_ratio));
  return m;
}

// The joint limits a device allows, through the mapping (ordered lower <= upper).
inline void device_limits(const JointMapping& m, double motor_lo, double motor_hi, double& lower, double& upper) {
  const double a = m.to_joint(motor_lo), b = m.to_joint(motor_hi);
  lower = std::min(a, b);
  upper = std::max(a, b);
}

// Narrows [lower, upper] to the rig file's lower/upper when given; throws ConfigError
// when the file's range is not inside the device's.
inline void narrow_limits(const Params& p, double& lower, double& upper) {
  const double lo = p.get<double>("lower", lower), hi = p.get<double>("upper", upper);
  if (!(lo <= hi)) p.fail("lower", "lower " + std::to_string(lo) + " > upper " + std::to_string(hi));
  if (lo < lower - 1e-9 || hi > upper + 1e-9) {
    p.fail("lower", "range [" + std::to_string(lo) + ", " + std::to_string(hi) + "] rad is outside what the device allows [" +
                        std::to_string(lower) + ", " + std::to_string(upper) + "]");
  }
  lower = lo;
  upper = hi;
}

}  // namespace eyehand::rig::device

// Angle units. Joint angles are radians everywhere in eyehand; degrees appear only in
// rig files' comments, reports and tests, converted with these.
#pragma once

#include <numbers>

namespace eyehand {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;  // 30 * kRadPerDeg: 30 degrees in radians
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;  // q * kDegPerRad: q in degrees

}  // namespace eyehand

// The rules of `eyehand probe --move JOINT DEG`, a lab's first move of a joint: the value
// must be a move (a finite number of degrees within +-180, not 0), and more than a few
// degrees needs someone to confirm it at a terminal or an explicit flag.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace eyehand::cli {

// Without a confirmation on a terminal or --large-move, a first move is at most this
// (degrees, or millimetres for a prismatic joint).
inline constexpr double kSmallMoveDeg = 5.0;

// Throws std::invalid_argument naming the text: "--move: 1e300 deg is not a move of one
// joint ...", "--move: 'five' is not a number of degrees".
inline double parse_move_degrees(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw std::invalid_argument("--move: '" + text + "' is not a number of degrees");
  if (!std::isfinite(v) || std::abs(v) > 180.0)
    throw std::invalid_argument("--move: " + text + " deg is not a move of one joint (expected a finite number within +-180)");
  if (v == 0.0) throw std::invalid_argument("--move: 0 deg moves nothing");
  return v;
}

// Why a move of `amount` (deg, or mm for a linear joint) may not go ahead unconfirmed;
// "" when it may (a terminal asks the operator itself).
inline std::string first_move_refusal(double amount, const char* unit, bool on_terminal, bool large_move) {
  if (on_terminal || large_move || std::abs(amount) <= kSmallMoveDeg) return "";
  return "--move: " + std::to_string(amount) + " " + unit + " is more than a first move of " + std::to_string(kSmallMoveDeg) +
         ": confirm it on a terminal or give --large-move";
}

}  // namespace eyehand::cli

#include "tools/protocols/draws.h"

#include <stdexcept>

namespace eyehand::protocols {
namespace {

constexpr std::uint64_t kTestTag = std::uint64_t{3} << 62;
constexpr std::uint64_t kValidationTag = std::uint64_t{2} << 62;
constexpr std::uint64_t kTagMask = std::uint64_t{3} << 62;
constexpr std::uint64_t kLowMask = (std::uint64_t{1} << 61) - 1;  // bit 61 stays 0: offsets never carry
constexpr std::uint64_t kValidationStream = 0x76616c6964ULL;      // "valid": apart from every TestDraw

// SplitMix64's finaliser: spreads nearby run seeds over the low bits.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t mix(std::uint64_t run_seed, std::uint64_t stream) { return mix(mix(run_seed) ^ mix(~stream)); }

}  // namespace

const char* draw_role_name(DrawRole role) {
  switch (role) {
    case DrawRole::training: return "training";
    case DrawRole::validation: return "validation";
    case DrawRole::test: return "test";
  }
  return "?";
}

std::uint64_t test_seed(std::uint64_t run_seed, TestDraw which) {
  const std::uint64_t s = kTestTag | (mix(run_seed, static_cast<std::uint64_t>(which)) & kLowMask);
  if (draw_role(s) != DrawRole::test) throw std::logic_error("test_seed: the role bits were lost");
  return s;
}

std::uint64_t validation_seed(std::uint64_t run_seed, std::uint64_t k) {
  const std::uint64_t s = kValidationTag | (mix(run_seed, k ^ kValidationStream) & kLowMask);
  if (draw_role(s) != DrawRole::validation) throw std::logic_error("validation_seed: the role bits were lost");
  return s;
}

DrawRole draw_role(std::uint64_t seed) {
  switch (seed & kTagMask) {
    case kTestTag: return DrawRole::test;
    case kValidationTag: return DrawRole::validation;
    default: return DrawRole::training;
  }
}

void require_selection_draw(std::uint64_t seed, const std::string& what) {
  const DrawRole role = draw_role(seed);
  if (role == DrawRole::validation) return;
  throw std::invalid_argument(what + ": seed " + std::to_string(seed) + " is a " + draw_role_name(role) +
                              " draw; a selection is scored on validation draws only (validation_seed)" +
                              (role == DrawRole::test ? ", never on the draws a result is reported on" : ""));
}

void require_run_seed(std::uint64_t seed, const std::string& what) {
  const DrawRole role = draw_role(seed);
  if (role == DrawRole::training) return;
  throw std::invalid_argument(what + ": " + std::to_string(seed) + " lies in the " + draw_role_name(role) +
                              " seed space (2^62 and above); a run seed must be below 2^62");
}

}  // namespace eyehand::protocols

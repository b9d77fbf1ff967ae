// libFuzzer target: the emulators' command parsers (rig/emulators/), what `eyehand emulate`
// and the digital twin answer on a serial line: the PTU's ASCII commands (PtuModel) and
// Dynamixel Protocol 2.0 instruction packets (DynamixelModel), fed in pieces with the clock
// moving on between them, as bytes arrive on a line.
//
// Input: the first byte picks the device (even: PTU, odd: Dynamixel chain of IDs 1-3), the
// second how many bytes each piece holds (1..64), the rest is the byte stream.
//
// Contract checked: no crash, sanitizer report or exception; every axis and servo position
// stays finite whatever was commanded; a reply is never
// longer than a bounded multiple of the bytes that asked for it (no command makes the
// emulator talk without end).
#include "rig/emulators/dynamixel_emulator.h"
#include "rig/emulators/ptu_emulator.h"
#include "tests/fuzz/finding.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <string_view>
#include <vector>

using eyehand::fuzz::finding;
using namespace eyehand::rig::emulators;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const bool ptu = data[0] % 2 == 0;
  const std::size_t piece = 1 + data[1] % 64;
  const std::string_view stream(reinterpret_cast<const char*>(data + 2), size - 2);
  try {
    PtuConfig ptu_config;
    std::vector<DynamixelServoConfig> servos(3);
    for (std::uint8_t id = 0; id < 3; ++id) servos[id].id = static_cast<std::uint8_t>(id + 1);
    std::unique_ptr<DeviceModel> device;
    // The line at the rate both devices are set to: a mismatched rate only garbles bytes,
    // which the stream does already.
    constexpr unsigned kLineBaud = 115200;
    if (ptu) device = std::make_unique<PtuModel>(ptu_config, kLineBaud);
    else device = std::make_unique<DynamixelModel>(servos, kLineBaud);
    double now = 0;
    std::size_t replied = device->power_up(now).size();
    for (std::size_t at = 0; at < stream.size(); at += piece) {
      now += 0.01;
      device->advance(now);
      replied += device->receive(stream.substr(at, piece), now, kLineBaud).size();
    }
    device->advance(now + 5.0);
    if (replied > 4096 + 256 * stream.size()) finding("a reply far longer than the commands that asked for it");
    if (ptu) {
      const auto& m = static_cast<const PtuModel&>(*device);
      if (!std::isfinite(m.pan_counts()) || !std::isfinite(m.tilt_counts())) finding("a PTU axis that is not finite");
    } else {
      const auto& m = static_cast<const DynamixelModel&>(*device);
      for (const auto& s : servos) {
        if (!std::isfinite(m.position_counts(s.id))) finding("a servo position that is not finite");
      }
    }
  } catch (const std::exception& e) {
    finding("exception:", e.what());
  }
  return 0;
}

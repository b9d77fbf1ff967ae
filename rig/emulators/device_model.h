// What an emulated serial device does with the bytes it receives; the transport
// (pseudo-terminal, wire time, faults) is SerialEmulator's.
#pragma once

#include <string>
#include <string_view>

namespace eyehand::rig::emulators {

class DeviceModel {
 public:
  virtual ~DeviceModel() = default;
  // Bytes from the host at time `now_s` (s, steady clock) sent at `line_baud` bit/s (the
  // rate the host's port is set to); returns the reply bytes. A device listening at
  // another rate reads line noise, as on a real wire, and answers nothing.
  virtual std::string receive(std::string_view bytes, double now_s, unsigned line_baud) = 0;
  // How long the device waited before it began the reply receive() last returned, s
  // (a Dynamixel servo's Return Delay Time, summed over the servos that answered).
  virtual double reply_delay_s() const { return 0.0; }
  // Moves the simulated axes to `now_s`.
  virtual void advance(double now_s) = 0;
  // A power cycle: settings back to their power-up values; returns what the unit
  // prints on power-up (a banner, or nothing).
  virtual std::string power_up(double now_s) = 0;
  // An unsolicited alert: the bytes the unit sends unasked ("" when it has none;
  // a model may instead flag the fault in its next replies).
  virtual std::string alert(double now_s) = 0;
};

}  // namespace eyehand::rig::emulators

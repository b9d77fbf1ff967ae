// eyehand scan: what answers on a serial port, at which rate. Dynamixel servos answer a
// broadcast PING at their baud rate (every ID at once); a PTU answers its version query
// (V) at its host-port rate. A device at a rate not tried, or set to another rate than
// the host, stays silent, as on a real wire.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eyehand::rig::bringup {

struct ScanOptions {
  std::string port;
  // The X series' rates this host can set (4.5 Mbps is not a standard termios rate).
  std::vector<unsigned> dynamixel_bauds{57600, 1000000, 9600, 115200, 2000000, 3000000, 4000000};
  // The PTU-D46's host-port rates (manual 4.7.1), the factory's 9600 first.
  std::vector<unsigned> ptu_bauds{9600, 19200, 38400, 57600, 115200};
  double quiet_s = 0.1;  // a rate is done when nothing more came for this long
};

struct FoundServo {
  unsigned baud = 0;
  std::uint8_t id = 0;
  std::uint16_t model_number = 0;
  std::uint8_t firmware = 0;
};

struct FoundPtu {
  unsigned baud = 0;
  std::string version;
};

struct ScanResult {
  std::vector<FoundServo> servos;  // by rate tried, then ID
  std::vector<FoundPtu> ptus;
};

// Throws std::runtime_error naming the port when it cannot be opened at all.
ScanResult scan_port(const ScanOptions& options);

// "XM430-W350" for the model numbers of the common X series; "model N" otherwise.
std::string dynamixel_model_name(std::uint16_t model_number);

}  // namespace eyehand::rig::bringup

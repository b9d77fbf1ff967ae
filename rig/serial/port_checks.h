// What a lab gets wrong on day one with a serial port, found before the first move: a
// port this user may not open (the dialout group), a USB adapter whose latency timer holds
// every short reply for 16 ms, a path that is not a device. Each finding names the fix.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::rig::serial {

struct PortFinding {
  enum class Level { kInfo, kWarning };
  Level level = Level::kInfo;
  std::string message;  // names the port, what is wrong and the fix
};

struct PortReport {
  std::string path;                        // as given
  std::filesystem::path device;            // the device it resolves to (/dev/ttyUSB0)
  std::optional<int> latency_timer_ms;     // an FTDI adapter's, read from sysfs
  std::vector<PortFinding> findings;
  bool has_warnings() const;
};

// Checks `path`: that it exists and is a character device, its owner, group and mode
// against this process's permissions (the fix: the group, usually dialout), and for a
// USB serial adapter its latency_timer under `sysfs_root`
// (<root>/bus/usb-serial/devices/<name>/latency_timer; more than 1 ms is a warning with
// the udev rule that sets it). `sysfs_root` is /sys on a real machine; tests point it at
// a folder of their own.
PortReport check_port(const std::string& path, const std::filesystem::path& sysfs_root = "/sys");

}  // namespace eyehand::rig::serial

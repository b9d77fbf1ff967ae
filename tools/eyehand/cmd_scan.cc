// eyehand scan --port P: what answers on a serial port and at which rate: Dynamixel servos
// (broadcast PING at each of the X series' rates) and a PTU (its version query at each of
// its host-port rates). Sends nothing that moves or changes a device.
#include "tools/eyehand/command.h"

#include "rig/bringup/scan.h"
#include "rig/serial/port_checks.h"

#include <cstdio>
#include <iostream>

namespace eyehand::cli {
namespace {

struct ScanArgs {
  std::string port;
  double quiet_s = 0.1;
  std::string sysfs_root = "/sys";
};

int run_scan(const ScanArgs& a) {
  const rig::serial::PortReport port = rig::serial::check_port(a.port, a.sysfs_root);
  for (const auto& f : port.findings) std::cout << (f.level == rig::serial::PortFinding::Level::kWarning ? "warning: " : "") << f.message << "\n";
  rig::bringup::ScanOptions o;
  o.port = a.port;
  o.quiet_s = a.quiet_s;
  const rig::bringup::ScanResult r = rig::bringup::scan_port(o);
  for (const auto& s : r.servos) {
    std::printf("dynamixel servo ID %u at %u baud: %s, firmware %u\n", s.id, s.baud, rig::bringup::dynamixel_model_name(s.model_number).c_str(),
                s.firmware);
  }
  for (const auto& p : r.ptus) std::printf("PTU at %u baud: %s\n", p.baud, p.version.c_str());
  if (r.servos.empty() && r.ptus.empty()) {
    std::cout << "nothing answered on '" << a.port << "' at any rate tried: check the device's power and cable, and for a Dynamixel "
                 "bus the adapter (a U2D2 needs its TTL or RS-485 side to match the servos)\n";
    return 1;
  }
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "scan", "Find what answers on a serial port: Dynamixel IDs and baud rates, a PTU and its rate; moves nothing",
    [](CLI::App& app) -> std::function<int()> {
      auto a = std::make_shared<ScanArgs>();
      app.add_option("--port", a->port, "the serial port (e.g. /dev/serial/by-id/usb-FTDI_...)")->required();
      app.add_option("--quiet", a->quiet_s, "a rate is done after this long without an answer, s")->capture_default_str()->check(CLI::Range(0.01, 5.0));
      app.add_option("--sysfs-root", a->sysfs_root, "where sysfs is (for the latency timer check)")->group("");
      return [a] { return run_scan(*a); };
    });

}  // namespace eyehand::cli

// eyehand probe --rig FILE: opens every device of a rig and prints what it found
// (joints and limits, model, firmware, resolution, baud) and what is set up wrong, each
// with its fix: the port's permissions, a USB adapter's latency timer, the servos' return
// delay time and status return level, a tick the wire cannot keep. Opening writes nothing
// that moves or releases a device. `--move JOINT DEG` moves one joint a few degrees and
// back; `--reboot ID` reboots a Dynamixel servo (clearing a latched alert).
#include "tools/eyehand/command.h"

#include "rig/backends/common/operator_prompt.h"
#include "rig/backends/dynamixel/dynamixel_bus.h"
#include "rig/load.h"
#include "rig/serial/port_checks.h"
#include "tools/eyehand/first_move.h"
#include "tools/eyehand/stop_on_signal.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

namespace eyehand::cli {
namespace {

using namespace eyehand::rig;

struct ProbeArgs {
  std::string rig;
  std::vector<std::string> move;  // JOINT DEG
  bool large_move = false;
  std::optional<int> reboot;
  std::string sysfs_root = "/sys";
};

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// The ports of the rig's device backends (a `port:` in their section).
std::map<std::string, std::string> device_ports(const RigConfig& config) {
  std::map<std::string, std::string> out;
  for (const auto& [name, section] : config.backends)
    if (section.has("port")) out[name] = section.node()["port"].as<std::string>();
  return out;
}

void print_port_checks(const std::map<std::string, rig::serial::PortReport>& reports, int& warnings) {
  for (const auto& [backend, report] : reports) {
    for (const auto& f : report.findings) {
      const bool warning = f.level == rig::serial::PortFinding::Level::kWarning;
      warnings += warning;
      std::cout << (warning ? "warning: " : "") << backend << ": " << f.message << "\n";
    }
  }
}

// The backends' own findings (servo settings, a tick the wire cannot keep), and the tick
// again with the adapter's latency timer, which only the port knows.
void print_device_checks(const nlohmann::json& devices, const std::map<std::string, rig::serial::PortReport>& reports, int& warnings) {
  for (const auto& [backend, info] : devices.items()) {
    if (info.contains("warnings")) {
      for (const auto& w : info["warnings"]) {
        ++warnings;
        std::cout << "warning: " << backend << ": " << w.get<std::string>() << "\n";
      }
    }
    const auto r = reports.find(backend);
    const double latency = r != reports.end() && r->second.latency_timer_ms ? *r->second.latency_timer_ms * 1e-3 : 0.0;
    for (const char* key : {"tick_bus_ms", "tick_wire_ms"}) {
      if (!info.contains(key) || !info.contains("tick_ms")) continue;
      const double tick = info[key].get<double>() + 2 * latency * 1e3;
      std::printf("%s: one tick of traffic takes ~%.1f ms%s (tick %.0f ms)\n", backend.c_str(), tick,
                  latency > 0 ? " with the adapter's latency timer" : "", info["tick_ms"].get<double>());
      if (latency > 0 && tick > info["tick_ms"].get<double>()) {
        ++warnings;
        std::cout << "warning: " << backend << ": with the adapter's latency timer of " << latency * 1e3
                  << " ms the traffic of a tick does not fit in the tick; set the latency timer to 1 ms (see the port's warning)\n";
      }
    }
  }
}

void print_rig(Rig& rig, const std::string& rig_arg) {
  std::cout << "rig '" << rig.config().name << "' (" << rig_arg << ")\n";
  for (const auto& name : rig.joint_group_names()) {
    JointGroup& g = rig.joint_group(name);
    const auto* c = rig.config().find(name);
    std::cout << "joint group " << name << " (backend " << (c ? c->backend : "?") << ")\n";
    JointGroupState s;
    const Status st = g.read(s);
    for (std::size_t i = 0; i < g.spec().size(); ++i) {
      const JointSpec& j = g.spec().joints[i];
      // Degrees for revolute joints, millimetres for prismatic ones: the units of the edges.
      const bool linear = j.kind == JointKind::kPrismatic;
      auto edge = [&](double v) { return linear ? v * 1000.0 : deg(v); };
      const char* unit = linear ? "mm" : "deg";
      std::printf("  %-28s limits [%8.2f, %8.2f] %s  max velocity %7.2f %s/s  now %s\n", j.name.c_str(), edge(j.lower), edge(j.upper), unit,
                  edge(j.max_velocity), unit, st ? (std::to_string(edge(s.position[i])) + " " + unit).c_str() : "?");
    }
    if (!st) std::cout << "  state: " << st << "\n";
  }
  if (rig.has_stereo()) {
    const StereoSpec& sp = rig.stereo().spec();
    std::cout << "stereo " << rig.stereo().name() << ": " << sp.width << "x" << sp.height << ", fx " << sp.fx << " px, baseline " << sp.baseline_m
              << " m\n";
  }
}

int reboot_servo(const RigConfig& config, int id) {
  const auto it = config.backends.find("dynamixel");
  if (it == config.backends.end() || !it->second.has("port"))
    throw std::invalid_argument("--reboot: the rig has no dynamixel backend with a port");
  if (id < 0 || id > 252) throw std::invalid_argument("--reboot: " + std::to_string(id) + " is not a servo ID (0..252)");
  dynamixel::BusOptions o;
  o.port = it->second.node()["port"].as<std::string>();
  o.baud = static_cast<unsigned>(it->second.get<int>("baud", 1000000));
  o.timeout_s = 0.5;  // a reboot takes the servo a moment
  dynamixel::Bus bus(o);
  if (Status s = bus.open(); !s) throw std::runtime_error("--reboot: " + s.message());
  if (Status s = bus.reboot(static_cast<std::uint8_t>(id)); !s) throw std::runtime_error("--reboot: " + s.message());
  std::cout << "servo ID " << id << " rebooted: its hardware error is cleared and its torque is off until the rig is activated\n";
  return 0;
}

// One joint by `degrees` (a prismatic one by as many millimetres) and back.
int move_one_joint(StoppableRig& rig, const std::string& joint, double degrees, bool large_move) {
  std::string group;
  std::size_t index = 0;
  for (const auto& name : rig->joint_group_names()) {
    const auto names = rig->joint_group(name).spec().names();
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == joint) group = name, index = i;
  }
  if (group.empty()) {
    std::string all;
    for (const auto& name : rig->joint_group_names())
      for (const auto& n : rig->joint_group(name).spec().names()) all += (all.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--move: the rig has no joint '" + joint + "' (joints: " + all + ")");
  }
  JointGroup& g = rig->joint_group(group);
  const JointSpec& spec = g.spec().joints[index];
  const bool linear = spec.kind == JointKind::kPrismatic;
  const double step = linear ? degrees * 1e-3 : degrees * std::numbers::pi / 180.0;
  const char* unit = linear ? "mm" : "deg";
  JointGroupState now;
  if (Status s = g.read(now); !s) throw std::runtime_error("--move: cannot read '" + joint + "': " + s.to_string());
  const double from = now.position[index], to = from + step;
  if (to < spec.lower || to > spec.upper) {
    throw std::invalid_argument("--move: '" + joint + "' from " + std::to_string(linear ? from * 1e3 : deg(from)) + " by " +
                                std::to_string(degrees) + " " + unit + " leaves its limits");
  }
  const std::string what = "move '" + joint + "' by " + std::to_string(degrees) + " " + unit + " and back";
  if (const std::string refused = first_move_refusal(degrees, unit, device::operator_terminal(), large_move); !refused.empty())
    throw std::invalid_argument(refused);
  if (device::operator_terminal() &&
      !device::operator_confirms("probe: " + what + "? Keep a hand on the stop (Ctrl-C stops, twice lets go)")) {
    std::cout << "not moved\n";
    return 1;
  }
  rig->activate();
  // Long enough for the slowest of the rig's step limit and the device's speed to get
  // there, and a moment to settle.
  double speed = spec.max_velocity > 0 ? spec.max_velocity : 1e9;
  if (g.step_velocity_limit().size() > index) speed = std::min(speed, g.step_velocity_limit()[index]);
  const double each_s = std::min(10.0, std::abs(step) / speed + 0.3);
  const int ticks = static_cast<int>(std::ceil(each_s / rig->tick_seconds()));
  int failures = 0;
  for (double target : {to, from}) {
    std::vector<double> q = g.last_command();
    q[index] = target;
    if (Status w = g.write(JointCommand::position(q)); !w) throw std::runtime_error("--move: " + w.to_string());
    for (int t = 0; t < ticks; ++t) {
      const Status s = rig->step();
      if (s.code() == StatusCode::kEmergencyStop) throw std::runtime_error("--move: " + s.message());
      if (!s) {
        std::cout << "  step: " << s << "\n";
        ++failures;
      }
    }
    JointGroupState s;
    const Status r = g.read(s);
    const double d = s.position.size() > index ? s.position[index] - from : 0.0;
    std::printf("  %s %s: %.2f %s from the start%s\n", joint.c_str(), target == to ? "moved" : "back", linear ? d * 1e3 : deg(d), unit,
                r ? "" : ("  (" + r.to_string() + ")").c_str());
  }
  rig->deactivate();
  return failures == 0 ? 0 : 1;
}

int run_probe(const ProbeArgs& a) {
  // The move is checked before any device is opened.
  const double move_degrees = a.move.empty() ? 0.0 : parse_move_degrees(a.move[1]);
  RigConfig config = rig_config_for(a.rig);
  apply_release_flag(config);
  int warnings = 0;
  std::map<std::string, rig::serial::PortReport> reports;
  for (const auto& [backend, port] : device_ports(config)) reports[backend] = rig::serial::check_port(port, a.sysfs_root);
  print_port_checks(reports, warnings);
  if (a.reboot) reboot_servo(config, *a.reboot);
  auto opened = std::make_unique<Rig>(std::move(config));
  opened->configure();  // devices open, nothing written that moves or releases them
  StoppableRig rig(std::move(opened));
  print_rig(*rig, a.rig);
  const nlohmann::json devices = nlohmann::json::parse(rig->backend_info_json());
  std::cout << "devices:\n" << devices.dump(2) << "\n";
  print_device_checks(devices, reports, warnings);
  std::cout << (warnings ? std::to_string(warnings) + " warning(s): each names its fix" : std::string("no warnings")) << "\n";
  if (a.move.empty()) return 0;
  return move_one_joint(rig, a.move[0], move_degrees, a.large_move);
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "probe", "Open each device of a rig, print what it found and what is set up wrong; moves nothing unless --move is given",
    [](CLI::App& app) -> std::function<int()> {
      auto a = std::make_shared<ProbeArgs>();
      app.add_option("--rig", a->rig, "Rig description (YAML)")->required();
      app.add_option("--move", a->move, "JOINT DEG: move one joint this many degrees (a prismatic one millimetres) and back; "
                                        "more than 5 needs a confirmation on a terminal or --large-move")
          ->expected(2);
      app.add_flag("--large-move", a->large_move, "allow a --move of more than 5 degrees without a terminal to confirm it");
      app.add_option("--reboot", a->reboot, "reboot Dynamixel servo ID first (clears a latched hardware alert; its torque comes back off)");
      add_release_flag(app);
      app.add_option("--sysfs-root", a->sysfs_root, "where sysfs is (for the latency timer check)")->group("");
      return [a] { return run_probe(*a); };
    });

}  // namespace eyehand::cli

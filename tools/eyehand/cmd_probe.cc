// eyehand probe --rig FILE: opens every device of a rig and prints what it found
// (joints and limits, model, firmware, resolution, baud). Moves nothing unless
// --move is given: then each joint group goes a small step and back.
#include "tools/eyehand/command.h"

#include "rig/load.h"

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

namespace {

using namespace eyehand::rig;

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

int run_probe(const std::string& rig_arg, double move_deg) {
  std::unique_ptr<Rig> rig = open_rig(rig_arg);  // configured: devices open, nothing commanded
  std::cout << "rig '" << rig->config().name << "' (" << rig_arg << ")\n";
  for (const auto& name : rig->joint_group_names()) {
    JointGroup& g = rig->joint_group(name);
    const auto* c = rig->config().find(name);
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
  if (rig->has_stereo()) {
    const StereoSpec& sp = rig->stereo().spec();
    std::cout << "stereo " << rig->stereo().name() << ": " << sp.width << "x" << sp.height << ", fx " << sp.fx << " px, baseline "
              << sp.baseline << " m\n";
  }
  std::cout << "devices:\n" << nlohmann::json::parse(rig->backend_info_json()).dump(2) << "\n";
  if (move_deg == 0.0) return 0;
  // Asked to move: +step on every joint for a second, then back to where it was.
  rig->activate();
  std::map<std::string, std::vector<double>> start;
  for (const auto& name : rig->joint_group_names()) start[name] = rig->joint_group(name).last_command();
  int failures = 0;
  for (double sign : {1.0, 0.0}) {
    for (const auto& [name, q0] : start) {
      std::vector<double> q = q0;
      const JointGroupSpec& spec = rig->joint_group(name).spec();
      for (std::size_t i = 0; i < q.size(); ++i) {
        // A linear joint moves a millimetre per degree asked: small either way.
        const double step = spec.joints[i].kind == JointKind::kPrismatic ? move_deg * 1e-3 : move_deg * std::numbers::pi / 180.0;
        q[i] += sign * step;
      }
      if (Status w = rig->write(name, JointCommand::position(q)); !w) std::cout << "  " << name << ": " << w << "\n";
    }
    const int ticks = static_cast<int>(std::ceil(1.0 / rig->tick_seconds()));
    for (int t = 0; t < ticks; ++t) {
      if (Status s = rig->step(); !s) {
        std::cout << "  step: " << s << "\n";
        ++failures;
      }
    }
    for (const auto& [name, q0] : start) {
      JointGroupState s;
      const Status r = rig->joint_group(name).read(s);
      std::cout << "  " << name << (sign > 0 ? " moved:" : " back:");
      const JointGroupSpec& spec = rig->joint_group(name).spec();
      for (std::size_t i = 0; i < s.position.size(); ++i) {
        const double d = s.position[i] - q0[i];
        std::printf(" %.2f%s", spec.joints[i].kind == JointKind::kPrismatic ? d * 1000.0 : deg(d),
                    spec.joints[i].kind == JointKind::kPrismatic ? "mm" : "deg");
      }
      std::cout << " from the start" << (r ? "" : "  (" + r.to_string() + ")") << "\n";
    }
  }
  rig->deactivate();
  return failures == 0 ? 0 : 1;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "probe", "Open each device of a rig and print what it found; moves nothing unless --move is given",
    [](CLI::App& app) -> std::function<int()> {
      auto rig = std::make_shared<std::string>();
      auto move = std::make_shared<double>(0.0);
      app.add_option("--rig", *rig, "Rig description (YAML)")->required();
      app.add_option("--move", *move, "Move every joint by this many degrees and back (0: do not move)");
      return [rig, move] { return run_probe(*rig, *move); };
    });

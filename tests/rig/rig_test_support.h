// Shared pieces of the rig tests: temporary folders, rig descriptions for every
// backend, and a hash of observations.
#pragma once

#include "tests/assets.h"
#include "tests/temp_dir.h"

#include "rig/load.h"
#include "rig/rig.h"
#include "rig/seed.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <unistd.h>

namespace eyehand::rig::testing {

// A fresh empty folder under the system temp dir, removed at scope exit.
using eyehand::testing::TempDir;

inline RigConfig config_from_text(const std::string& yaml, const std::string& label = "test.yaml") {
  return parse_rig_config(yaml, label, std::filesystem::current_path());
}

// dart-doc's KUKA KR5 standing upright (its URDF lays the arm along world +y, DART's
// convention), no ground, its six joints as `arm`, then `components` (YAML lines under
// components:).
inline std::string kr5_yaml(const std::string& components) {
  return "name: kr5\nmodel: \"" + test::kKr5Urdf +
         "\"\n"
         "base: {xyz: [0, 0, 0.5], rpy: [1.5707963267948966, 0, 0]}\n"
         "backends:\n  sim: {render: {ground: false}}\n"
         "components:\n"
         "  arm: {backend: sim, joints: [shoulder_yaw, shoulder_pitch, elbow_pitch, elbow_roll, wrist_pitch, wrist_roll]}\n" +
         components;
}

// A mock rig description; `backend` lets the plugin-loaded mock reuse it.
inline std::string mock_rig_yaml(const std::string& backend = "mock", const std::string& extra_top = "",
                                 const std::string& arm_faults = "", const std::string& camera_faults = "") {
  std::string y = "name: test-mock\nseed: 7\ntick: 0.04\n" + extra_top +
                  "components:\n"
                  "  arm:\n    backend: " + backend + "\n    time_constant: 0.08\n" +
                  (arm_faults.empty() ? "" : "    faults: {" + arm_faults + "}\n") +
                  "  head:\n    backend: " + backend + "\n" +
                  "  gripper:\n    backend: " + backend + "\n" +
                  "  stereo:\n    backend: " + backend + "\n    width: 160\n    height: 120\n    fx: 171.5\n    fy: 171.5\n" +
                  (camera_faults.empty() ? "" : "    faults: {" + camera_faults + "}\n");
  return y;
}

// FNV-1a over everything an observation carries: pixels, stamps, sequences, states.
inline std::uint64_t hash_observation(const Observation& obs, std::uint64_t h = kFnv1a64OffsetBasis) {
  auto mix = [&](const void* p, std::size_t n) { h = fnv1a64(p, n, h); };
  mix(&obs.tick, sizeof obs.tick);
  mix(&obs.has_frame, sizeof obs.has_frame);
  const int code = static_cast<int>(obs.frame_status.code());
  mix(&code, sizeof code);
  if (obs.has_frame) {
    mix(&obs.frame.stamp.time_ns, sizeof(std::int64_t));
    mix(&obs.frame.stamp.sequence, sizeof(std::uint64_t));
    for (const cv::Mat* m : {&obs.frame.left, &obs.frame.right}) {
      for (int r = 0; r < m->rows; ++r) mix(m->ptr(r), m->cols * m->elemSize());
    }
  }
  for (const auto& g : obs.joints) {
    mix(g.name.data(), g.name.size());
    const int c = static_cast<int>(g.status.code());
    mix(&c, sizeof c);
    mix(&g.state.stamp.time_ns, sizeof(std::int64_t));
    mix(&g.state.stamp.sequence, sizeof(std::uint64_t));
    for (const auto* v : {&g.state.position, &g.state.velocity, &g.state.effort}) mix(v->data(), v->size() * sizeof(double));
  }
  return h;
}

// A scripted motion every backend can follow: smooth sinusoids on the first two arm
// joints and the head, within limits.
inline void write_script(Rig& rig, std::uint64_t tick) {
  for (const std::string& name : rig.joint_group_names()) {
    JointGroup& g = rig.joint_group(name);
    std::vector<double> q = g.last_command();
    for (std::size_t i = 0; i < q.size() && i < 2; ++i) {
      const auto& j = g.spec().joints[i];
      const double mid = 0.5 * (j.lower + j.upper), half = 0.25 * (j.upper - j.lower);
      q[i] = mid + std::min(half, 0.3) * std::sin(0.07 * static_cast<double>(tick) * (1.0 + 0.3 * i));
    }
    (void)g.write(JointCommand::position(q));
  }
}

// Runs `ticks` ticks of the script, returns the hash of all observations.
inline std::uint64_t run_and_hash(Rig& rig, int ticks) {
  std::uint64_t h = 1469598103934665603ull;
  Observation obs;
  (void)rig.observe(obs);
  h = hash_observation(obs, h);
  for (int t = 0; t < ticks; ++t) {
    write_script(rig, rig.tick());
    if (!rig.step()) break;
    (void)rig.observe(obs);
    h = hash_observation(obs, h);
  }
  return h;
}

}  // namespace eyehand::rig::testing

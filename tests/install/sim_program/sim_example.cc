// Opens the installed simulated rig (a rig file naming the sim backend), steps it with the
// arm held at its measured pose and checks that the arm stays there and a stereo frame of
// the rig's size arrives. Exit status 0 only when both hold.
#include "rig/load.h"
#include "rig/rig.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: sim_example RIG_YAML\n");
    return 2;
  }
  try {
    auto rig = eyehand::rig::open_rig(argv[1]);
    rig->activate();  // the commands become the measured positions
    eyehand::rig::Observation first, last;
    if (const auto s = rig->observe(first); !s) throw std::runtime_error("observe: " + s.to_string());
    for (int t = 0; t < 3; ++t) {
      if (const auto s = rig->step(); !s) throw std::runtime_error("step: " + s.to_string());
    }
    if (const auto s = rig->observe(last); !s) throw std::runtime_error("observe: " + s.to_string());
    const auto& q0 = first.joint_state("arm").position;
    const auto& q1 = last.joint_state("arm").position;
    double drift = 0;
    for (std::size_t i = 0; i < q0.size(); ++i) drift = std::fmax(drift, std::fabs(q1[i] - q0[i]));
    const auto& spec = rig->stereo().spec();
    std::printf("sim rig: %zu arm joints, drift %.2e rad over 3 ticks, frame %dx%d\n", q0.size(), drift,
                last.frame.left.cols, last.frame.left.rows);
    rig->deactivate();
    // Held by its servo, the arm moves far less than a degree in three ticks.
    return drift < 0.0175 && last.has_frame && last.frame.left.cols == spec.width && last.frame.left.rows == spec.height ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_example: %s\n", e.what());
    return 1;
  }
}

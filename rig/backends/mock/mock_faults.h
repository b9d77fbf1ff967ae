// Faults the mock injects, read from a component's "faults:" section. Every fault
// shows up as a Status or as visibly stale stamps and sequence numbers, never as a
// silent change of data.
#pragma once

#include "rig/params.h"

#include <cstdint>

namespace eyehand::rig::mock {

struct FaultOptions {
  int latency_ticks = 0;            // joint state reported this many ticks late (stale stamp)
  double noise_stddev = 0.0;        // Gaussian noise on measured positions (rad or m) / pixels (0-255)
  std::int64_t freeze_after_ticks = -1;  // state stops updating after this tick (same sequence), -1 off
  std::int64_t fail_after_ticks = -1;    // read/write return kDeviceError from this tick on, -1 off
  int drop_every = 0;               // camera: every Nth frame is missing (kNoData), 0 off
  double drop_probability = 0.0;    // camera: each frame missing with this probability
  int duplicate_every = 0;          // camera: every Nth frame repeats the previous one (kStale)
  double duplicate_probability = 0.0;

  // Reads "faults:"; camera-only keys are refused for joint groups and vice versa.
  static FaultOptions read(const Params& faults, bool camera) {
    FaultOptions f;
    f.noise_stddev = faults.get<double>("noise_stddev", f.noise_stddev);
    if (!(f.noise_stddev >= 0)) faults.fail("noise_stddev", "must be >= 0");
    f.fail_after_ticks = faults.get<std::int64_t>("fail_after_ticks", f.fail_after_ticks);
    if (camera) {
      f.drop_every = faults.get<int>("drop_every", f.drop_every);
      f.drop_probability = faults.get<double>("drop_probability", f.drop_probability);
      f.duplicate_every = faults.get<int>("duplicate_every", f.duplicate_every);
      f.duplicate_probability = faults.get<double>("duplicate_probability", f.duplicate_probability);
      if (f.drop_every < 0) faults.fail("drop_every", "must be >= 0");
      if (f.duplicate_every < 0) faults.fail("duplicate_every", "must be >= 0");
      if (!(f.drop_probability >= 0 && f.drop_probability <= 1)) faults.fail("drop_probability", "must be in [0, 1]");
      if (!(f.duplicate_probability >= 0 && f.duplicate_probability <= 1)) faults.fail("duplicate_probability", "must be in [0, 1]");
    } else {
      f.latency_ticks = faults.get<int>("latency_ticks", f.latency_ticks);
      if (f.latency_ticks < 0) faults.fail("latency_ticks", "must be >= 0");
      f.freeze_after_ticks = faults.get<std::int64_t>("freeze_after_ticks", f.freeze_after_ticks);
    }
    faults.finish();
    return f;
  }
};

}  // namespace eyehand::rig::mock

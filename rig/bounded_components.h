// A backend's components and sim capabilities as the rig hands them out when the backend
// has deadlines (rig/backend_thread.h): program-owned stand-ins whose every call, lifecycle
// included, runs on the backend's thread within its deadline and reaches the backend's own
// object only from there. The checks of JointGroup / StereoCamera / Camera run on both
// sides: the stand-in's are the program's own code, whatever the plugin was built with.
#pragma once

#include "rig/backend.h"
#include "rig/backend_thread.h"

#include <memory>

namespace eyehand::rig {

std::unique_ptr<JointGroup> bounded(std::unique_ptr<JointGroup> inner, std::shared_ptr<BackendThread> thread);
std::unique_ptr<StereoCamera> bounded(std::unique_ptr<StereoCamera> inner, std::shared_ptr<BackendThread> thread);
std::unique_ptr<Camera> bounded(std::unique_ptr<Camera> inner, std::shared_ptr<BackendThread> thread);

// The backend's clock, target placer, ground truth and joint playback, each asked for once (on the
// thread) and wrapped; null members where the backend has none. After a missed deadline
// their calls return kDeviceError (or, without a status to return, the last value read).
struct BoundedSimParts {
  std::unique_ptr<SimClock> clock;
  std::unique_ptr<TargetPlacer> target;
  std::unique_ptr<GroundTruth> truth;
  std::unique_ptr<JointPlayback> playback;
};
BoundedSimParts bounded_sim_parts(const std::shared_ptr<Backend>& backend, const std::shared_ptr<BackendThread>& thread);

}  // namespace eyehand::rig

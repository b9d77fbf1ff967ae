// The opencv backend's two components, as its backend drives them: each tick it starts
// every camera's grabs, then waits for them all, so that one deadline covers all the
// cameras of the rig and no camera's wait adds to another's.
#pragma once

#include "rig/backend.h"

#include <memory>
#include <string>

namespace eyehand::rig::camera {

class GrabbingCamera {
 public:
  virtual ~GrabbingCamera() = default;
  virtual bool grabbing() const = 0;  // active: grabs each tick
  virtual void start_grab() = 0;
  virtual void finish_grab() = 0;
  virtual std::string timing_json() const = 0;  // FrameTiming::json()
};

// Throw ConfigError naming the key for a bad section. `tick_seconds` is the rig's tick
// (max_pair_gap defaults to half of it).
std::unique_ptr<StereoCamera> make_opencv_stereo_camera(const ComponentContext& ctx, double tick_seconds,
                                                        GrabbingCamera*& grabbing);
std::unique_ptr<Camera> make_opencv_mono_camera(const ComponentContext& ctx, GrabbingCamera*& grabbing);

}  // namespace eyehand::rig::camera

// The one conversion from a rig's stereo camera (its spec: image size, intrinsics,
// baseline) to the geometry vision computes with. Every loop, the data collectors
// and the Python bindings take it from here, so none forgets fy.
#pragma once

#include "rig/stereo_camera.h"
#include "vision/stereo_geometry.h"

namespace eyehand::protocols {

// Throws std::invalid_argument naming the field when the result is not a valid camera.
inline vision::StereoGeometry stereo_geometry(const rig::StereoSpec& spec) {
  vision::StereoGeometry g;
  g.fx = spec.fx;
  g.fy = spec.fy;
  g.cx = spec.cx;
  g.cy = spec.cy;
  g.baseline_m = spec.baseline;
  g.validate();
  return g;
}

}  // namespace eyehand::protocols

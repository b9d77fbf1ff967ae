// How the sim backend's scene looks: its `render:` and `target:` sections, read in one
// place for the backend and for anything that draws the same scene beside it (the
// viewer's third-person camera).
#pragma once

#include "rig/params.h"
#include "sim/render/render_options.h"

#include <Eigen/Core>

#include <cstdint>

namespace eyehand::rig::simb {

struct SceneSettings {
  render::RenderOptions render;
  double target_radius = 0.012;  // m
  Eigen::Vector4d target_rgba{0.1, 0.2, 1.0, 1.0};
  // The target as a body too (a static sphere of its radius where it is placed, in the
  // physics), touching the robot when target_collide; drawn as the LED either way.
  bool target_body = false;
  bool target_collide = false;
};

// From the sim backend's section (`backend`: render: {noise_stddev, msaa_samples,
// ground, background_rgb, device}, target: {radius, rgba, body, collide}); the render noise is seeded from
// `backend_seed`. Throws ConfigError naming the key.
SceneSettings read_scene_settings(const Params& backend, std::uint64_t backend_seed);

}  // namespace eyehand::rig::simb

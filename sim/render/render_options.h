// How the Renderer draws: background, ground, light, optional sensor noise, MSAA.
#pragma once

#include "sim/render/render_device.h"

#include <Eigen/Core>

#include <cstdint>

namespace eyehand::render {

struct RenderOptions {
  Eigen::Vector3d background_rgb{0.66, 0.74, 0.84};  // linear [0, 1], the "sky"
  bool ground = true;                 // draw a checkered ground plane
  double ground_height_m = 0.0;       // world z of the ground
  double ground_half_extent_m = 8.0;  // the ground is a square of twice this side (m)
  double ground_tile_m = 0.5;         // checker tile side (m)
  Eigen::Vector3d ground_rgb_a{0.56, 0.54, 0.50};
  Eigen::Vector3d ground_rgb_b{0.42, 0.41, 0.38};
  // Direction the light travels, world frame (need not be unit): from above, slightly
  // from the front-left of a rig looking along +x.
  Eigen::Vector3d light_direction{0.3, -0.4, -1.0};
  double ambient = 0.35;   // fraction of the base colour lit without the light
  double diffuse = 0.65;   // Lambert weight
  double specular = 0.12;  // Blinn-Phong highlight (white), exponent 32
  // Gaussian noise added to every colour channel after read-back (intensity levels,
  // 0..255 scale); 0 turns it off. Draws come from a generator seeded with noise_seed,
  // so a given seed gives the same sequence of noisy images.
  double noise_stddev = 0.0;
  std::uint64_t noise_seed = 0;
  // Multisample anti-aliasing samples (0 = off). Off by default: without it, a pixel
  // is covered exactly when its centre is, which the LED-centroid tests rely on.
  int msaa_samples = 0;
  // Which EGL device draws (EYEHAND_RENDER_DEVICE overrides it); the images of one
  // device are the same whatever the device choice that reached it.
  RenderDevice device;

  // Throws std::invalid_argument naming the field: colours outside [0, 1], a zero or
  // non-finite light direction, negative weights, noise_stddev < 0, non-positive ground
  // extent or tile, msaa_samples not in {0, 2, 4, 8}.
  void validate() const;
};

}  // namespace eyehand::render

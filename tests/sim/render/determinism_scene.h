// The scene both determinism_test.cc and render_hash.cc draw: hashes of its stereo
// pair, clean and with seeded noise, must agree within and between processes.
#pragma once

#include "sim/render/renderer.h"
#include "tests/sim/render/test_scenes.h"

#include <cstdint>
#include <string>

namespace eyehand::render::testing {

inline std::string determinism_hashes() {
  const auto cam = PinholeCamera::from_hfov(640, 480, 50.0 * M_PI / 180.0);
  const Eigen::Isometry3d left = look_at({0.9, -0.9, 1.4}, {0.0, 0.0, 0.8});
  const Eigen::Isometry3d right = left * Eigen::Translation3d(0.12, 0, 0);
  Eigen::Isometry3d led = Eigen::Isometry3d::Identity();
  led.translation() = Eigen::Vector3d(0.1, 0.0, 0.85);
  const std::vector<Eigen::Isometry3d> links{Eigen::Isometry3d::Identity(), led};
  std::string out;
  for (double noise : {0.0, 3.0}) {
    RenderOptions options;
    options.noise_stddev = noise;
    options.noise_seed = 1234;
    Renderer r(table_scene(), options);
    r.set_marker("target", {0.2, 0.2, 0.9}, 0.012, {0, 0, 1, 1}, true);
    const StereoImages pair = r.render_stereo(cam, left, right, links);
    out += std::to_string(image_hash(pair.left)) + " " + std::to_string(image_hash(pair.right)) + " ";
    out += std::to_string(image_hash(r.render_depth(cam, left, links))) + "\n";
  }
  return out;
}

}  // namespace eyehand::render::testing

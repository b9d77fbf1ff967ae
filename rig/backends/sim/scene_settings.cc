#include "rig/backends/sim/scene_settings.h"

#include "rig/seed.h"

#include <string>
#include <vector>

namespace eyehand::rig::simb {
namespace {

Eigen::Vector3d read_rgb(const Params& p, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!p.has(key)) {
    p.accept(key);
    return fallback;
  }
  const auto v = p.require<std::vector<double>>(key);
  if (v.size() != 3) p.fail(key, "expected [r, g, b] in [0, 1]");
  return {v[0], v[1], v[2]};
}

}  // namespace

SceneSettings read_scene_settings(const Params& backend, std::uint64_t backend_seed) {
  SceneSettings s;
  const Params r = backend.section("render");
  render::RenderOptions& ro = s.render;
  ro.noise_stddev = r.get_in<double>("noise_stddev", ro.noise_stddev, 0.0, 255.0, "grey levels");
  ro.msaa_samples = r.get_in<int>("msaa_samples", ro.msaa_samples, 0, 64);
  ro.ground = r.get<bool>("ground", ro.ground);
  ro.background_rgb = read_rgb(r, "background_rgb", ro.background_rgb);
  if (r.has("device")) {
    const auto text = r.require<std::string>("device");
    try {
      ro.device = render::RenderDevice::parse(text);
    } catch (const std::invalid_argument& e) {
      r.fail("device", e.what());
    }
  } else {
    r.accept("device");
  }
  ro.noise_seed = derive_seed(backend_seed, "render noise");
  r.finish();
  try {
    ro.validate();
  } catch (const std::invalid_argument& e) {
    r.fail("", e.what());
  }

  const Params t = backend.section("target");
  s.target_radius = t.get<double>("radius", s.target_radius);
  if (!(s.target_radius > 0)) t.fail("radius", "must be > 0 m");
  if (t.has("rgba")) {
    const auto v = t.require<std::vector<double>>("rgba");
    if (v.size() != 4) t.fail("rgba", "expected [r, g, b, a] in [0, 1]");
    for (std::size_t i = 0; i < 4; ++i) {
      if (!(v[i] >= 0.0 && v[i] <= 1.0)) {
        t.fail("rgba", "item " + std::to_string(i) + " = " + std::to_string(v[i]) + " must be in [0, 1]");
      }
    }
    s.target_rgba = {v[0], v[1], v[2], v[3]};
  }
  s.target_body = t.get<bool>("body", s.target_body);
  s.target_collide = t.get<bool>("collide", s.target_collide);
  if (s.target_collide && !s.target_body) t.fail("collide", "only a target that is a body (body: true) collides");
  t.finish();
  return s;
}

}  // namespace eyehand::rig::simb

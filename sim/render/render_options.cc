#include "sim/render/render_options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace eyehand::render {
namespace {

template <typename T>
[[noreturn]] void reject_option(const std::string& field, const T& value, const std::string& rule) {
  std::ostringstream msg;
  msg << "RenderOptions." << field << " = " << value << ": " << rule;
  throw std::invalid_argument(msg.str());
}

void check_color(const std::string& field, const Eigen::Vector3d& c) {
  for (int i = 0; i < 3; ++i) {
    if (!(c[i] >= 0.0 && c[i] <= 1.0)) {
      reject_option(field, c.transpose(), "every channel must be in [0, 1]");
    }
  }
}

void check_weight(const std::string& field, double w) {
  if (!(std::isfinite(w) && w >= 0.0)) reject_option(field, w, "must be finite and >= 0");
}

}  // namespace

void RenderOptions::validate() const {
  check_color("background_rgb", background_rgb);
  check_color("ground_rgb_a", ground_rgb_a);
  check_color("ground_rgb_b", ground_rgb_b);
  if (!(std::isfinite(ground_height_m))) reject_option("ground_height_m", ground_height_m, "must be finite (m)");
  if (!(ground_half_extent_m > 0 && std::isfinite(ground_half_extent_m))) {
    reject_option("ground_half_extent_m", ground_half_extent_m, "must be positive (m)");
  }
  if (!(ground_tile_m > 0 && std::isfinite(ground_tile_m))) {
    reject_option("ground_tile_m", ground_tile_m, "must be positive (m)");
  }
  if (!light_direction.allFinite() || light_direction.norm() < 1e-9) {
    reject_option("light_direction", light_direction.transpose(), "must be finite and non-zero");
  }
  check_weight("ambient", ambient);
  check_weight("diffuse", diffuse);
  check_weight("specular", specular);
  check_weight("noise_stddev", noise_stddev);
  if (msaa_samples != 0 && msaa_samples != 2 && msaa_samples != 4 && msaa_samples != 8) {
    reject_option("msaa_samples", msaa_samples, "must be 0 (off), 2, 4 or 8");
  }
}

}  // namespace eyehand::render

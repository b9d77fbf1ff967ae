// Tessellated primitives and the closed-surface check that decides back-face culling.
#include "sim/render/scene_geometry.h"
#include "sim/render/tessellate.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace eyehand::render {
namespace {

// Signed volume from the triangles: equals the primitive's volume when the surface is
// closed and wound counter-clockwise seen from outside.
double enclosed_volume(const CpuMesh& m) {
  double v6 = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = m.positions[m.indices[t]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[t + 2]].cast<double>();
    v6 += a.dot(b.cross(c));
  }
  return v6 / 6.0;
}

TEST(Tessellate, PrimitivesEncloseTheirVolumeWoundOutward) {
  EXPECT_NEAR(enclosed_volume(tessellate_box({0.2, 0.3, 0.4})), 0.024, 1e-7);
  const double r = 0.05, l = 0.3;
  // Inscribed polygons: slightly less than the true volume.
  EXPECT_NEAR(enclosed_volume(tessellate_cylinder(r, l, 48)), M_PI * r * r * l, 0.01 * M_PI * r * r * l);
  EXPECT_NEAR(enclosed_volume(tessellate_sphere(r)), 4.0 / 3.0 * M_PI * r * r * r, 0.02 * 4.0 / 3.0 * M_PI * r * r * r);
}

TEST(Tessellate, SphereVerticesLieOnTheSphere) {
  const CpuMesh s = tessellate_sphere(0.012);
  for (const auto& p : s.positions) EXPECT_NEAR(p.norm(), 0.012f, 1e-7f);
}

TEST(IsClosedOutward, AcceptsClosedPrimitivesAndRejectsOpenOrInverted) {
  EXPECT_TRUE(is_closed_outward(tessellate_box({1, 2, 3})));
  EXPECT_TRUE(is_closed_outward(tessellate_cylinder(0.1, 0.5)));
  EXPECT_TRUE(is_closed_outward(tessellate_sphere(0.3)));
  EXPECT_FALSE(is_closed_outward(tessellate_plane(1.0)));

  CpuMesh inverted = tessellate_box({1, 1, 1});
  for (std::size_t t = 0; t + 2 < inverted.indices.size(); t += 3) std::swap(inverted.indices[t + 1], inverted.indices[t + 2]);
  EXPECT_FALSE(is_closed_outward(inverted));

  CpuMesh holed = tessellate_box({1, 1, 1});
  holed.indices.resize(holed.indices.size() - 3);
  EXPECT_FALSE(is_closed_outward(holed));

  CpuMesh one_flipped = tessellate_box({1, 1, 1});
  std::swap(one_flipped.indices[1], one_flipped.indices[2]);
  EXPECT_FALSE(is_closed_outward(one_flipped));
}

}  // namespace
}  // namespace eyehand::render

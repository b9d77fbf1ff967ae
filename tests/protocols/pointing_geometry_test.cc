#include "tools/protocols/pointing_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace eyehand::protocols {
namespace {

TEST(PointingGeometry, ProjectionOntoRayByHand) {
  // Ray from the origin along +x (through (2, 0, 0)); the point (3, 4, 0) projects to (3, 0, 0).
  const Eigen::Vector3d p = project_onto_ray({0, 0, 0}, {2, 0, 0}, {3, 4, 0});
  EXPECT_NEAR((p - Eigen::Vector3d(3, 0, 0)).norm(), 0.0, 1e-12);
  // A point behind the origin projects onto the origin (a ray, not a line).
  EXPECT_NEAR(project_onto_ray({1, 1, 1}, {2, 1, 1}, {-5, 3, 0}).x(), 1.0, 1e-12);
  EXPECT_THROW(project_onto_ray({1, 1, 1}, {1, 1, 1}, {0, 0, 0}), std::invalid_argument);
}

TEST(PointingGeometry, PointingDistanceOfTwoRaysByHand) {
  // Shoulder at the origin, ball at (2, 0, 0). Teacher points straight at it (hand (1, 0, 0)):
  // its projection is the ball itself. The network's hand is at (1, 1, 0), a ray at 45 deg:
  // the ball projects to (1, 1, 0) (length 2 cos 45 = sqrt 2 along (1, 1)/sqrt 2).
  // Distance between (2, 0, 0) and (1, 1, 0) is sqrt 2.
  const Eigen::Vector3d s(0, 0, 0), ball(2, 0, 0);
  EXPECT_NEAR(pointing_distance(s, {1, 0, 0}, {1, 1, 0}, ball), std::sqrt(2.0), 1e-12);
  // Same ray, different hand distance along it: zero pointing error.
  EXPECT_NEAR(pointing_distance(s, {1, 0, 0}, {0.3, 0, 0}, ball), 0.0, 1e-12);
  // Shifted shoulder: translation invariance.
  const Eigen::Vector3d t(0.042, 0, 1.35);
  EXPECT_NEAR(pointing_distance(s + t, Eigen::Vector3d(1, 0, 0) + t, Eigen::Vector3d(1, 1, 0) + t, ball + t),
              std::sqrt(2.0), 1e-12);
  // Small-angle: a ray off by angle a at ball distance d: |d (1,0) - d cos a (cos a, sin a)| = d sin a.
  const double a = 0.01, d = 1.7;
  EXPECT_NEAR(pointing_distance(s, {1, 0, 0}, {std::cos(a), std::sin(a), 0}, {d, 0, 0}), d * std::sin(a), 1e-12);
}

TEST(PointingGeometry, RowwiseDistancesAndShapes) {
  Eigen::MatrixXd teacher(2, 3), network(2, 3), balls(2, 3);
  teacher << 1, 0, 0, 0, 1, 0;
  network << 1, 1, 0, 0, 1, 0;
  balls << 2, 0, 0, 0, 3, 0;
  const Eigen::VectorXd d = pointing_distances({0, 0, 0}, teacher, network, balls);
  EXPECT_NEAR(d[0], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d[1], 0.0, 1e-12);
  EXPECT_THROW(pointing_distances({0, 0, 0}, teacher, network, balls.topRows(1)), std::invalid_argument);
}

TEST(PointingGeometry, AngleAt) {
  EXPECT_NEAR(angle_at({0, 0, 0}, {1, 0, 0}, {0, 2, 0}), M_PI / 2, 1e-12);
  EXPECT_NEAR(angle_at({1, 1, 1}, {2, 1, 1}, {3, 1, 1}), 0.0, 1e-12);
  EXPECT_THROW(angle_at({0, 0, 0}, {0, 0, 0}, {1, 0, 0}), std::invalid_argument);
}

TEST(PointingGeometry, CubeIsOutOfReachAndDrawsInside) {
  const BallCube cube;
  cube.validate();
  EXPECT_NEAR((cube.hi - cube.lo).maxCoeff(), 0.70, 1e-12);
  // Nearest point to the shoulder beyond the arm's 0.98 m reach.
  EXPECT_GT(cube.distance_from({0.042, 0, 1.35}), 1.0);
  EXPECT_EQ(cube.distance_from(cube.centre()), 0.0);
  std::mt19937_64 a(5), b(5);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p = cube.draw(a);
    EXPECT_EQ(cube.distance_from(p), 0.0);
    EXPECT_EQ(p, cube.draw(b));
  }
  BallCube bad;
  bad.hi.y() = bad.lo.y();
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::protocols

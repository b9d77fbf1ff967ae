// Geometry of the pointing experiment (the second paper, SPEC 5): the cube the ball is
// shown in, and the pointing ray from the shoulder through the hand with the metric built
// on it. SI units (m) in world coordinates throughout.
#pragma once

#include <Eigen/Core>

#include <array>
#include <random>

namespace eyehand::protocols {

// An axis-aligned box in the world frame (m). The default is our rig's pointing
// workspace: a 0.70 m cube in front of the arm and to its right (seen from the head), whose
// nearest point is 1.08 m from the shoulder (reach 0.98 m) and 1.41 m from the head, and
// whose corners all lie inside both images when the head fixates its centre
// (pan ~ +53 deg, tilt ~ -6 deg; checked by the collection before it starts).
struct BallCube {
  Eigen::Vector3d lo{1.05, -1.10, 1.00};
  Eigen::Vector3d hi{1.75, -0.40, 1.70};
  // Throws std::invalid_argument naming "lo"/"hi" when not finite or lo >= hi on an axis.
  void validate() const;
  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
  std::array<Eigen::Vector3d, 8> corners() const;
  // Uniform in the box: x, y, z in that order, each from learner::uniform_between.
  Eigen::Vector3d draw(std::mt19937_64& rng) const;
  // Distance (m) from `p` to the nearest point of the box (0 inside).
  double distance_from(const Eigen::Vector3d& p) const;
};

// The projection of `point` onto the ray from `origin` through `through` (m): origin +
// max(0, (point - origin) . d) d with d the unit direction. Throws std::invalid_argument
// when `through` is within 1e-9 m of `origin` (no direction).
Eigen::Vector3d project_onto_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& through,
                                 const Eigen::Vector3d& point);

// The paper's pointing accuracy for one sample (m): the distance between the ball's
// projections onto the teacher's pointing ray and onto the network's, both rays from the
// shoulder through the respective hand. Throws as project_onto_ray.
double pointing_distance(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& teacher_hand,
                         const Eigen::Vector3d& network_hand, const Eigen::Vector3d& ball);

// Row-wise pointing_distance over N x 3 matrices of hands and balls (m). Throws
// std::invalid_argument on shapes that differ or are not N x 3, and as project_onto_ray.
Eigen::VectorXd pointing_distances(const Eigen::Vector3d& shoulder, const Eigen::MatrixXd& teacher_hands,
                                   const Eigen::MatrixXd& network_hands, const Eigen::MatrixXd& balls);

// Angle (rad) at `origin` between the directions to `a` and to `b`, in [0, pi]. Throws
// std::invalid_argument when either point coincides with the origin.
double angle_at(const Eigen::Vector3d& origin, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace eyehand::protocols

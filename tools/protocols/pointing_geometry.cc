#include "tools/protocols/pointing_geometry.h"

#include "learner/regressor.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace eyehand::protocols {

void BallCube::validate() const {
  if (!lo.allFinite()) throw std::invalid_argument("ball cube: lo is not finite");
  if (!hi.allFinite()) throw std::invalid_argument("ball cube: hi is not finite");
  for (int a = 0; a < 3; ++a)
    if (!(lo[a] < hi[a]))
      throw std::invalid_argument("ball cube: hi[" + std::to_string(a) + "] = " + std::to_string(hi[a]) +
                                  " is not above lo[" + std::to_string(a) + "] = " + std::to_string(lo[a]));
}

std::array<Eigen::Vector3d, 8> BallCube::corners() const {
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i)
    out[i] = {(i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()};
  return out;
}

Eigen::Vector3d BallCube::draw(std::mt19937_64& rng) const {
  Eigen::Vector3d p;
  for (int a = 0; a < 3; ++a) p[a] = learner::uniform_between(rng, lo[a], hi[a]);
  return p;
}

double BallCube::distance_from(const Eigen::Vector3d& p) const {
  Eigen::Vector3d d;
  for (int a = 0; a < 3; ++a) d[a] = std::max({lo[a] - p[a], 0.0, p[a] - hi[a]});
  return d.norm();
}

Eigen::Vector3d project_onto_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& through,
                                 const Eigen::Vector3d& point) {
  const Eigen::Vector3d v = through - origin;
  const double length = v.norm();
  if (!(length > 1e-9)) throw std::invalid_argument("project_onto_ray: the ray has no direction (hand at the shoulder)");
  const Eigen::Vector3d d = v / length;
  return origin + std::max(0.0, (point - origin).dot(d)) * d;
}

double pointing_distance(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& teacher_hand,
                         const Eigen::Vector3d& network_hand, const Eigen::Vector3d& ball) {
  return (project_onto_ray(shoulder, teacher_hand, ball) - project_onto_ray(shoulder, network_hand, ball)).norm();
}

Eigen::VectorXd pointing_distances(const Eigen::Vector3d& shoulder, const Eigen::MatrixXd& teacher_hands,
                                   const Eigen::MatrixXd& network_hands, const Eigen::MatrixXd& balls) {
  if (teacher_hands.cols() != 3 || network_hands.cols() != 3 || balls.cols() != 3 ||
      teacher_hands.rows() != network_hands.rows() || teacher_hands.rows() != balls.rows())
    throw std::invalid_argument("pointing_distances: hands and balls must be N x 3 with the same N");
  Eigen::VectorXd out(balls.rows());
  for (Eigen::Index i = 0; i < balls.rows(); ++i)
    out[i] = pointing_distance(shoulder, teacher_hands.row(i).transpose(), network_hands.row(i).transpose(),
                               balls.row(i).transpose());
  return out;
}

double angle_at(const Eigen::Vector3d& origin, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - origin, v = b - origin;
  if (!(u.norm() > 1e-12) || !(v.norm() > 1e-12)) throw std::invalid_argument("angle_at: a point is at the origin");
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace eyehand::protocols

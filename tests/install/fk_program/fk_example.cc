// Loads a two-link planar arm from a URDF (link lengths l1, l2 along x, both joints about
// z) and checks eyehand's forward kinematics against the closed form
//   tip = (l1 cos a + l2 cos(a + b), l1 sin a + l2 sin(a + b), 0).
// With a second argument, also loads that URDF (for instance the installed rig) and
// prints its degrees of freedom. Exit status 0 only when every pose matches.
#include "model/kinematics.h"
#include "model/robot_model.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fk_example PLANAR_URDF [OTHER_URDF]\n");
    return 2;
  }
  try {
    using eyehand::model::Kinematics;
    using eyehand::model::RobotModel;
    const Kinematics kin(std::make_shared<const RobotModel>(eyehand::model::load_urdf(argv[1])));
    const double l1 = 0.4, l2 = 0.3;
    const int tip = kin.model().link_index("tip");
    double worst = 0.0;
    for (double a : {0.0, 0.3, -1.2, 2.0}) {
      for (double b : {0.0, 0.7, -0.4, 1.5}) {
        Eigen::VectorXd q(2);
        q << a, b;
        const Eigen::Vector3d p = kin.link_pose(q, tip).translation();
        const Eigen::Vector3d expected(l1 * std::cos(a) + l2 * std::cos(a + b), l1 * std::sin(a) + l2 * std::sin(a + b), 0);
        worst = std::max(worst, (p - expected).norm());
      }
    }
    std::printf("planar arm: %d joints, largest FK error against the closed form %.3g m\n", kin.dof(), worst);
    if (worst > 1e-12) return 1;
    if (argc > 2) {
      const Kinematics other(std::make_shared<const RobotModel>(eyehand::model::load_urdf(argv[2])));
      std::printf("%s: %d movable joints, %zu links\n", argv[2], other.dof(), other.model().links.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fk_example: %s\n", e.what());
    return 1;
  }
  return 0;
}

#include "rig/backends/sim/camera_mount.h"

#include "model/rpy.h"

#include "sim/render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eyehand::rig::simb {
namespace {

// Where a visual's geometry lies in the world: its own bounding box at its pose.
void extend_by_visual(Eigen::AlignedBox3d& box, const Eigen::Isometry3d& world_T_link, const model::Visual& v) {
  const model::Geometry& g = v.geometry;
  const Eigen::Isometry3d pose = world_T_link * v.origin;
  Eigen::AlignedBox3d local;
  switch (g.kind) {
    case model::Geometry::Kind::kBox: local.extend(-g.box_size / 2).extend(g.box_size / 2); break;
    case model::Geometry::Kind::kCylinder:
      local.extend(Eigen::Vector3d(-g.radius, -g.radius, -g.length / 2)).extend(Eigen::Vector3d(g.radius, g.radius, g.length / 2));
      break;
    case model::Geometry::Kind::kSphere: local.extend(Eigen::Vector3d::Constant(-g.radius)).extend(Eigen::Vector3d::Constant(g.radius)); break;
    case model::Geometry::Kind::kMesh:
      if (g.mesh) {
        for (const Eigen::Vector3f& p : g.mesh->positions) local.extend(p.cast<double>().cwiseProduct(g.mesh_scale));
      }
      break;
  }
  if (local.isEmpty()) return;
  for (int corner = 0; corner < 8; ++corner) box.extend(pose * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
}

// A pair on the world that frames the whole robot at rest (every link origin and every
// visual's extent, plus a margin) in a 50 deg field of view.
Eigen::Isometry3d auto_placement(const model::RobotModel& model, const std::vector<Eigen::Isometry3d>& rest) {
  Eigen::AlignedBox3d box;
  for (std::size_t l = 0; l < rest.size(); ++l) {
    box.extend(rest[l].translation());
    for (const model::Visual& v : model.links[l].visuals) extend_by_visual(box, rest[l], v);
  }
  const Eigen::Vector3d centre = box.center();
  const double radius = 0.5 * box.diagonal().norm() + 0.1;  // m
  const double distance = radius / std::sin(0.8 * 25.0 * M_PI / 180.0);
  const double elevation = 30.0 * M_PI / 180.0;
  const Eigen::Vector3d eye = centre + distance * Eigen::Vector3d(std::cos(elevation), 0.0, std::sin(elevation));
  return render::optical_look_at(eye, centre);
}

}  // namespace

MountPose read_mount_pose(const Params& p, const model::RobotModel& model, const std::vector<Eigen::Isometry3d>& rest) {
  MountPose m;
  if (p.node()["mount"].IsScalar()) {
    const std::string how = p.require<std::string>("mount");
    if (how != "auto") p.fail("mount", "expected auto or a map {link, xyz, rpy or look_at}, got '" + how + "'");
    m.link_T_optical = auto_placement(model, rest);
    m.description = "on the world, placed to see the whole robot";
    return m;
  }
  const Params mount = p.section("mount");
  const std::string link = mount.require<std::string>("link");
  // "world" is the simulation's world even when the URDF names its root link so: a
  // camera beside the robot stays put when the rig file moves the robot's base.
  if (link == "world") {
    m.link = -1;
    m.description = "on the world";
  } else if (model.has_link(link)) {
    m.link = model.link_index(link);
    m.description = "on link " + link;
  } else {
    mount.fail("link", "the URDF '" + model.source_file.string() + "' has no link '" + link + "' (world: fixed in the world)");
  }
  const Eigen::Vector3d xyz = mount.require_vector3("xyz");
  if (mount.has("rpy") == mount.has("look_at")) mount.fail("", "give the orientation as exactly one of rpy: or look_at:");
  if (mount.has("up") && !mount.has("look_at")) mount.fail("up", "only with look_at: (rpy: gives the whole orientation)");
  if (mount.has("rpy")) {
    m.link_T_optical = Eigen::Isometry3d::Identity();
    m.link_T_optical.linear() = model::rpy_rotation(mount.require_vector3("rpy"));
    m.link_T_optical.translation() = xyz;
  } else {
    try {
      m.link_T_optical = render::optical_look_at(xyz, mount.require_vector3("look_at"),
                                                 mount.get_vector3("up", Eigen::Vector3d::UnitZ()));
    } catch (const std::invalid_argument& e) {
      mount.fail("look_at", e.what());
    }
  }
  mount.finish();
  return m;
}

Eigen::Isometry3d MountPose::world_T_optical(const std::vector<Eigen::Isometry3d>& link_poses) const {
  return link < 0 ? link_T_optical : link_poses[link] * link_T_optical;
}

StereoMount StereoMount::read(const std::string& component, const Params& p, const model::RobotModel& model, const std::vector<Eigen::Isometry3d>& rest) {
  StereoMount m;
  const bool urdf_keys = p.has("left_frame") || p.has("right_frame");
  if (!p.has("mount")) {
    if (p.has("baseline")) p.fail("baseline", "only with mount: (URDF optical frames give their own baseline)");
    m.left_name_ = p.get<std::string>("left_frame", "camera_left_optical_frame");
    m.right_name_ = p.get<std::string>("right_frame", "camera_right_optical_frame");
    for (const auto& [key, link] : {std::pair{"left_frame", m.left_name_}, std::pair{"right_frame", m.right_name_}}) {
      if (!model.has_link(link)) {
        p.fail(key, "the URDF '" + model.source_file.string() + "' has no link '" + link +
                        "' (name the optical frames with left_frame/right_frame, or mount the camera with mount: and "
                        "baseline:, or mount: auto)");
      }
    }
    m.left_link_ = model.link_index(m.left_name_);
    m.right_link_ = model.link_index(m.right_name_);
    m.description_ = "URDF links " + m.left_name_ + ", " + m.right_name_;
    return m;
  }
  if (urdf_keys) p.fail("mount", "give either mount: or left_frame/right_frame, not both");
  m.left_name_ = component + ":left";
  m.right_name_ = component + ":right";
  // mount: auto has a default baseline; a mount at a place of the user's needs its own.
  const bool automatic = p.node()["mount"].IsScalar();
  const MountPose centre = read_mount_pose(p, model, rest);
  const double baseline = automatic && !p.has("baseline") ? 0.12 : p.require<double>("baseline");
  if (!(baseline > 0 && baseline < 10)) p.fail("baseline", "= " + std::to_string(baseline) + " m must be in (0, 10)");
  m.description_ = centre.description;
  m.left_link_ = m.right_link_ = centre.link;
  m.baseline_ = baseline;
  m.link_T_left_ = centre.link_T_optical * Eigen::Translation3d(-0.5 * baseline, 0, 0);
  m.link_T_right_ = centre.link_T_optical * Eigen::Translation3d(0.5 * baseline, 0, 0);
  return m;
}

MonoMount MonoMount::read(const std::string& component, const Params& p, const model::RobotModel& model,
                          const std::vector<Eigen::Isometry3d>& rest) {
  MonoMount m;
  if (p.has("frame") == p.has("mount")) {
    p.fail(p.has("frame") ? "mount" : "frame",
           "give exactly one of frame: (a URDF link that is the optical frame) or mount: ({link, xyz, rpy or look_at}, or "
           "auto)");
  }
  if (p.has("frame")) {
    m.name_ = p.require<std::string>("frame");
    if (!model.has_link(m.name_)) p.fail("frame", "the URDF '" + model.source_file.string() + "' has no link '" + m.name_ + "'");
    m.pose_.link = model.link_index(m.name_);
    m.pose_.description = "URDF link " + m.name_;
    return m;
  }
  m.pose_ = read_mount_pose(p, model, rest);
  m.name_ = component + ":optical";
  return m;
}

double StereoMount::baseline(const std::vector<Eigen::Isometry3d>& link_poses) const {
  if (baseline_ > 0) return baseline_;
  return (world_T_left(link_poses).inverse() * world_T_right(link_poses)).translation().norm();
}

Eigen::Isometry3d StereoMount::world_T_left(const std::vector<Eigen::Isometry3d>& link_poses) const {
  return left_link_ < 0 ? link_T_left_ : link_poses[left_link_] * link_T_left_;
}

Eigen::Isometry3d StereoMount::world_T_right(const std::vector<Eigen::Isometry3d>& link_poses) const {
  return right_link_ < 0 ? link_T_right_ : link_poses[right_link_] * link_T_right_;
}

}  // namespace eyehand::rig::simb

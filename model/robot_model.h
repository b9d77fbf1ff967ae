// The robot model: what a URDF says, read once (urdfdom) and constant afterwards.
// Physics (physics_world.h), kinematics (kinematics.h) and the renderer all read it.
//
// Conventions: SI units and radians; every pose is an Eigen::Isometry3d mapping
// child-frame coordinates to parent-frame coordinates, as URDF <origin> does.
#pragma once

#include "model/mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::model {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

struct Material {
  std::string name;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
  // Materials whose name starts with "led" are drawn emissive (bright, unlit),
  // as a lit LED reads on a camera.
  bool emissive = false;
};

struct Geometry {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full edge lengths (m)
  double radius = 0.0;                                 // cylinder, sphere (m)
  double length = 0.0;                                 // cylinder along its z axis (m)
  std::filesystem::path mesh_file;                     // resolved, absolute
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  std::shared_ptr<const TriangleMesh> mesh;            // loaded at model load time
};

struct Visual {
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Geometry geometry;
  std::optional<Material> material;  // none: the renderer's default grey
};

struct Collision {
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Geometry geometry;
};

struct Inertial {
  double mass = 0.0;                                           // kg
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();    // centre of mass frame in link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();           // about the COM, in that frame (kg m^2)
};

struct Link {
  std::string name;
  int parent_joint = -1;          // index into RobotModel::joints, -1 for the root
  std::vector<int> child_joints;  // indices into RobotModel::joints
  std::optional<Inertial> inertial;
  std::vector<Visual> visuals;
  std::vector<Collision> collisions;
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;  // index into RobotModel::links
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame at q = 0, in parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit, in the joint (child) frame
  double lower = 0.0, upper = 0.0;  // rad or m; +-infinity for continuous joints
  double effort = 0.0;              // N m or N (URDF limit effort)
  double velocity = 0.0;            // rad/s or m/s
  double damping = 0.0;             // URDF dynamics damping
  double friction = 0.0;            // URDF dynamics friction
  bool movable() const { return type != JointType::kFixed; }
};

// Where package:// and relative mesh paths are looked up (see README.md):
// a relative path is resolved against the URDF file's folder; package://NAME/rest is
// resolved as <root>/NAME/rest for each root in order, then the URDF's ancestors
// (a folder named NAME above the URDF), then the EYEHAND_PACKAGE_PATH and
// ROS_PACKAGE_PATH environment variables (colon-separated roots).
struct ModelLoadOptions {
  std::vector<std::filesystem::path> package_roots;
  bool load_meshes = true;  // false: resolve and check paths only
};

struct RobotModel {
  std::string name;
  std::filesystem::path source_file;  // the URDF this came from ("" when parsed from a string)
  std::vector<Link> links;            // links[root_link] is the root; parents come before children
  std::vector<Joint> joints;          // joints in the same depth-first order as their child links
  int root_link = 0;
  // Where the root link is in the world (the rig file's base:; identity for a bare
  // URDF). Kinematics and the physics world both place the robot by it.
  Eigen::Isometry3d world_T_root = Eigen::Isometry3d::Identity();

  // Index of a link or joint by name; throws std::out_of_range naming it when absent.
  int link_index(const std::string& name) const;
  int joint_index(const std::string& name) const;
  const Link& link(const std::string& name) const { return links[link_index(name)]; }
  const Joint& joint(const std::string& name) const { return joints[joint_index(name)]; }
  bool has_link(const std::string& name) const;
  bool has_joint(const std::string& name) const;
  // Indices of the movable joints in model order: the layout of every joint vector q.
  std::vector<int> movable_joints() const;
};

// Fixed joints placed elsewhere than their URDF says (a rig file's fixed_joints:): joint
// name and the child frame in the parent link's frame, replacing the joint's <origin>.
using FixedJointOrigins = std::vector<std::pair<std::string, Eigen::Isometry3d>>;

// Moves each named fixed joint of `robot` to its origin. Throws std::invalid_argument
// naming a joint the model lacks or one that moves.
void place_fixed_joints(RobotModel& robot, const FixedJointOrigins& origins);

// Loads a URDF file. Throws std::runtime_error whose message names the file and the
// element at fault: malformed XML, unknown joint type, missing limits on a revolute or
// prismatic joint, a mesh that does not exist or cannot be parsed, a link that is the
// child of two joints, a cycle, a joint naming an absent link.
RobotModel load_urdf(const std::filesystem::path& file, const ModelLoadOptions& options = {});

// The same from a string; `base_dir` resolves relative mesh paths, `label` names the
// source in error messages.
RobotModel parse_urdf(const std::string& xml, const std::filesystem::path& base_dir,
                      const std::string& label, const ModelLoadOptions& options = {});

}  // namespace eyehand::model

// One robot from several URDFs: a rig's model plus the URDFs it attaches (a camera head
// on a post beside a foreign arm, a marker in its hand), each mounted at a pose on the
// world or on a link of the model so far. The union is one RobotModel, so kinematics, the
// physics world and the renderer see one robot; the attached URDFs' movable joints come
// after the model's own in q, so the model's joint layout does not change.
#pragma once

#include "model/attachment.h"
#include "model/robot_model.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::model {

// The fixed joint that carries attachment `name` (its parent link to the URDF's root):
// "<name>_attach_joint". A rig file's fixed_joints: can move it like any fixed joint.
std::string attachment_joint_name(const std::string& name);

// What a rig says about its robot: the URDF, what it attaches, where the root link stands
// in the world, fixed joints placed elsewhere, and the roots of package:// meshes.
struct ModelAssembly {
  std::filesystem::path urdf;
  std::vector<Attachment> attachments;  // in order: a parent may be a link of an earlier one
  Eigen::Isometry3d world_T_root = Eigen::Isometry3d::Identity();
  FixedJointOrigins fixed_joints;       // applied to the union, so an attached URDF's too
  std::vector<std::filesystem::path> package_roots;
};

// The file each link and joint of a composed model came from, for messages.
struct NameSources {
  std::vector<std::filesystem::path> links, joints;  // parallel to RobotModel::links / joints
};

// `part` grafted onto `whole` by a fixed joint (attachment_joint_name) from the link
// `where.parent` (or `whole`'s root for "world": a world pose is taken through
// whole.world_T_root, so set that first). `sources` holds the file of each link and joint
// of `whole` (filled with whole.source_file when empty) and is extended with `part`'s.
// Throws std::invalid_argument starting with where.label for a parent that is no link of
// `whole`, and for a link or joint name that both have, naming the name and both files.
void attach(RobotModel& whole, NameSources& sources, const RobotModel& part, const Attachment& where);

// Loads `assembly.urdf` and every attachment (their meshes too unless `load_meshes` is
// false), places the root and the fixed joints. Throws what load_urdf, attach and
// place_fixed_joints throw.
RobotModel load_model(const ModelAssembly& assembly, bool load_meshes = true);

}  // namespace eyehand::model

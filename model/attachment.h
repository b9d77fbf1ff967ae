// Where a URDF attached to a rig's model goes (model/composition.h puts it there). Apart
// from the model so that the rig's backend interface can carry it without the model.
#pragma once

#include <Eigen/Geometry>

#include <filesystem>
#include <string>

namespace eyehand::model {

struct Attachment {
  std::string name;               // the rig file's key (attach: NAME); names the joint that carries it
  std::string label;              // starts every message about it ("rig.yaml:12: attach.head"); name when empty
  std::filesystem::path urdf;     // the attached URDF
  std::string parent = "world";   // a link of the model or of an earlier attachment, or "world"
  Eigen::Isometry3d parent_T_root = Eigen::Isometry3d::Identity();  // its root link in the parent's frame (m)
};

}  // namespace eyehand::model

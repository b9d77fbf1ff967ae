#include "model/composition.h"

#include <algorithm>
#include <stdexcept>

namespace eyehand::model {

std::string attachment_joint_name(const std::string& name) { return name + "_attach_joint"; }

namespace {

// A few of the model's link names, for a message that says what could have been meant.
std::string some_links(const RobotModel& robot) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(robot.links.size(), 12);
  for (std::size_t i = 0; i < shown; ++i) out += (i ? ", " : "") + robot.links[i].name;
  if (shown < robot.links.size()) out += ", ... (" + std::to_string(robot.links.size()) + " in all)";
  return out;
}

}  // namespace

void attach(RobotModel& whole, NameSources& sources, const RobotModel& part, const Attachment& where) {
  const std::string label = where.label.empty() ? where.name : where.label;
  auto fail = [&](const std::string& what) { throw std::invalid_argument(label + ": " + what); };
  if (where.name.empty()) fail("the attachment has no name");
  if (part.links.empty()) fail(where.urdf.string() + " has no links");
  if (sources.links.empty() && sources.joints.empty()) {
    sources.links.assign(whole.links.size(), whole.source_file);
    sources.joints.assign(whole.joints.size(), whole.source_file);
  }
  if (sources.links.size() != whole.links.size() || sources.joints.size() != whole.joints.size())
    throw std::logic_error("attach: the name sources do not match the model");

  // Where the part's root goes, in the frame of the link it is fixed to.
  int parent_link = whole.root_link;
  Eigen::Isometry3d parent_T_root = where.parent_T_root;
  if (where.parent == "world") {
    parent_T_root = whole.world_T_root.inverse() * where.parent_T_root;
  } else if (whole.has_link(where.parent)) {
    parent_link = whole.link_index(where.parent);
  } else {
    fail("parent '" + where.parent + "' is neither 'world' nor a link of the model (" + some_links(whole) + ")");
  }

  // One name, one thing: a link or joint the part shares with the model so far is refused,
  // naming both files, rather than renamed behind the user's back.
  const std::filesystem::path& file = part.source_file.empty() ? where.urdf : part.source_file;
  for (const Link& l : part.links) {
    if (whole.has_link(l.name))
      fail("link '" + l.name + "' of " + file.string() + " is also a link of " +
           sources.links[whole.link_index(l.name)].string() + " (names must be unique in the composed model)");
  }
  const std::string joint_name = attachment_joint_name(where.name);
  for (const Joint& j : part.joints) {
    if (whole.has_joint(j.name))
      fail("joint '" + j.name + "' of " + file.string() + " is also a joint of " +
           sources.joints[whole.joint_index(j.name)].string() + " (names must be unique in the composed model)");
    if (j.name == joint_name)
      fail("joint '" + j.name + "' of " + file.string() + " has the name of the joint that carries the attachment");
  }
  if (whole.has_joint(joint_name))
    fail("the joint that carries it, '" + joint_name + "', is already a joint of " +
         sources.joints[whole.joint_index(joint_name)].string());

  const int link_offset = static_cast<int>(whole.links.size());
  const int carrier = static_cast<int>(whole.joints.size());
  const int joint_offset = carrier + 1;  // the carrying joint first, then the part's own

  Joint carrier_joint;
  carrier_joint.name = joint_name;
  carrier_joint.type = JointType::kFixed;
  carrier_joint.parent_link = parent_link;
  carrier_joint.child_link = link_offset + part.root_link;
  carrier_joint.origin = parent_T_root;
  whole.joints.push_back(carrier_joint);
  whole.links[parent_link].child_joints.push_back(carrier);
  sources.joints.push_back(file);

  // The part's links and joints after the model's, with their indices shifted; parents
  // still come before children (the part's root after its parent, the part in its own order).
  for (const Link& l : part.links) {
    Link copy = l;
    copy.parent_joint = l.parent_joint < 0 ? carrier : l.parent_joint + joint_offset;
    for (int& j : copy.child_joints) j += joint_offset;
    whole.links.push_back(std::move(copy));
    sources.links.push_back(file);
  }
  for (const Joint& j : part.joints) {
    Joint copy = j;
    copy.parent_link += link_offset;
    copy.child_link += link_offset;
    whole.joints.push_back(std::move(copy));
    sources.joints.push_back(file);
  }
}

RobotModel load_model(const ModelAssembly& assembly, bool load_meshes) {
  ModelLoadOptions options;
  options.package_roots = assembly.package_roots;
  options.load_meshes = load_meshes;
  RobotModel robot = load_urdf(assembly.urdf, options);
  robot.world_T_root = assembly.world_T_root;
  NameSources sources;
  for (const Attachment& a : assembly.attachments) {
    RobotModel part;
    try {
      part = load_urdf(a.urdf, options);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error((a.label.empty() ? a.name : a.label) + ": " + e.what());
    }
    attach(robot, sources, part, a);
  }
  place_fixed_joints(robot, assembly.fixed_joints);
  return robot;
}

}  // namespace eyehand::model

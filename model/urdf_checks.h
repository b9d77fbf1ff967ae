// Structural checks of a URDF document before urdfdom reads it, so that each kind of
// bad input gets a message naming the file and the element (urdfdom's own messages
// go to a console log and often name neither).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace eyehand::model {

// Throws std::runtime_error "<label>: <element>: <what>" for: malformed XML, a root
// element other than <robot>, a link or joint without a name or defined twice, a joint
// without a type or of an unknown or unsupported type (floating, planar), a joint without
// <parent>/<child> or naming an absent link, a revolute or prismatic joint without <limit>
// (or a <limit> without effort/velocity), a link that is the child of two joints, a
// cycle, more than one root link, more than kMaxUrdfLinks links, a <mesh> without
// filename, a numeric attribute that does not hold the expected count of numbers (origin
// xyz, mass value, limit effort...) or whose numbers urdfdom would drop the element for
// (NaN or infinite anywhere; a negative mass, effort, velocity, damping or friction; a
// box, cylinder or sphere size that is not positive).
// Returns the link and joint names in document order.
// Most links a URDF may have: a chain this long loads in seconds (every walk over the
// tree is iterative), and nothing larger is a robot.
inline constexpr std::size_t kMaxUrdfLinks = 100'000;

struct UrdfOutline {
  std::vector<std::string> link_names;
  std::vector<std::string> joint_names;
};
UrdfOutline check_urdf_structure(const std::string& xml, const std::string& label);

}  // namespace eyehand::model

// The Rig's private parts, shared by its source files (rig.cc, rig_stop.cc): what it
// keeps per backend and per component. Not part of the installed API.
#pragma once

#include "rig/rig.h"
#include "rig/backend_thread.h"
#include "rig/bounded_components.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace eyehand::rig {

// One backend and, when it has deadlines, the thread every call into it runs on.
struct Rig::BackendSlot {
  std::string name;
  std::shared_ptr<BackendThread> thread;  // null: called directly (a built-in without deadlines)
  std::shared_ptr<Backend> backend;
  BoundedSimParts sim;  // its clock, target and ground truth behind the thread (thread only)
  bool cut_off = false;  // hung, and its components marked unreachable
};
// Components index their backend's slot; the rig destroys them before the backends.
struct Rig::GroupSlot {
  std::size_t backend = 0;
  std::unique_ptr<JointGroup> group;
};
struct Rig::CameraSlot {
  std::size_t backend = 0;
  std::unique_ptr<StereoCamera> camera;
};
struct Rig::MonoSlot {
  std::size_t backend = 0;
  std::unique_ptr<Camera> camera;
};

struct Rig::ShownGroup {
  std::size_t group = 0;              // index into groups_
  std::vector<std::size_t> joints;    // indices into its spec
  std::vector<std::string> names;
};

}  // namespace eyehand::rig

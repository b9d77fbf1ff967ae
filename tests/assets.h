// The shipped assets the tests run on. EYEHAND_ASSETS_DIR is defined for every test binary
// by tests/CMakeLists.txt.
#pragma once

#include <string>

namespace eyehand::test {

inline const std::string kSimRig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml";          // the default rig
inline const std::string kRigUrdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";  // its robot

}  // namespace eyehand::test

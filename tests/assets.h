// The shipped assets the tests run on. EYEHAND_ASSETS_DIR is defined for every test binary
// by tests/CMakeLists.txt.
#pragma once

#include <string>

namespace eyehand::test {

inline const std::string kSimRig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml";          // the default rig
inline const std::string kCameraNoiseRig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim_camera_noise.yaml";  // with sensor noise
inline const std::string kRigUrdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";  // its robot

// Public robot descriptions nobody here wrote (Debian's dart-doc, tools/deps.txt).
inline const std::string kDartUrdfDir = "/usr/share/doc/dart/data/urdf";
inline const std::string kKr5Urdf = kDartUrdfDir + "/KR5/KR5 sixx R650.urdf";  // KUKA KR5, 6 joints, STL meshes
inline const std::string kWamUrdf = kDartUrdfDir + "/wam/wam.urdf";  // Barrett WAM, package://herb_description meshes
inline const std::string kDrcHuboUrdf = kDartUrdfDir + "/drchubo/drchubo.urdf";  // a humanoid, package:// meshes

}  // namespace eyehand::test

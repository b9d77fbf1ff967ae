# eyehand::model — the robot as a URDF describes it, read once and constant afterwards:
# the model (urdfdom + tinyxml2 checks), package paths, meshes (assimp) and kinematics
# (Eigen: FK, Jacobians, damped-least-squares IK). No physics engine and no renderer:
# hardware rigs, the pointing teacher and `eyehand info` use it without Bullet or EGL.
find_package(tinyxml2 CONFIG REQUIRED)  # pre-parses URDF XML for precise error messages

add_library(eyehand_model
  robot_model.cc
  package_path.cc
  input_file.cc
  urdf_checks.cc
  urdf_loader.cc
  composition.cc
  mesh.cc
  kinematics.cc)
add_library(eyehand::model ALIAS eyehand_model)
target_include_directories(eyehand_model PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_model
  PUBLIC eyehand::core Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model assimp::assimp tinyxml2::tinyxml2 eyehand::warnings)
# urdfdom reports why it rejects a file through console_bridge; capture it for our message.
find_library(EYEHAND_CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
find_path(EYEHAND_CONSOLE_BRIDGE_INCLUDE console_bridge/console.h REQUIRED)
target_link_libraries(eyehand_model PRIVATE ${EYEHAND_CONSOLE_BRIDGE_LIBRARY})
target_compile_definitions(eyehand_model PRIVATE EYEHAND_HAVE_CONSOLE_BRIDGE)

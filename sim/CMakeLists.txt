# eyehand::sim — URDF model, mesh loading, kinematics, Bullet physics.
# The renderer is its own target in sim/render (eyehand::render).
find_package(tinyxml2 CONFIG REQUIRED)  # pre-parses URDF XML for precise error messages

add_library(eyehand_sim
  robot_model.cc
  package_path.cc
  urdf_checks.cc
  urdf_loader.cc
  mesh.cc
  kinematics.cc
  physics_options.cc
  physics_world.cc)
add_library(eyehand::sim ALIAS eyehand_sim)
target_include_directories(eyehand_sim PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_sim
  PUBLIC Eigen3::Eigen eyehand::bullet
  PRIVATE urdfdom::urdfdom_model assimp::assimp tinyxml2::tinyxml2 eyehand::warnings)
# urdfdom reports why it rejects a file through console_bridge; capture it for our message.
find_library(EYEHAND_CONSOLE_BRIDGE_LIBRARY console_bridge)
find_path(EYEHAND_CONSOLE_BRIDGE_INCLUDE console_bridge/console.h)
if(EYEHAND_CONSOLE_BRIDGE_LIBRARY AND EYEHAND_CONSOLE_BRIDGE_INCLUDE)
  target_link_libraries(eyehand_sim PRIVATE ${EYEHAND_CONSOLE_BRIDGE_LIBRARY})
  target_compile_definitions(eyehand_sim PRIVATE EYEHAND_HAVE_CONSOLE_BRIDGE)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

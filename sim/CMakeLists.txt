# eyehand::sim — the robot as a Bullet plant (physics_world.h) and the controllers that
# drive it (position_servo.h), built from an eyehand::model RobotModel. Bullet stays
# PRIVATE: no public header of ours includes it. The renderer is sim/render.
add_library(eyehand_sim
  bullet_scene.cc
  physics_options.cc
  physics_world.cc
  position_servo.cc)
add_library(eyehand::sim ALIAS eyehand_sim)
target_include_directories(eyehand_sim PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_sim
  PUBLIC eyehand::model Eigen3::Eigen
  PRIVATE eyehand::bullet eyehand::warnings)

add_subdirectory(render)

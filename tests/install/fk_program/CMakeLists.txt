# Built out of tree against an installed eyehand: the robot model alone.
cmake_minimum_required(VERSION 3.25)
project(eyehand_fk_example LANGUAGES CXX)
find_package(eyehand 0.1 CONFIG REQUIRED)

# The robot model needs no physics engine and no renderer: its link interface must not
# name Bullet, EGL or assimp (nor urdfdom, a private detail), and neither may rig_api's.
foreach(target eyehand::model eyehand::rig_api)
  get_target_property(libs ${target} INTERFACE_LINK_LIBRARIES)
  message(STATUS "${target} INTERFACE_LINK_LIBRARIES: ${libs}")
  foreach(lib ${libs})
    if(lib MATCHES "[Bb]ullet|EGL|OpenGL|assimp|urdfdom")
      message(FATAL_ERROR "${target} exports ${lib} in its link interface")
    endif()
  endforeach()
endforeach()

add_executable(fk_example fk_example.cc)
target_compile_features(fk_example PRIVATE cxx_std_20)
target_link_libraries(fk_example PRIVATE eyehand::model)

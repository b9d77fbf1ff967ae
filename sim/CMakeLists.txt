# eyehand::sim — URDF model, mesh loading, kinematics, Bullet physics.
# The renderer is its own target in sim/render (eyehand::render).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

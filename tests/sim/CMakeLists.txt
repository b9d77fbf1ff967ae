# Tests of eyehand::sim. The renderer's tests are in render/.
if(TARGET eyehand::sim)
  eyehand_add_test(sim_urdf_loader_test SOURCES urdf_loader_test.cc LIBS eyehand::sim LABELS sim)
  eyehand_add_test(sim_mesh_test SOURCES mesh_test.cc LIBS eyehand::sim LABELS sim)
  eyehand_add_test(sim_kinematics_test SOURCES kinematics_test.cc LIBS eyehand::sim LABELS sim)
  eyehand_add_test(sim_physics_world_test SOURCES physics_world_test.cc LIBS eyehand::sim LABELS sim)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

# eyehand::rig — the one interface every protocol drives: capability interfaces
# (joint groups, stereo camera, mono camera, simulated clock, target placer, ground truth), the
# rig and its YAML description, the plugin loader, and the built-in backends
# (mock, replay, record). The sim backend is eyehand::sim_backend (backends/sim).

# The part a plugin needs too: interfaces, statuses, lifecycle, YAML parameters.
# Static and position-independent, so an out-of-process plugin links its own copy.
add_library(eyehand_rig_api STATIC
  status.cc stamp.cc seed.cc lifecycle.cc joint_group.cc camera.cc stereo_camera.cc params.cc backend.cc observation.cc)
add_library(eyehand::rig_api ALIAS eyehand_rig_api)
target_include_directories(eyehand_rig_api PUBLIC ${EYEHAND_SOURCE_DIR} ${EYEHAND_GENERATED_DIR})

include(${EYEHAND_SOURCE_DIR}/cmake/rig_fingerprint.cmake)
eyehand_rig_fingerprint_header(${EYEHAND_GENERATED_DIR})
target_link_libraries(eyehand_rig_api PUBLIC eyehand::core yaml-cpp opencv_core Eigen3::Eigen PRIVATE eyehand::warnings)
set_target_properties(eyehand_rig_api PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The mock backend, linked into eyehand_rig and into the mock plugin.
add_library(eyehand_rig_mock STATIC
  backends/mock/mock_backend.cc backends/mock/mock_joint_group.cc
  backends/mock/mock_stereo_camera.cc backends/mock/mock_world.cc)
target_link_libraries(eyehand_rig_mock PUBLIC eyehand_rig_api opencv_imgproc PRIVATE eyehand::warnings)
set_target_properties(eyehand_rig_mock PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Serial devices: the port layer, the PTU and Dynamixel backends, their emulators.
add_subdirectory(serial)
add_subdirectory(backends/ptu)
add_subdirectory(backends/dynamixel)
add_subdirectory(backends/camera)
add_subdirectory(emulators)
add_subdirectory(bringup)

add_library(eyehand_rig
  rig.cc rig_stop.cc rig_config.cc experiment_roles.cc scene_config.cc backend_contexts.cc step_limit.cc backend_thread.cc bounded_components.cc rig_time.cc load.cc backend_registry.cc plugin_loader.cc plugin_elf.cc recording.cc output_folder.cc
  backends/replay/replay_backend.cc backends/camera/camera_module_loader.cc)
add_library(eyehand::rig ALIAS eyehand_rig)
target_include_directories(eyehand_rig PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_rig
  PUBLIC eyehand_rig_api eyehand_rig_mock eyehand::model
  PRIVATE eyehand_rig_ptu eyehand_rig_dynamixel eyehand::image_files nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} eyehand::warnings)
add_dependencies(eyehand_rig eyehand_opencv_camera)  # loaded by camera_module_loader.cc
target_compile_definitions(eyehand_rig PRIVATE EYEHAND_RIG_VERSION="${PROJECT_VERSION}")
eyehand_rig_state_yaml_cpp(eyehand_rig)  # the program's side of the plugin fingerprint (plugin_loader.cc)

# The sim backend (Bullet + EGL) is a library of its own: a rig that drives only
# hardware links neither. It registers itself with the backend registry when linked.
add_subdirectory(backends/sim)
add_subdirectory(plugins/mock_plugin)
add_subdirectory(contract)

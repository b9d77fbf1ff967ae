# eyehand::rig — the one interface every protocol drives: capability interfaces
# (joint groups, stereo camera, simulated clock, target placer, ground truth), the
# rig and its YAML description, the plugin loader, and the built-in backends
# (mock, replay, record). The sim backend is eyehand::sim_backend (backends/sim).

# The part a plugin needs too: interfaces, statuses, lifecycle, YAML parameters.
# Static and position-independent, so an out-of-process plugin links its own copy.
add_library(eyehand_rig_api STATIC
  status.cc stamp.cc seed.cc lifecycle.cc joint_group.cc stereo_camera.cc params.cc backend.cc observation.cc)
add_library(eyehand::rig_api ALIAS eyehand_rig_api)
target_include_directories(eyehand_rig_api PUBLIC ${EYEHAND_SOURCE_DIR} ${EYEHAND_GENERATED_DIR})

# The build fingerprint's interface part (rig/plugin_api.h): a hash over the headers
# whose types cross the plugin boundary, recomputed whenever one of them changes.
set(EYEHAND_RIG_INTERFACE_HEADERS
  plugin_api.h backend.h joint_group.h stereo_camera.h lifecycle.h status.h stamp.h params.h observation.h
  sim_clock.h target_placer.h ground_truth.h)
set(digests "")
foreach(header ${EYEHAND_RIG_INTERFACE_HEADERS})
  file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/${header} digest)
  string(APPEND digests "${header} ${digest}\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${header})
endforeach()
string(SHA256 EYEHAND_RIG_INTERFACE_SHA256 "${digests}")
list(JOIN EYEHAND_RIG_INTERFACE_HEADERS ", " EYEHAND_RIG_INTERFACE_HEADER_NAMES)
configure_file(build_fingerprint.h.in ${EYEHAND_GENERATED_DIR}/rig/build_fingerprint.h @ONLY)
target_link_libraries(eyehand_rig_api PUBLIC yaml-cpp opencv_core Eigen3::Eigen PRIVATE eyehand::warnings)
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
add_subdirectory(emulators)

add_library(eyehand_rig
  rig.cc rig_config.cc step_limit.cc load.cc backend_registry.cc plugin_loader.cc recording.cc atomic_file.cc output_folder.cc
  backends/replay/replay_backend.cc)
add_library(eyehand::rig ALIAS eyehand_rig)
target_include_directories(eyehand_rig PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_rig
  PUBLIC eyehand_rig_api eyehand_rig_mock eyehand::model
  PRIVATE eyehand_rig_ptu eyehand_rig_dynamixel nlohmann_json::nlohmann_json opencv_imgcodecs ${CMAKE_DL_LIBS} eyehand::warnings)
target_compile_definitions(eyehand_rig PRIVATE EYEHAND_RIG_VERSION="${PROJECT_VERSION}")

# The sim backend (Bullet + EGL) is a library of its own: a rig that drives only
# hardware links neither. It registers itself with the backend registry when linked.
add_subdirectory(backends/sim)
add_subdirectory(plugins/mock_plugin)

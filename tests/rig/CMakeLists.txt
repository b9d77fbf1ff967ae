# Tests of eyehand::rig. The capability suites run against every backend: mock, the
# plugin-loaded mock, replay, and sim.
# Plugins that must fail to load, in a folder of their own.
set(EYEHAND_BAD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/rig_bad_plugins)
foreach(bad no_entry_point wrong_abi wrong_fingerprint unstated_yaml_cpp)
  add_library(eyehand_${bad}_plugin MODULE bad_plugins/${bad}.cc)
  target_link_libraries(eyehand_${bad}_plugin PRIVATE eyehand_rig_api)
  set_target_properties(eyehand_${bad}_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${EYEHAND_BAD_PLUGIN_DIR} PREFIX "lib")
  if(NOT bad STREQUAL "unstated_yaml_cpp")  # built as a plain library would be, without eyehand_rig_plugin()
    eyehand_rig_state_yaml_cpp(eyehand_${bad}_plugin)
  endif()
endforeach()

# A plugin whose step() stops returning, for the rig's step deadline (step_deadline_test.cc).
set(EYEHAND_STUCK_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/rig_stuck_plugins)
add_library(eyehand_stuck_plugin MODULE stuck_plugin/stuck_plugin.cc)
target_link_libraries(eyehand_stuck_plugin PRIVATE eyehand_rig_mock)
set_target_properties(eyehand_stuck_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${EYEHAND_STUCK_PLUGIN_DIR})
eyehand_rig_plugin(eyehand_stuck_plugin stuck)

set(EYEHAND_RIG_TESTS foreign_robot mono_camera rig_file_reference step_deadline edit_distance capabilities config mock_faults record_replay recording_csv recording_manifest output_files plugin rig_model joint_history step_limit lifecycle camera_check device_clock opencv_camera rig_placement)
list(TRANSFORM EYEHAND_RIG_TESTS APPEND _test.cc)
eyehand_add_test(rig_tests SOURCES ${EYEHAND_RIG_TESTS} LIBS eyehand::rig eyehand::sim_backend eyehand::rig_emulators LABELS rig)
target_include_directories(rig_tests PRIVATE ${EYEHAND_SOURCE_DIR})
# A process of its own: it lowers the file size limit (RLIMIT_FSIZE) to fail the recorder's writes.
eyehand_add_test(rig_write_error_tests SOURCES recording_write_errors_test.cc LIBS eyehand::rig LABELS rig)
target_include_directories(rig_write_error_tests PRIVATE ${EYEHAND_SOURCE_DIR})
target_link_libraries(rig_tests PRIVATE opencv_imgcodecs opencv_videoio nlohmann_json::nlohmann_json)
target_compile_definitions(rig_tests PRIVATE
  EYEHAND_PLUGIN_DIR="$<TARGET_FILE_DIR:eyehand_mock_plugin>"
  EYEHAND_BAD_PLUGIN_DIR="${EYEHAND_BAD_PLUGIN_DIR}"
  EYEHAND_STUCK_PLUGIN_DIR="${EYEHAND_STUCK_PLUGIN_DIR}"
  EYEHAND_YAML_CPP_INCLUDE_DIRS="$<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>")
add_dependencies(rig_tests eyehand_mock_plugin eyehand_no_entry_point_plugin eyehand_wrong_abi_plugin eyehand_wrong_fingerprint_plugin
  eyehand_unstated_yaml_cpp_plugin eyehand_stuck_plugin)

eyehand_add_benchmark(bench_rig SOURCES rig_bench.cc LIBS eyehand::rig eyehand::sim_backend eyehand::render eyehand::model)
if(TARGET bench_rig)
  target_include_directories(bench_rig PRIVATE ${EYEHAND_SOURCE_DIR})
endif()

add_subdirectory(devices)

# Tests of eyehand::rig. The capability suites run against every backend that is
# built: mock, the plugin-loaded mock, replay, and sim when the simulator exists.
if(NOT TARGET eyehand_rig)
  return()
endif()

# Plugins that must fail to load, in a folder of their own.
set(EYEHAND_BAD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/rig_bad_plugins)
foreach(bad no_entry_point wrong_abi)
  add_library(eyehand_${bad}_plugin MODULE bad_plugins/${bad}.cc)
  target_link_libraries(eyehand_${bad}_plugin PRIVATE eyehand_rig_api)
  set_target_properties(eyehand_${bad}_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${EYEHAND_BAD_PLUGIN_DIR} PREFIX "lib")
endforeach()

set(EYEHAND_RIG_TESTS capabilities config mock_faults record_replay plugin dump joint_history)
foreach(name ${EYEHAND_RIG_TESTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.cc)
    eyehand_add_test(rig_${name}_test SOURCES ${name}_test.cc LIBS eyehand::rig eyehand::rig_emulators LABELS rig)
    target_include_directories(rig_${name}_test PRIVATE ${EYEHAND_SOURCE_DIR})
    target_link_libraries(rig_${name}_test PRIVATE opencv_imgcodecs nlohmann_json::nlohmann_json)
    target_compile_definitions(rig_${name}_test PRIVATE
      EYEHAND_PLUGIN_DIR="$<TARGET_FILE_DIR:eyehand_mock_plugin>"
      EYEHAND_BAD_PLUGIN_DIR="${EYEHAND_BAD_PLUGIN_DIR}")
    add_dependencies(rig_${name}_test eyehand_mock_plugin eyehand_no_entry_point_plugin eyehand_wrong_abi_plugin)
  endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rig_bench.cc)
  eyehand_add_benchmark(bench_rig SOURCES rig_bench.cc LIBS eyehand::rig)
  target_include_directories(bench_rig PRIVATE ${EYEHAND_SOURCE_DIR})
endif()

add_subdirectory(devices)

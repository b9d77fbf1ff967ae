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

# A plugin that stops returning in a chosen entry point and counts every call, for the
# rig's deadlines (step_deadline_test.cc). Built as eyehand_rig_plugin() builds a plugin,
# with a version script that exports its counters too.
set(EYEHAND_STUCK_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/rig_stuck_plugins)
add_library(eyehand_stuck_plugin MODULE stuck_plugin/stuck_plugin.cc)
target_link_libraries(eyehand_stuck_plugin PRIVATE eyehand_rig_mock)
set_target_properties(eyehand_stuck_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${EYEHAND_STUCK_PLUGIN_DIR}
  PREFIX "lib" OUTPUT_NAME "eyehand_stuck_plugin" SUFFIX ".so" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(eyehand_stuck_plugin PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/stuck_plugin/exports.map")
set_property(TARGET eyehand_stuck_plugin APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/stuck_plugin/exports.map")
eyehand_rig_state_yaml_cpp(eyehand_stuck_plugin)

# One tiny plugin built unlike the program, for the fingerprint (plugin_test.cc): with
# -mavx2 (Eigen aligns to 32 bytes), with -D_GLIBCXX_DEBUG (other std containers), with
# -fsanitize=address, and with clang against the same libstdc++ and headers (nothing laid
# out differently).
set(EYEHAND_ABI_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/rig_abi_plugins)
foreach(variant avx2 glibcxx_debug asan)
  add_library(eyehand_abi_${variant}_plugin MODULE abi_plugins/abi_probe.cc)
  target_link_libraries(eyehand_abi_${variant}_plugin PRIVATE eyehand_rig_api)
  set_target_properties(eyehand_abi_${variant}_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${EYEHAND_ABI_PLUGIN_DIR})
  target_compile_definitions(eyehand_abi_${variant}_plugin PRIVATE EYEHAND_ABI_PROBE_NAME="abi_${variant}")
  eyehand_rig_plugin(eyehand_abi_${variant}_plugin abi_${variant})
endforeach()
target_compile_options(eyehand_abi_avx2_plugin PRIVATE -mavx2)
target_compile_definitions(eyehand_abi_glibcxx_debug_plugin PRIVATE _GLIBCXX_DEBUG)
# Needs libasan: in a program without it, loading would end the process.
target_compile_options(eyehand_abi_asan_plugin PRIVATE -fsanitize=address)
target_link_options(eyehand_abi_asan_plugin PRIVATE -fsanitize=address)
# clang-14 (tools/deps.txt) is not the project's compiler: a command of its own, with the
# include directories, definitions and link of eyehand_rig_plugin(). Without the sanitizer
# flags: an instrumented rig_api it links finds its runtime in the (instrumented) program.
find_program(EYEHAND_CLANG14 clang++-14)
if(EYEHAND_CLANG14)
  eyehand_rig_yaml_cpp_fingerprint(yaml_cpp_fingerprint)
  set(clang_plugin ${EYEHAND_ABI_PLUGIN_DIR}/libeyehand_abi_clang_plugin.so)
  set(include_flags "")
  foreach(target eyehand_rig_api yaml-cpp opencv_core Eigen3::Eigen)
    list(APPEND include_flags "-I$<JOIN:$<TARGET_PROPERTY:${target},INTERFACE_INCLUDE_DIRECTORIES>,$<SEMICOLON>-I>")
  endforeach()
  add_custom_command(OUTPUT ${clang_plugin}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${EYEHAND_ABI_PLUGIN_DIR}
    COMMAND ${EYEHAND_CLANG14} -std=c++20 -O1 -fPIC -shared -fvisibility=hidden -fvisibility-inlines-hidden
            ${include_flags} "-DEYEHAND_RIG_YAML_CPP=\"${yaml_cpp_fingerprint}\"" "-DEYEHAND_ABI_PROBE_NAME=\"abi_clang\""
            ${CMAKE_CURRENT_SOURCE_DIR}/abi_plugins/abi_probe.cc -o ${clang_plugin}
            "-Wl,--version-script=${EYEHAND_RIG_PLUGIN_EXPORTS}" $<TARGET_FILE:eyehand_rig_api> -lyaml-cpp -lopencv_core
    DEPENDS abi_plugins/abi_probe.cc eyehand_rig_api ${EYEHAND_RIG_PLUGIN_EXPORTS}
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "Building the ABI probe plugin with clang-14")
  add_custom_target(eyehand_abi_clang_plugin DEPENDS ${clang_plugin})
else()
  message(WARNING "clang++-14 not found (tools/deps.txt): the clang ABI test will fail")
  add_custom_target(eyehand_abi_clang_plugin)
endif()

# A vendor's arm with planted bugs, for the contract kit (contract_kit_test.cc).
set(EYEHAND_CONTRACT_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/rig_contract_plugins)
add_library(eyehand_buggy_plugin MODULE contract_kit/buggy_plugin.cc)
target_link_libraries(eyehand_buggy_plugin PRIVATE eyehand_rig_api)
set_target_properties(eyehand_buggy_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${EYEHAND_CONTRACT_PLUGIN_DIR})
eyehand_rig_plugin(eyehand_buggy_plugin buggy)

set(EYEHAND_RIG_TESTS bad_input foreign_robot composed_model mono_camera rig_file_reference step_deadline edit_distance capabilities config mock_faults record_replay recording_csv recording_manifest output_files plugin rig_model joint_history step_limit lifecycle camera_check device_clock opencv_camera opencv_camera_streams rig_placement world_rig gripper_grasp contract_kit command_modes)
list(TRANSFORM EYEHAND_RIG_TESTS APPEND _test.cc)
eyehand_add_test(rig_tests SOURCES ${EYEHAND_RIG_TESTS} LIBS eyehand::rig eyehand::contract eyehand::sim_backend eyehand::rig_emulators LABELS rig)
target_include_directories(rig_tests PRIVATE ${EYEHAND_SOURCE_DIR})
# A process of its own: it lowers the file size limit (RLIMIT_FSIZE) to fail the recorder's writes.
eyehand_add_test(rig_write_error_tests SOURCES recording_write_errors_test.cc LIBS eyehand::rig LABELS rig)
target_include_directories(rig_write_error_tests PRIVATE ${EYEHAND_SOURCE_DIR})
target_link_libraries(rig_tests PRIVATE eyehand_rig_camera eyehand::image_files opencv_imgcodecs opencv_videoio nlohmann_json::nlohmann_json)
target_compile_definitions(rig_tests PRIVATE
  EYEHAND_PLUGIN_DIR="$<TARGET_FILE_DIR:eyehand_mock_plugin>"
  EYEHAND_BAD_PLUGIN_DIR="${EYEHAND_BAD_PLUGIN_DIR}"
  EYEHAND_STUCK_PLUGIN_DIR="${EYEHAND_STUCK_PLUGIN_DIR}"
  EYEHAND_ABI_PLUGIN_DIR="${EYEHAND_ABI_PLUGIN_DIR}"
  EYEHAND_CONTRACT_PLUGIN_DIR="${EYEHAND_CONTRACT_PLUGIN_DIR}"
  EYEHAND_YAML_CPP_INCLUDE_DIRS="$<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>")
add_dependencies(rig_tests eyehand_mock_plugin eyehand_no_entry_point_plugin eyehand_wrong_abi_plugin eyehand_wrong_fingerprint_plugin
  eyehand_unstated_yaml_cpp_plugin eyehand_stuck_plugin eyehand_abi_avx2_plugin eyehand_abi_glibcxx_debug_plugin eyehand_abi_asan_plugin
  eyehand_abi_clang_plugin eyehand_buggy_plugin)

eyehand_add_benchmark(bench_rig SOURCES rig_bench.cc LIBS eyehand::rig eyehand::sim_backend eyehand::render eyehand::model)
if(TARGET bench_rig)
  target_include_directories(bench_rig PRIVATE ${EYEHAND_SOURCE_DIR})
endif()

add_subdirectory(devices)

# The tests of tests/protocols/<name>_test.cc, one binary (protocols_tests); they drive the
# simulated rig.
eyehand_add_folder_tests(PREFIX protocols LIBS eyehand::protocols eyehand::sim_backend LABELS protocols)
# The dump test runs the rig test cases, the plugin-loaded mock among them.
target_include_directories(protocols_tests PRIVATE ${EYEHAND_SOURCE_DIR})
target_link_libraries(protocols_tests PRIVATE opencv_imgcodecs)
target_compile_definitions(protocols_tests PRIVATE EYEHAND_PLUGIN_DIR="$<TARGET_FILE_DIR:eyehand_mock_plugin>")
add_dependencies(protocols_tests eyehand_mock_plugin)
# bench_soak counts the EGL contexts and displays alive by defining EGL's entry points itself
# (soak_bench.cc): its symbols are exported, so the renderer's calls bind to them.
if(TARGET bench_soak)
  set_target_properties(bench_soak PROPERTIES ENABLE_EXPORTS ON)
  target_link_libraries(bench_soak PRIVATE OpenGL::EGL ${CMAKE_DL_LIBS})
endif()

# One test binary per tests/protocols/<name>_test.cc; they drive the simulated rig.
eyehand_add_folder_tests(PREFIX protocols LIBS eyehand::protocols eyehand::sim_backend LABELS protocols)
# The dump test runs the rig test cases, the plugin-loaded mock among them.
target_include_directories(protocols_dump_test PRIVATE ${EYEHAND_SOURCE_DIR})
target_link_libraries(protocols_dump_test PRIVATE opencv_imgcodecs)
target_compile_definitions(protocols_dump_test PRIVATE EYEHAND_PLUGIN_DIR="$<TARGET_FILE_DIR:eyehand_mock_plugin>")
add_dependencies(protocols_dump_test eyehand_mock_plugin)

# The mock backend as an out-of-tree style plugin: backend name "loaded_mock", file
# build/lib/libeyehand_loaded_mock_plugin.so. The example in docs/plugins.md, "Writing a rig
# backend plugin".
add_library(eyehand_mock_plugin MODULE mock_plugin.cc)
target_link_libraries(eyehand_mock_plugin PRIVATE eyehand_rig_mock eyehand::warnings)
set_target_properties(eyehand_mock_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
eyehand_rig_plugin(eyehand_mock_plugin loaded_mock)

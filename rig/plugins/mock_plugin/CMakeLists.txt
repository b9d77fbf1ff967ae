# The mock backend as an out-of-tree style plugin: libeyehand_mock_plugin.so in
# build/lib, backend name "mock_plugin". The example in README.md, "Writing a rig backend plugin".
add_library(eyehand_mock_plugin MODULE mock_plugin.cc)
target_link_libraries(eyehand_mock_plugin PRIVATE eyehand_rig_mock eyehand::warnings)
set_target_properties(eyehand_mock_plugin PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  PREFIX "lib"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# A backend plugin built out of tree against an installed eyehand: only eyehand::rig_api.
cmake_minimum_required(VERSION 3.25)
project(eyehand_example_plugin LANGUAGES CXX)
find_package(eyehand 0.1 CONFIG REQUIRED)

# The loader looks for libeyehand_*_plugin.so.
add_library(eyehand_example_plugin MODULE example_plugin.cc)
target_compile_features(eyehand_example_plugin PRIVATE cxx_std_20)
target_link_libraries(eyehand_example_plugin PRIVATE eyehand::rig_api)
set_target_properties(eyehand_example_plugin PROPERTIES
  PREFIX "lib" POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

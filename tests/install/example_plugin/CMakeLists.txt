# A backend plugin built out of tree against an installed eyehand: only eyehand::rig_api.
cmake_minimum_required(VERSION 3.25)
project(eyehand_example_plugin LANGUAGES CXX)
find_package(eyehand 0.1 CONFIG REQUIRED)

# Backend "example_hold": the loader opens libeyehand_example_hold_plugin.so for it.
add_library(example_plugin MODULE example_plugin.cc)
target_compile_features(example_plugin PRIVATE cxx_std_20)
target_link_libraries(example_plugin PRIVATE eyehand::rig_api)
eyehand_rig_plugin(example_plugin example_hold)

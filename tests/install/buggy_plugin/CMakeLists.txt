# The contract kit's planted-bug plugin (tests/rig/contract_kit/buggy_plugin.cc) built out
# of tree against an installed eyehand, as a vendor's plugin is: the install test runs the
# installed `eyehand contract` on each of its bugs.
cmake_minimum_required(VERSION 3.25)
project(eyehand_buggy_plugin LANGUAGES CXX)
find_package(eyehand 0.1 CONFIG REQUIRED)

add_library(buggy_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/../../rig/contract_kit/buggy_plugin.cc)
target_compile_features(buggy_plugin PRIVATE cxx_std_20)
target_link_libraries(buggy_plugin PRIVATE eyehand::rig_api)
eyehand_rig_plugin(buggy_plugin buggy)

# Built out of tree against an installed eyehand: a program that drives the simulated rig.
# eyehand::sim_backend is an object library, so its self-registration is linked in.
cmake_minimum_required(VERSION 3.25)
project(eyehand_sim_example LANGUAGES CXX)
find_package(eyehand 0.1 CONFIG REQUIRED)

add_executable(sim_example sim_example.cc)
target_compile_features(sim_example PRIVATE cxx_std_20)
target_link_libraries(sim_example PRIVATE eyehand::sim_backend eyehand::rig)

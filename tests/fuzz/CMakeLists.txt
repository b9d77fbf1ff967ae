# libFuzzer targets for eyehand's parsers of outside input: a CMake project of its own, because
# libFuzzer needs clang (-fsanitize=fuzzer) while eyehand builds with the default compiler.
# The main build builds it with clang++ (tests/CMakeLists.txt) and ctest runs a short smoke
# campaign of each target; README.md here says how to run a long one.
#
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14
#   cmake --build build-fuzz && ctest --test-dir build-fuzz
cmake_minimum_required(VERSION 3.25)
project(eyehand_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Unity builds, as the main tree has them (its CMakeLists.txt says why): the instrumented
# compiles here are a third of a cold Release build, most of it the same headers parsed again
# for each source. Each library's sources are compiled in batches of 8.
set(CMAKE_UNITY_BUILD ON)
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
check_cxx_source_compiles([[
  #include <cstddef>
  #include <cstdint>
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] EYEHAND_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT EYEHAND_HAVE_LIBFUZZER)
  message(FATAL_ERROR "${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer: configure with clang, e.g. "
                      "-DCMAKE_CXX_COMPILER=clang++-14 (Debian packages clang-14 and libclang-rt-14-dev)")
endif()

set(EYEHAND_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../..)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)
# rig/plugin_api.h includes the generated build fingerprint: made here as the main build does.
include(${EYEHAND_SOURCE_DIR}/cmake/rig_fingerprint.cmake)
eyehand_rig_fingerprint_header(${CMAKE_CURRENT_BINARY_DIR}/generated)
include(${EYEHAND_SOURCE_DIR}/cmake/rig_plugin.cmake)  # eyehand_rig_state_yaml_cpp
find_library(EYEHAND_CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)

# Everything is instrumented (coverage for the fuzzer, ASan, UBSan); undefined behaviour aborts
# instead of printing and going on, so that the fuzzer counts it as a crash.
set(EYEHAND_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# eyehand_fuzz_library(name SOURCES ... LIBS ...): eyehand sources (paths relative to the source
# root) compiled once, instrumented, into a static library the fuzz targets link. Each area gets
# only the sources its parsers need, so the fuzz build stays a small part of the tree.
function(eyehand_fuzz_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PRIVATE_LIBS;OPTIONS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${EYEHAND_SOURCE_DIR}/)
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${EYEHAND_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_compile_options(${name} PUBLIC ${EYEHAND_FUZZ_SANITIZERS} PRIVATE -fsanitize=fuzzer-no-link ${ARG_OPTIONS})
  target_link_options(${name} PUBLIC ${EYEHAND_FUZZ_SANITIZERS})
  target_link_libraries(${name} PUBLIC ${ARG_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
endfunction()

# Floor 0: the atomic writer, the module loader and the pinhole intrinsics (model/core).
eyehand_fuzz_library(eyehand_fuzz_core SOURCES model/core/atomic_file.cc model/core/module_library.cc model/core/pinhole.cc
  LIBS Eigen3::Eigen ${CMAKE_DL_LIBS})
target_compile_definitions(eyehand_fuzz_core PRIVATE EYEHAND_INSTALL_MODULE_DIR="/nonexistent")
# Image files with their codecs linked in (EYEHAND_LINKED_MODULES: the loaders call the
# modules' entries directly, so the fuzzed readers decode through instrumented callers).
eyehand_fuzz_library(eyehand_fuzz_image_files SOURCES model/image_files/image_files.cc model/image_files/image_codecs_module.cc
  LIBS eyehand_fuzz_core opencv_core opencv_imgcodecs OPTIONS -DEYEHAND_LINKED_MODULES)

# The saved-network loader and what it needs from eyehand::learner (Eigen and SLEEF only).
eyehand_fuzz_library(eyehand_fuzz_learner
  SOURCES learner/hebbian_io.cc learner/hebbian_network.cc learner/invariant.cc learner/linear_scaler.cc
          learner/neuron_allocation.cc learner/population_code.cc learner/portable_math.cc
  LIBS eyehand_fuzz_core Eigen3::Eigen PRIVATE_LIBS PkgConfig::SLEEF OPTIONS -ffp-contract=off)

# The robot model: URDF checks, urdfdom, conversion, kinematics (meshes are never read: the
# URDF target resolves mesh paths only).
eyehand_fuzz_library(eyehand_fuzz_model
  SOURCES model/input_file.cc model/robot_model.cc model/package_path.cc model/urdf_checks.cc model/urdf_loader.cc
          model/mesh.cc model/kinematics.cc
  LIBS Eigen3::Eigen PRIVATE_LIBS urdfdom::urdfdom_model tinyxml2::tinyxml2 assimp::assimp ${EYEHAND_CONSOLE_BRIDGE_LIBRARY})
target_compile_definitions(eyehand_fuzz_model PRIVATE EYEHAND_HAVE_CONSOLE_BRIDGE)

# The device reply parsers, each on its own (no serial port, no thread).
eyehand_fuzz_library(eyehand_fuzz_ptu_protocol SOURCES rig/backends/ptu/ptu_protocol.cc)
eyehand_fuzz_library(eyehand_fuzz_dynamixel_protocol SOURCES rig/backends/dynamixel/dynamixel_protocol.cc)

# eyehand::rig without the rig itself and the sim backend: rig descriptions, the backend
# registry with the built-in backends (their parameter checks; devices are opened only by
# configure, which the fuzz targets call for the mock alone), recordings.
eyehand_fuzz_library(eyehand_fuzz_rig
  SOURCES model/input_file.cc rig/status.cc rig/stamp.cc rig/seed.cc rig/lifecycle.cc rig/joint_group.cc rig/camera.cc rig/params.cc
          rig/backend.cc rig/observation.cc rig/rig_config.cc rig/experiment_roles.cc rig/scene_config.cc rig/backend_contexts.cc rig/backend_registry.cc rig/plugin_loader.cc rig/plugin_elf.cc
          rig/recording.cc rig/backends/replay/replay_backend.cc
          rig/backends/mock/mock_backend.cc rig/backends/mock/mock_joint_group.cc
          rig/backends/mock/mock_stereo_camera.cc rig/backends/mock/mock_world.cc
          rig/backends/ptu/ptu_session.cc rig/backends/ptu/ptu_backend.cc
          rig/backends/dynamixel/dynamixel_bus.cc rig/backends/dynamixel/dynamixel_backend.cc
          rig/backends/camera/stereo_calibration.cc rig/backends/camera/frame_stamps.cc rig/backends/camera/frame_timing.cc
          rig/backends/camera/capture_stream.cc rig/backends/camera/camera_streams.cc rig/backends/camera/opencv_stereo_camera.cc
          rig/backends/camera/opencv_mono_camera.cc rig/backends/camera/opencv_camera_backend.cc
          rig/backends/camera/camera_module.cc rig/backends/camera/camera_module_loader.cc
          rig/serial/serial_port.cc
  LIBS eyehand_fuzz_core eyehand_fuzz_image_files eyehand_fuzz_ptu_protocol eyehand_fuzz_dynamixel_protocol yaml-cpp opencv_core
       opencv_imgproc opencv_videoio opencv_calib3d Eigen3::Eigen Threads::Threads
  PRIVATE_LIBS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
  OPTIONS -DEYEHAND_LINKED_MODULES)
eyehand_rig_state_yaml_cpp(eyehand_fuzz_rig)  # plugin_loader.cc states the program's fingerprint
target_compile_definitions(eyehand_fuzz_rig PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)

# Sweep plans: the plan reader and the experiments it checks settings against.
eyehand_fuzz_library(eyehand_fuzz_sweep SOURCES tools/sweep/plan.cc tools/sweep/experiments.cc rig/params.cc model/input_file.cc
  LIBS yaml-cpp Eigen3::Eigen)
# The sweep folder's own files: sweep.json and each point's status.json.
eyehand_fuzz_library(eyehand_fuzz_sweep_files SOURCES tools/sweep/points.cc tools/sweep/point_run.cc rig/seed.cc
  LIBS eyehand_fuzz_core eyehand_fuzz_sweep nlohmann_json::nlohmann_json opencv_core PRIVATE_LIBS opencv_imgcodecs)

# The protocols' readers of folders a later command takes: completion manifests and
# pointing data sets (the table alone, not the experiment).
eyehand_fuzz_library(eyehand_fuzz_protocols
  SOURCES model/input_file.cc tools/protocols/completion.cc tools/protocols/pointing_table.cc
  LIBS eyehand_fuzz_core nlohmann_json::nlohmann_json opencv_core Eigen3::Eigen PRIVATE_LIBS opencv_imgcodecs)

# The emulated PTU and Dynamixel chain, their command parsers driven without a terminal.
eyehand_fuzz_library(eyehand_fuzz_emulators
  SOURCES rig/emulators/ptu_emulator.cc rig/emulators/dynamixel_wire.cc rig/emulators/dynamixel_emulator.cc rig/emulators/serial_emulator.cc
          rig/emulators/pseudo_terminal.cc
  LIBS eyehand_fuzz_ptu_protocol eyehand_fuzz_dynamixel_protocol util Threads::Threads)

# The command line's number validators: header-only on CLI11, and the message quoting.
find_path(EYEHAND_CLI11_INCLUDE CLI/CLI.hpp REQUIRED)
eyehand_fuzz_library(eyehand_fuzz_cli SOURCES model/input_file.cc)
target_include_directories(eyehand_fuzz_cli PUBLIC ${EYEHAND_CLI11_INCLUDE})

enable_testing()

# eyehand_add_fuzzer(name SOURCES ... LIBS ...): fuzz_<name>, its seed corpus corpus/<name>/ and
# dictionary <name>.dict, and a ctest smoke run (fuzz_<name>_smoke, EYEHAND_FUZZ_SMOKE_RUNS
# executions from a fixed seed, new inputs kept in the build tree, never in the source tree).
set(EYEHAND_FUZZ_SMOKE_RUNS 5000 CACHE STRING "executions per target in the ctest smoke run")
function(eyehand_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
  add_test(NAME fuzz_${name}_smoke
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:fuzz_${name}> ${name}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${name} -runs=${EYEHAND_FUZZ_SMOKE_RUNS} -seed=1)
  set_tests_properties(fuzz_${name}_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

eyehand_add_fuzzer(hebbian_network SOURCES hebbian_network_fuzz.cc LIBS eyehand_fuzz_learner)
eyehand_add_fuzzer(urdf SOURCES urdf_fuzz.cc LIBS eyehand_fuzz_model)
eyehand_add_fuzzer(rig_yaml SOURCES rig_yaml_fuzz.cc LIBS eyehand_fuzz_rig)
eyehand_add_fuzzer(recording SOURCES recording_fuzz.cc LIBS eyehand_fuzz_rig)
eyehand_add_fuzzer(ptu_reply SOURCES ptu_reply_fuzz.cc LIBS eyehand_fuzz_ptu_protocol)
eyehand_add_fuzzer(dynamixel_reply SOURCES dynamixel_reply_fuzz.cc LIBS eyehand_fuzz_dynamixel_protocol)
eyehand_add_fuzzer(sweep_plan SOURCES sweep_plan_fuzz.cc LIBS eyehand_fuzz_sweep)
eyehand_add_fuzzer(calibration SOURCES calibration_fuzz.cc LIBS eyehand_fuzz_rig)
eyehand_add_fuzzer(frame_stamps SOURCES frame_stamps_fuzz.cc LIBS eyehand_fuzz_rig)
eyehand_add_fuzzer(completion_manifest SOURCES completion_manifest_fuzz.cc LIBS eyehand_fuzz_protocols)
eyehand_add_fuzzer(pointing_table SOURCES pointing_table_fuzz.cc LIBS eyehand_fuzz_protocols)
eyehand_add_fuzzer(cli_numbers SOURCES cli_numbers_fuzz.cc LIBS eyehand_fuzz_cli)
eyehand_add_fuzzer(emulator_commands SOURCES emulator_commands_fuzz.cc LIBS eyehand_fuzz_emulators)
eyehand_add_fuzzer(sweep_files SOURCES sweep_files_fuzz.cc LIBS eyehand_fuzz_sweep_files)

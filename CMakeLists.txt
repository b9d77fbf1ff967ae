cmake_minimum_required(VERSION 3.25)
project(eyehand VERSION 0.1.0 LANGUAGES CXX C)

# eyehand: a Bullet simulator and learning platform for hand-eye coordination.
# Each top-level folder is one library with one job; see README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the rig plugins are shared libraries
# Libraries without an explicit type are shared (cmake/install.cmake says why).
option(BUILD_SHARED_LIBS "Build eyehand's libraries as shared libraries" ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Unity builds: each target's sources compiled in batches of 8 files per translation unit,
# so that the heavy headers (Eigen, OpenCV, GoogleTest, nlohmann-json) are parsed once per
# batch instead of once per file. Most of a cold build is spent in those headers, and CI
# builds two trees cold. A file that needs flags of its own (COMPILE_OPTIONS on the source)
# is compiled alone, as CMake does for such files. -DEYEHAND_UNITY_BUILD=OFF compiles file
# by file (a developer editing one file recompiles only that file).
# -DCMAKE_UNITY_BUILD_BATCH_SIZE=0 puts all of a target's sources into one translation unit:
# the instrumented tree builds so (tools/test_sanitizers.sh), and then two file-local names
# alike in one target fail the build at once instead of when a new file shifts the batches.
option(EYEHAND_UNITY_BUILD "compile each target in batches of sources (unity build)" ON)
set(CMAKE_UNITY_BUILD ${EYEHAND_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8 CACHE STRING "sources per unity translation unit (0: a whole target in one)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# --- third-party libraries (all Debian 12 packages, see tools/deps.txt) ---
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)  # module mode: absolute include dirs and libraries
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# The tests need GoogleTest, the benchmarks Google Benchmark and MuJoCo (the physics and
# rendering peer); the libraries and the program need none of them. Required where they are
# wanted: a benchmark that silently lost its peer would print no ratio. With
# EYEHAND_BENCHMARKS=OFF the benchmark programs still exist outside the default build
# (`ninja bench_rig`) when their libraries are there.
option(BUILD_TESTING "build the tests and register them with ctest" ON)
option(EYEHAND_BENCHMARKS "build the benchmark programs by default" ON)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  if(EYEHAND_BENCHMARKS)
    find_package(benchmark REQUIRED)
    find_package(mujoco CONFIG REQUIRED)
  else()
    find_package(benchmark QUIET)
    find_package(mujoco CONFIG QUIET)
  endif()
endif()

# Bullet's module gives plain variables; wrap them as one imported target. Debian ships
# a double-precision build beside the single-precision one (libBullet*-float64).
option(EYEHAND_BULLET_DOUBLE "simulate with Bullet's double-precision build" ON)
set(EYEHAND_BULLET_LIBRARIES ${BULLET_LIBRARIES})
if(EYEHAND_BULLET_DOUBLE)
  set(EYEHAND_BULLET_LIBRARIES)
  foreach(lib BulletDynamics BulletCollision LinearMath)
    find_library(EYEHAND_${lib}_FLOAT64 ${lib}-float64 REQUIRED)
    list(APPEND EYEHAND_BULLET_LIBRARIES ${EYEHAND_${lib}_FLOAT64})
  endforeach()
endif()
add_library(eyehand_bullet INTERFACE)
target_include_directories(eyehand_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(eyehand_bullet INTERFACE ${EYEHAND_BULLET_LIBRARIES})
target_compile_definitions(eyehand_bullet INTERFACE ${BULLET_DEFINITIONS} $<$<BOOL:${EYEHAND_BULLET_DOUBLE}>:BT_USE_DOUBLE_PRECISION>)
add_library(eyehand::bullet ALIAS eyehand_bullet)

# Warnings for our own code only.
add_library(eyehand_warnings INTERFACE)
target_compile_options(eyehand_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
# A unity build includes each .cc into a generated file, and GCC then takes a class that
# holds a type of the .cc's anonymous namespace (a pimpl's Impl) for a header's class.
if(EYEHAND_UNITY_BUILD)
  target_compile_options(eyehand_warnings INTERFACE -Wno-subobject-linkage)
endif()
add_library(eyehand::warnings ALIAS eyehand_warnings)

# Where the built program finds the shipped assets by default.
set(EYEHAND_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(EYEHAND_ASSETS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/assets)

# --- libraries, dependencies pointing one way:
#     tools -> protocols -> (learner, vision, rig) -> (sim, model) ---
# Headers generated at configure time (rig/build_fingerprint.h), installed with the rest.
set(EYEHAND_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
include(cmake/rig_plugin.cmake)  # eyehand_rig_plugin(): how every backend plugin is built
include(cmake/eyehand_module.cmake)  # eyehand_add_module(): code loaded on first use

add_subdirectory(model/core) # floor 0: standard library and Eigen only
add_subdirectory(model/image_files)  # PNG/JPEG through OpenCV's codecs, loaded on first use
add_subdirectory(learner)   # Eigen only
add_subdirectory(vision)    # OpenCV + Eigen
add_subdirectory(model)     # robot model, URDF (urdfdom), meshes (assimp), kinematics (Eigen)
add_subdirectory(sim)       # Bullet plant and servo; sim/render: EGL renderer
add_subdirectory(rig)       # backend interface, plugin loader, backends (sim is one of them)
add_subdirectory(tools)     # protocols library and the eyehand program
include(cmake/install.cmake)  # cmake --install, the exported package, cpack -G DEB

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()

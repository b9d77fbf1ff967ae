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

# Everything is instrumented (coverage for the fuzzer, ASan, UBSan); undefined behaviour aborts
# instead of printing and going on, so that the fuzzer counts it as a crash.
set(EYEHAND_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# The saved-network loader and what it needs from eyehand::learner (Eigen and SLEEF only).
add_library(eyehand_fuzz_learner STATIC
  ${EYEHAND_SOURCE_DIR}/learner/hebbian_io.cc
  ${EYEHAND_SOURCE_DIR}/learner/hebbian_network.cc
  ${EYEHAND_SOURCE_DIR}/learner/invariant.cc
  ${EYEHAND_SOURCE_DIR}/learner/linear_scaler.cc
  ${EYEHAND_SOURCE_DIR}/learner/neuron_allocation.cc
  ${EYEHAND_SOURCE_DIR}/learner/population_code.cc
  ${EYEHAND_SOURCE_DIR}/learner/portable_math.cc)
target_include_directories(eyehand_fuzz_learner PUBLIC ${EYEHAND_SOURCE_DIR})
target_compile_options(eyehand_fuzz_learner PUBLIC ${EYEHAND_FUZZ_SANITIZERS} PRIVATE -fsanitize=fuzzer-no-link -ffp-contract=off)
target_link_options(eyehand_fuzz_learner PUBLIC ${EYEHAND_FUZZ_SANITIZERS})
target_link_libraries(eyehand_fuzz_learner PUBLIC Eigen3::Eigen PRIVATE PkgConfig::SLEEF)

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

# Tests mirror the source tree: tests/<library>/<file>_test.cc.
include(GoogleTest)
set(EYEHAND_TEST_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

# Compile options for the test binaries' own sources, after the build type's: the
# instrumented tree compiles them at -O0 (tools/test_sanitizers.sh), which halves their
# compile time there (rig_tests: 61 s against 120 s at -O1), while the libraries they test,
# where the tests spend their run time, stay at the tree's -O1.
set(EYEHAND_TEST_CODE_OPTIONS "" CACHE STRING "compile options added to the test binaries' own sources")

# eyehand_add_test(name SOURCES ... LIBS ... [LABELS ...] [PROPERTIES ...]): one GoogleTest
# binary, discovered by ctest; PROPERTIES are set on each of its tests (TIMEOUT 60, ...).
# The labels are set after discovery, on the test names it lists: gtest_discover_tests
# (CMake 3.25) flattens a list-valued property into its property list, so LABELS "rig;devices"
# became LABELS rig and garbled every property after it.
function(eyehand_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock eyehand::warnings)
  target_compile_options(${name} PRIVATE ${EYEHAND_TEST_CODE_OPTIONS})
  target_compile_definitions(${name} PRIVATE
    EYEHAND_TEST_FIXTURES="${EYEHAND_TEST_FIXTURES}"
    EYEHAND_ASSETS_DIR="${EYEHAND_ASSETS_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS PROPERTIES ${ARG_PROPERTIES})
  if(ARG_LABELS)
    set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${label_file} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
  endif()
endfunction()

# eyehand_add_benchmark(name SOURCES ... LIBS ...): a Google Benchmark program in build/bin.
# -DEYEHAND_BENCHMARKS=OFF leaves them out of the default build (the sanitizer tree, where
# timings mean nothing); the targets still exist when Google Benchmark is installed, so
# `ninja bench_rig` builds one. Without it there is no target: code that adds to a
# benchmark target asks `if(TARGET bench_x)` first.
function(eyehand_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT TARGET benchmark::benchmark OR ("mujoco::mujoco" IN_LIST ARG_LIBS AND NOT TARGET mujoco::mujoco))
    return()
  endif()
  if(EYEHAND_BENCHMARKS)
    add_executable(${name} ${ARG_SOURCES})
  else()
    add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark eyehand::warnings)
  target_compile_definitions(${name} PRIVATE EYEHAND_ASSETS_DIR="${EYEHAND_ASSETS_DIR}")
endfunction()

# eyehand_add_folder_tests(PREFIX p LIBS ... LABELS ...): one test binary p_tests of every
# <name>_test.cc in the calling folder, one benchmark bench_<name> per <name>_bench.cc.
# One binary per folder rather than per file: a cold build links a tenth as many test
# programs, and the unity build parses GoogleTest once per batch of files. ctest still runs
# each test case in a process of its own (gtest_discover_tests), so the files share nothing
# at run time.
function(eyehand_add_folder_tests)
  cmake_parse_arguments(ARG "" "PREFIX" "LIBS;LABELS" ${ARGN})
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  eyehand_add_test(${ARG_PREFIX}_tests SOURCES ${tests} LIBS ${ARG_LIBS} LABELS ${ARG_LABELS})
  file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
  foreach(src ${benches})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "_bench$" "" name ${name})  # vision_bench.cc -> bench_vision
    eyehand_add_benchmark(bench_${name} SOURCES ${src} LIBS ${ARG_LIBS})
  endforeach()
endfunction()

foreach(sub learner vision model sim rig protocols sweep install python tools twin serve docs layering)
  add_subdirectory(${sub})
endforeach()

# The libFuzzer targets: tests/fuzz is a project of its own, built with clang into build/fuzz
# as part of this build; ctest's fuzz_smoke runs each target's short campaign (label fuzz).
# -DEYEHAND_FUZZ=OFF builds without them (then nothing is fuzzed: say so in CI).
option(EYEHAND_FUZZ "build tests/fuzz with clang and smoke-test it" ON)
if(EYEHAND_FUZZ)
  find_program(EYEHAND_FUZZ_CXX NAMES clang++-14 clang++
               DOC "clang++ with libFuzzer (Debian: clang-14, libclang-rt-14-dev)" REQUIRED)
  include(ExternalProject)
  ExternalProject_Add(eyehand_fuzz
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${CMAKE_BINARY_DIR}/fuzz
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${EYEHAND_FUZZ_CXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
    BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> -j 2
    BUILD_ALWAYS ON
    INSTALL_COMMAND "")
  add_test(NAME fuzz_smoke COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${CMAKE_BINARY_DIR}/fuzz --output-on-failure)
  set_tests_properties(fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 900)
endif()

# Tests and benchmark of eyehand::render (real headless EGL rendering through Mesa).
eyehand_add_test(render_tests
  SOURCES camera_test.cc renderer_test.cc scene_geometry_test.cc led_centroid_test.cc determinism_test.cc
          texture_test.cc chessboard_calibration_test.cc render_device_test.cc
  LIBS eyehand::render eyehand::vision opencv_imgcodecs LABELS render)

# The calibration test runs `eyehand calibrate` on the pairs it renders.
target_compile_definitions(render_tests PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
add_dependencies(render_tests eyehand)

# The determinism test runs render_hash twice to compare images across processes.
add_executable(render_hash render_hash.cc)
target_link_libraries(render_hash PRIVATE eyehand::render eyehand::warnings)
set_target_properties(render_hash PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_compile_definitions(render_tests PRIVATE RENDER_HASH_EXE="$<TARGET_FILE:render_hash>")
add_dependencies(render_tests render_hash)

# The LED test also runs on the real rig, posed by the model's kinematics.
target_compile_definitions(render_tests PRIVATE EYEHAND_RENDER_TEST_RIG)

# Stereo render + read-back frames per second, ours and (when installed) MuJoCo's.
eyehand_add_benchmark(bench_render SOURCES render_bench.cc LIBS eyehand::render opencv_imgcodecs mujoco::mujoco)
if(TARGET bench_render)
  target_compile_definitions(bench_render PRIVATE EYEHAND_RENDER_BENCH_RIG EYEHAND_RENDER_BENCH_MUJOCO)
endif()

# Tests of eyehand::sim (the Bullet plant and its position servo). The renderer's tests
# are in render/.
eyehand_add_test(sim_tests SOURCES physics_world_test.cc watchdog_test.cc collision_filter_test.cc world_test.cc LIBS eyehand::sim LABELS sim)
eyehand_add_benchmark(bench_physics SOURCES physics_bench.cc LIBS eyehand::sim mujoco::mujoco)
if(TARGET bench_physics)
  target_compile_definitions(bench_physics PRIVATE EYEHAND_HAVE_MUJOCO)
endif()

add_subdirectory(render)

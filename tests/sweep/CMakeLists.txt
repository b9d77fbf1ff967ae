# Sweep tests. The runner tests start the real eyehand program as their points' children.
eyehand_add_folder_tests(PREFIX sweep LIBS eyehand_sweep LABELS sweep)
foreach(target sweep_tests bench_sweep_scaling)
  if(NOT TARGET ${target})
    continue()
  endif()
  target_compile_definitions(${target} PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
  add_dependencies(${target} eyehand)
endforeach()

# The real-Slurm test: a one-node cluster (munged, slurmctld, slurmd) started as root in a
# temporary folder, a small sweep submitted as a job array and checked against a local run.
add_test(NAME sweep_slurm_one_node
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_one_node_test.sh $<TARGET_FILE:eyehand> ${EYEHAND_ASSETS_DIR})
set_tests_properties(sweep_slurm_one_node PROPERTIES LABELS "slurm;sweep" TIMEOUT 600)

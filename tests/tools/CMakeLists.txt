# The eyehand program as a user runs it: arguments in, exit code and messages out.
eyehand_add_test(tools_cli_test SOURCES cli_test.cc LIBS nlohmann_json::nlohmann_json LABELS tools)
target_compile_definitions(tools_cli_test PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
add_dependencies(tools_cli_test eyehand)
target_include_directories(tools_cli_test PRIVATE ${EYEHAND_SOURCE_DIR})

# kill -9 at seeded moments of dump --record, train, reproduce and a sweep: outputs never
# claim a completeness they lack, and a rerun finishes (ctest -L kill).
set(kill_libs_dump eyehand::rig nlohmann_json::nlohmann_json)
set(kill_libs_hebbian eyehand::learner nlohmann_json::nlohmann_json opencv_imgcodecs)
set(kill_libs_sweep nlohmann_json::nlohmann_json opencv_imgcodecs)
foreach(name dump hebbian sweep)
  eyehand_add_test(tools_kill_${name}_test SOURCES kill_${name}_test.cc LIBS ${kill_libs_${name}} LABELS tools kill)
  target_compile_definitions(tools_kill_${name}_test PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
  target_include_directories(tools_kill_${name}_test PRIVATE ${EYEHAND_SOURCE_DIR})
  add_dependencies(tools_kill_${name}_test eyehand)
endforeach()

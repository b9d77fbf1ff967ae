# The eyehand program as a user runs it: arguments in, exit code and messages out.
eyehand_add_test(tools_cli_test SOURCES cli_test.cc LIBS nlohmann_json::nlohmann_json LABELS tools)
target_compile_definitions(tools_cli_test PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
add_dependencies(tools_cli_test eyehand)

# kill -9 during a run: outputs never claim a completeness they lack (needs the program).
eyehand_add_test(tools_kill_test SOURCES kill_test.cc LIBS eyehand::rig nlohmann_json::nlohmann_json LABELS tools)
target_compile_definitions(tools_kill_test PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
add_dependencies(tools_kill_test eyehand)
target_include_directories(tools_cli_test PRIVATE ${EYEHAND_SOURCE_DIR})
target_include_directories(tools_kill_test PRIVATE ${EYEHAND_SOURCE_DIR})

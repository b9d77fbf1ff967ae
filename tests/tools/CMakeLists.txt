# The eyehand program as a user runs it: arguments in, exit code and messages out.
eyehand_add_test(tools_cli_test SOURCES cli_test.cc bad_input_cli_test.cc calibrate_cli_test.cc program_start_test.cc
                 LIBS eyehand::rig nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs LABELS tools)
target_compile_definitions(tools_cli_test PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
add_dependencies(tools_cli_test eyehand)
target_include_directories(tools_cli_test PRIVATE ${EYEHAND_SOURCE_DIR})

# kill -9 at seeded moments of dump --record, train, reproduce and a sweep: outputs never
# claim a completeness they lack, and a rerun finishes (ctest -L kill).
eyehand_add_test(tools_kill_tests SOURCES kill_dump_test.cc kill_hebbian_test.cc kill_sweep_test.cc
                 LIBS eyehand::rig eyehand::learner nlohmann_json::nlohmann_json opencv_imgcodecs LABELS tools kill)
target_compile_definitions(tools_kill_tests PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
target_include_directories(tools_kill_tests PRIVATE ${EYEHAND_SOURCE_DIR})
add_dependencies(tools_kill_tests eyehand)

# Every experiment on any robot: the papers' metrics on a renamed copy of our robot are the
# original's, to the bit. Release tree only (tools/test_sanitizers.sh): four experiment runs.
eyehand_add_test(tools_renamed_robot_test SOURCES renamed_robot_test.cc LIBS nlohmann_json::nlohmann_json
                 LABELS tools PROPERTIES TIMEOUT 600)
target_compile_definitions(tools_renamed_robot_test PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
target_include_directories(tools_renamed_robot_test PRIVATE ${EYEHAND_SOURCE_DIR})
add_dependencies(tools_renamed_robot_test eyehand)

# Public URDFs from Debian's dart-doc as bare --rig arguments: info agrees with an
# independent parse of the XML and dump runs, or the error names the file and element.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME urdf_corpus COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/urdf_corpus_test.py
         $<TARGET_FILE:eyehand> /usr/share/doc/dart/data/urdf)
set_tests_properties(urdf_corpus PROPERTIES LABELS "tools" TIMEOUT 600)

# The bring-up commands (probe, info, scan) against emulated devices in the test process:
# what they write to the devices, read from the emulators' own logs.
eyehand_add_test(tools_hardware_tests SOURCES hardware_cli_test.cc LIBS eyehand::rig_emulators LABELS tools devices)
target_compile_definitions(tools_hardware_tests PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
target_include_directories(tools_hardware_tests PRIVATE ${EYEHAND_SOURCE_DIR})
add_dependencies(tools_hardware_tests eyehand)

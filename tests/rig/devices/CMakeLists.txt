# Serial devices: the port layer, both codecs, both backends through their emulators,
# and every fault. Each test has a deadline: a hang is a failure, not a stuck run.
eyehand_add_test(rig_devices_tests
  SOURCES serial_port_test.cc dynamixel_protocol_test.cc ptu_protocol_test.cc emulators_test.cc manuals_test.cc bringup_test.cc torque_test.cc
  LIBS eyehand::rig eyehand::rig_emulators eyehand::rig_bringup nlohmann_json::nlohmann_json LABELS rig devices PROPERTIES TIMEOUT 60)
# The fault tests measure wall-clock deadlines of a device: run alone, so that another
# test's load is not taken for the device's.
eyehand_add_test(rig_devices_faults_tests SOURCES device_faults_test.cc LIBS eyehand::rig eyehand::rig_emulators eyehand_rig_ptu eyehand_rig_dynamixel
                 LABELS rig devices PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
foreach(target rig_devices_tests rig_devices_faults_tests)
  target_include_directories(${target} PRIVATE ${EYEHAND_SOURCE_DIR})
endforeach()

eyehand_add_benchmark(bench_device_io SOURCES device_io_bench.cc LIBS eyehand::rig eyehand::rig_emulators eyehand_rig_ptu eyehand_rig_dynamixel)
if(TARGET bench_device_io)
  target_include_directories(bench_device_io PRIVATE ${EYEHAND_SOURCE_DIR})
endif()

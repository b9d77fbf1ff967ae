# Serial devices: the port layer, both codecs, both backends through their emulators,
# and every fault. Each test has a deadline: a hang is a failure, not a stuck run.
foreach(name serial_port dynamixel_protocol ptu_protocol emulators device_faults)
  add_executable(rig_devices_${name}_test ${name}_test.cc)
  target_link_libraries(rig_devices_${name}_test PRIVATE eyehand::rig eyehand::rig_emulators GTest::gtest_main GTest::gmock eyehand::warnings)
  target_include_directories(rig_devices_${name}_test PRIVATE ${EYEHAND_SOURCE_DIR})
  set_target_properties(rig_devices_${name}_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # The fault tests measure wall-clock deadlines of a device: run alone, so that another
  # test's load is not taken for the device's.
  set(serial FALSE)
  if(name STREQUAL "device_faults")
    set(serial TRUE)
  endif()
  gtest_discover_tests(rig_devices_${name}_test DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "rig;devices" TIMEOUT 60 RUN_SERIAL ${serial})
endforeach()

eyehand_add_benchmark(bench_device_io SOURCES device_io_bench.cc LIBS eyehand::rig eyehand::rig_emulators)
target_include_directories(bench_device_io PRIVATE ${EYEHAND_SOURCE_DIR})

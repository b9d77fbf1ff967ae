# Serial devices: the port layer, both codecs, both backends through their emulators,
# and every fault. Each test has a deadline: a hang is a failure, not a stuck run.
foreach(name serial_port dynamixel_protocol ptu_protocol emulators device_faults)
  # The fault tests measure wall-clock deadlines of a device: run alone, so that another
  # test's load is not taken for the device's.
  set(serial FALSE)
  if(name STREQUAL "device_faults")
    set(serial TRUE)
  endif()
  eyehand_add_test(rig_devices_${name}_test SOURCES ${name}_test.cc LIBS eyehand::rig eyehand::rig_emulators
                   LABELS rig devices PROPERTIES TIMEOUT 60 RUN_SERIAL ${serial})
  target_include_directories(rig_devices_${name}_test PRIVATE ${EYEHAND_SOURCE_DIR})
endforeach()

eyehand_add_benchmark(bench_device_io SOURCES device_io_bench.cc LIBS eyehand::rig eyehand::rig_emulators)
target_include_directories(bench_device_io PRIVATE ${EYEHAND_SOURCE_DIR})

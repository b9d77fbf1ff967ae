# eyehand::rig_serial: serial ports with deadlines (Asio's serial_port, header-only),
# linked by the device backends and the emulators' tests.
find_package(Threads REQUIRED)
add_library(eyehand_rig_serial STATIC serial_port.cc port_checks.cc)
add_library(eyehand::rig_serial ALIAS eyehand_rig_serial)
target_include_directories(eyehand_rig_serial PUBLIC ${EYEHAND_SOURCE_DIR})
target_compile_definitions(eyehand_rig_serial PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
target_link_libraries(eyehand_rig_serial PUBLIC Threads::Threads PRIVATE eyehand::warnings)
set_target_properties(eyehand_rig_serial PROPERTIES POSITION_INDEPENDENT_CODE ON)

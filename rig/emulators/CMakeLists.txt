# Emulated devices on pseudo-terminals, speaking the real protocols (tests, benchmarks,
# `eyehand emulate`). Written from the vendors' manuals: they link none of the backends'
# codecs, so that the backends are checked against a second reading of the manuals.
add_library(eyehand_rig_emulators STATIC pseudo_terminal.cc serial_emulator.cc ptu_emulator.cc dynamixel_wire.cc dynamixel_emulator.cc)
add_library(eyehand::rig_emulators ALIAS eyehand_rig_emulators)
target_include_directories(eyehand_rig_emulators PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_rig_emulators PUBLIC util Threads::Threads PRIVATE eyehand::warnings)

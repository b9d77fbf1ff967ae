# Emulated devices on pseudo-terminals, speaking the real protocols (tests, benchmarks,
# `eyehand emulate`).
add_library(eyehand_rig_emulators STATIC pseudo_terminal.cc serial_emulator.cc ptu_emulator.cc dynamixel_emulator.cc)
add_library(eyehand::rig_emulators ALIAS eyehand_rig_emulators)
target_include_directories(eyehand_rig_emulators PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_rig_emulators PUBLIC eyehand_rig_ptu eyehand_rig_dynamixel util Threads::Threads PRIVATE eyehand::warnings)

# The Dynamixel backend: Protocol 2.0 codec, the bus, the joint groups.
add_library(eyehand_rig_dynamixel STATIC dynamixel_protocol.cc dynamixel_bus.cc dynamixel_backend.cc)
target_link_libraries(eyehand_rig_dynamixel PUBLIC eyehand_rig_api eyehand_rig_serial PRIVATE nlohmann_json::nlohmann_json eyehand::warnings)
set_target_properties(eyehand_rig_dynamixel PROPERTIES POSITION_INDEPENDENT_CODE ON)

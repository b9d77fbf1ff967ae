# The PTU backend: ASCII protocol codec, the I/O thread, the joint group.
add_library(eyehand_rig_ptu STATIC ptu_protocol.cc ptu_session.cc ptu_backend.cc)
target_link_libraries(eyehand_rig_ptu PUBLIC eyehand_rig_api eyehand_rig_serial PRIVATE nlohmann_json::nlohmann_json eyehand::warnings)
set_target_properties(eyehand_rig_ptu PROPERTIES POSITION_INDEPENDENT_CODE ON)

# eyehand::rig_bringup: what a lab runs before the first move: finding the devices on a
# port (ID and baud scans) and checking the port and the devices' settings.
add_library(eyehand_rig_bringup STATIC scan.cc)
add_library(eyehand::rig_bringup ALIAS eyehand_rig_bringup)
target_include_directories(eyehand_rig_bringup PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_rig_bringup PUBLIC eyehand_rig_serial eyehand_rig_dynamixel eyehand_rig_ptu PRIVATE eyehand::warnings)

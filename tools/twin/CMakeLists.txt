# eyehand::twin — a simulated rig served through the real device protocols (emulated PTU
# and Dynamixel chain driven by the physics, the rendered stereo pair as a camera stream).
add_library(eyehand_twin STATIC digital_twin.cc frame_stream.cc twin_rig_file.cc)
add_library(eyehand::twin ALIAS eyehand_twin)
target_include_directories(eyehand_twin PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_twin
  PUBLIC eyehand::rig eyehand::rig_emulators eyehand_rig_ptu eyehand_rig_dynamixel eyehand::render eyehand::protocols opencv_core opencv_imgproc Threads::Threads
  PRIVATE eyehand::image_files yaml-cpp eyehand::warnings)

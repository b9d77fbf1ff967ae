# The OpenCV camera backend: VideoCapture streams read on worker threads, calibration
# files, rectification, frame stamps; a stereo and a mono camera component.
add_library(eyehand_rig_camera STATIC
  stereo_calibration.cc frame_stamps.cc frame_timing.cc capture_stream.cc camera_streams.cc
  opencv_stereo_camera.cc opencv_mono_camera.cc opencv_camera_backend.cc)
target_link_libraries(eyehand_rig_camera
  PUBLIC eyehand_rig_api opencv_core
  PRIVATE opencv_imgproc opencv_videoio opencv_calib3d yaml-cpp nlohmann_json::nlohmann_json Threads::Threads eyehand::warnings)
set_target_properties(eyehand_rig_camera PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The module eyehand_rig loads when a rig names the backend (camera_module.h): the backend
# above and the MP4 writer of `eyehand view`, the only users of OpenCV's video I/O.
eyehand_add_module(eyehand_opencv_camera SOURCES camera_module.cc LIBS eyehand_rig_camera opencv_videoio)

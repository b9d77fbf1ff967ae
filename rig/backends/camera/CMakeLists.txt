# The OpenCV stereo camera backend: VideoCapture streams, calibration files, rectification.
add_library(eyehand_rig_camera STATIC stereo_calibration.cc frame_stamps.cc opencv_camera_backend.cc)
target_link_libraries(eyehand_rig_camera
  PUBLIC eyehand_rig_api opencv_core
  PRIVATE opencv_imgproc opencv_videoio opencv_calib3d yaml-cpp eyehand::warnings)
set_target_properties(eyehand_rig_camera PROPERTIES POSITION_INDEPENDENT_CODE ON)

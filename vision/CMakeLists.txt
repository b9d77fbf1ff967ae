# eyehand::vision — images to LED positions, stereo geometry, fixation. OpenCV (core,
# imgproc) and Eigen only: no simulator, so the same code runs on recorded or real frames.
file(GLOB EYEHAND_VISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(eyehand_vision ${EYEHAND_VISION_SOURCES})
add_library(eyehand::vision ALIAS eyehand_vision)
target_include_directories(eyehand_vision PUBLIC ${EYEHAND_SOURCE_DIR})
target_include_directories(eyehand_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(eyehand_vision PUBLIC eyehand::core opencv_core opencv_imgproc opencv_calib3d Eigen3::Eigen PRIVATE eyehand::warnings)

# eyehand::learner — networks and their training. Eigen only: no simulator, no OpenCV.
file(GLOB EYEHAND_LEARNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(eyehand_learner ${EYEHAND_LEARNER_SOURCES})
add_library(eyehand::learner ALIAS eyehand_learner)
target_include_directories(eyehand_learner PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_learner PUBLIC Eigen3::Eigen PRIVATE eyehand::warnings)

# eyehand::protocols — the papers' training and evaluation procedures and image dumps,
# written against the rig interface only (never the simulator), plus reports and
# figures. The robot model serves the pointing teacher's kinematics.
file(GLOB EYEHAND_PROTOCOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(eyehand_protocols ${EYEHAND_PROTOCOL_SOURCES})
add_library(eyehand::protocols ALIAS eyehand_protocols)
target_include_directories(eyehand_protocols PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_protocols
  PUBLIC eyehand::learner eyehand::vision eyehand::rig eyehand::model Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE eyehand::image_files eyehand::warnings)

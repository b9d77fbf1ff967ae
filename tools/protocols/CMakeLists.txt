# eyehand::protocols — the papers' training and evaluation procedures, written against
# the rig interface only (never the simulator directly), plus reports and figures.
file(GLOB EYEHAND_PROTOCOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(eyehand_protocols ${EYEHAND_PROTOCOL_SOURCES})
add_library(eyehand::protocols ALIAS eyehand_protocols)
target_include_directories(eyehand_protocols PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_protocols PUBLIC eyehand::learner Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE eyehand::warnings)
foreach(lib eyehand_rig eyehand_vision eyehand_sim)
  if(TARGET ${lib})
    target_link_libraries(eyehand_protocols PUBLIC ${lib})
  endif()
endforeach()

# The eyehand program. Each subcommand is one cmd_*.cc file that registers itself.
file(GLOB EYEHAND_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_executable(eyehand main.cc ${EYEHAND_COMMAND_SOURCES})
target_include_directories(eyehand PRIVATE ${EYEHAND_SOURCE_DIR})
target_compile_definitions(eyehand PRIVATE
  EYEHAND_VERSION="${PROJECT_VERSION}"
  EYEHAND_ASSETS_DIR="${EYEHAND_ASSETS_DIR}")
target_link_libraries(eyehand PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json eyehand::warnings)
# Libraries are linked as they land; a target that does not exist yet is skipped.
foreach(lib eyehand_protocols eyehand_rig eyehand_rig_emulators eyehand_render eyehand_sim eyehand_vision eyehand_learner)
  if(TARGET ${lib})
    target_link_libraries(eyehand PRIVATE ${lib})
  endif()
endforeach()

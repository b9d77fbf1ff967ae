# The eyehand program. Each subcommand is one cmd_*.cc file that registers itself.
file(GLOB EYEHAND_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_executable(eyehand main.cc stop_on_signal.cc ${EYEHAND_COMMAND_SOURCES})
target_include_directories(eyehand PRIVATE ${EYEHAND_SOURCE_DIR})
target_compile_definitions(eyehand PRIVATE
  EYEHAND_VERSION="${PROJECT_VERSION}"
  EYEHAND_ASSETS_DIR="${EYEHAND_ASSETS_DIR}")
# `sim` and `view` drive the plant and renderer directly; everything else goes through
# the rig, whose sim backend is linked in here.
target_link_libraries(eyehand PRIVATE
  eyehand::sweep eyehand::serve eyehand::protocols eyehand::contract eyehand::sim_backend eyehand::sim eyehand::render eyehand::rig_emulators eyehand::twin eyehand::rig_bringup
  CLI11::CLI11 nlohmann_json::nlohmann_json eyehand::image_files eyehand::warnings)

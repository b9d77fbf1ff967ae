# eyehand::sweep — batch training: plans, their points, running them as child processes
# locally or as a Slurm job array, and the index and summary of a sweep folder.
file(GLOB EYEHAND_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# Static: the sweep machinery is part of the program, not an installed library.
add_library(eyehand_sweep STATIC ${EYEHAND_SWEEP_SOURCES})
add_library(eyehand::sweep ALIAS eyehand_sweep)
target_include_directories(eyehand_sweep PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_sweep PUBLIC eyehand_protocols eyehand_rig nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp eyehand::warnings)

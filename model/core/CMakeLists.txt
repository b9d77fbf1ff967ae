# eyehand::core — floor 0, under every other library: the standard library and Eigen only.
# Units, field checks, locale-free number text, the one FNV-1a, the one thread pool and its
# budget, the one atomic file writer, the loader of eyehand's own modules, and the pinhole
# intrinsics that rig, render and vision share. It sits under model/ because the top-level layout is fixed; it knows no robot.
# Static and position-independent like eyehand::rig_api, so a plugin links its own copy.
add_library(eyehand_core STATIC atomic_file.cc module_library.cc pinhole.cc)
add_library(eyehand::core ALIAS eyehand_core)
target_include_directories(eyehand_core PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_core PUBLIC Eigen3::Eigen Threads::Threads ${CMAKE_DL_LIBS} PRIVATE eyehand::warnings)
# Where an installed eyehand keeps its modules (module_library.h): LIBDIR/eyehand.
include(GNUInstallDirs)
target_compile_definitions(eyehand_core PRIVATE EYEHAND_INSTALL_MODULE_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/eyehand")
set_target_properties(eyehand_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

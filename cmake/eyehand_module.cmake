# eyehand_add_module(NAME SOURCES ... LIBS ...): one of eyehand's own modules
# (model/core/module_library.h says why they exist): a shared object that the library
# loading it finds in the folder `eyehand` beside itself, build/lib/eyehand in the build
# tree and LIBDIR/eyehand installed. `LOADED_BY` names the libraries that load it: they
# depend on it, so that whatever links them gets the module built too.
include(GNUInstallDirs)
function(eyehand_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LOADED_BY" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${EYEHAND_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} eyehand::warnings)
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/eyehand
    INSTALL_RPATH "$ORIGIN/.."
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # Self-contained like a rig plugin: the entry is the one exported symbol.
  target_link_options(${name} PRIVATE "LINKER:--version-script=${EYEHAND_SOURCE_DIR}/cmake/eyehand_module_exports.map")
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS "${EYEHAND_SOURCE_DIR}/cmake/eyehand_module_exports.map")
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/eyehand COMPONENT runtime)
  foreach(loader ${ARG_LOADED_BY})
    add_dependencies(${loader} ${name})
  endforeach()
endfunction()

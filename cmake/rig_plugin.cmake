# eyehand_rig_plugin(TARGET BACKEND): makes the MODULE library TARGET the plugin of
# rig backend BACKEND: the file libeyehand_<BACKEND>_plugin.so (the only file the
# loader opens for "backend: BACKEND"), hidden visibility, and a version script that
# leaves the entry point eyehand_rig_plugin_v1 its only exported symbol.
# Included by eyehand's own build and by its installed CMake package.
set(EYEHAND_RIG_PLUGIN_EXPORTS "${CMAKE_CURRENT_LIST_DIR}/rig_plugin_exports.map" CACHE INTERNAL
    "version script of rig backend plugins")

function(eyehand_rig_plugin target backend)
  if(NOT backend MATCHES "^[A-Za-z0-9_]+$")
    message(FATAL_ERROR "eyehand_rig_plugin(${target} ${backend}): a backend name is letters, digits and _")
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX "lib" OUTPUT_NAME "eyehand_${backend}_plugin" SUFFIX ".so"
    POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${target} PRIVATE "LINKER:--version-script=${EYEHAND_RIG_PLUGIN_EXPORTS}")
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS "${EYEHAND_RIG_PLUGIN_EXPORTS}")
endfunction()

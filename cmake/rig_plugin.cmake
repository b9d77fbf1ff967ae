# eyehand_rig_plugin(TARGET BACKEND): makes the MODULE library TARGET the plugin of
# rig backend BACKEND: the file libeyehand_<BACKEND>_plugin.so (the only file the
# loader opens for "backend: BACKEND"), hidden visibility, and a version script that
# leaves the entry point eyehand_rig_plugin_v1 its only exported symbol, and the yaml-cpp
# part of its build fingerprint (eyehand_rig_state_yaml_cpp below).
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
  eyehand_rig_state_yaml_cpp(${target})
endfunction()

# eyehand_rig_state_yaml_cpp(TARGET): yaml-cpp has no version macro, so the build
# fingerprint's yaml-cpp part (rig/plugin_api.h) cannot come from the compiler. It is
# computed here, in the project that compiles TARGET: the version its find_package(yaml-cpp)
# found and a SHA-256 over every header in that package's include directories, the headers
# TARGET's compiler reads. It reaches the compiler as EYEHAND_RIG_YAML_CPP. A plugin built
# against another yaml-cpp (another version, or the same version patched) differs here even
# when eyehand's installed headers say otherwise. eyehand_rig_plugin() calls it.
function(eyehand_rig_state_yaml_cpp target)
  eyehand_rig_yaml_cpp_fingerprint(fingerprint)
  target_compile_definitions(${target} PRIVATE "EYEHAND_RIG_YAML_CPP=\"${fingerprint}\"")
endfunction()

# eyehand_rig_yaml_cpp_fingerprint(OUT_VAR): the text eyehand_rig_state_yaml_cpp states, for a
# target built by a command of its own: "<version>, headers <SHA-256 of all> | NAME DIGEST | ..."
# (each header's first 16 hex digits, so that a mismatch names the header that differs).
function(eyehand_rig_yaml_cpp_fingerprint out_var)
  if(NOT TARGET yaml-cpp)
    find_package(yaml-cpp REQUIRED)
  endif()
  get_target_property(include_dirs yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
  set(digests "")
  set(per_header "")
  foreach(dir ${include_dirs})
    file(GLOB_RECURSE headers LIST_DIRECTORIES false RELATIVE ${dir} ${dir}/yaml-cpp/*.h)
    list(SORT headers)
    foreach(header ${headers})
      file(SHA256 ${dir}/${header} digest)
      string(APPEND digests "${header} ${digest}\n")
      string(SUBSTRING "${digest}" 0 16 short)
      string(APPEND per_header " | ${header} ${short}")
    endforeach()
  endforeach()
  if(digests STREQUAL "")
    message(FATAL_ERROR "eyehand_rig_state_yaml_cpp: no yaml-cpp/*.h under yaml-cpp's include directories '${include_dirs}'")
  endif()
  string(SHA256 headers_sha256 "${digests}")
  set(${out_var} "${yaml-cpp_VERSION}, headers ${headers_sha256}${per_header}" PARENT_SCOPE)
endfunction()

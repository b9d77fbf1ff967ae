# eyehand_rig_fingerprint_header(OUT_DIR): writes OUT_DIR/rig/build_fingerprint.h, the build
# fingerprint's interface part (rig/plugin_api.h): a hash over the rig headers whose types
# cross the plugin boundary, recomputed whenever one of them changes. (The yaml-cpp part is
# stated per target: eyehand_rig_state_yaml_cpp in cmake/rig_plugin.cmake.) Used by the main build and by the fuzz
# project, which compiles rig sources on its own.
set(EYEHAND_RIG_DIR ${CMAKE_CURRENT_LIST_DIR}/../rig)
function(eyehand_rig_fingerprint_header out_dir)
  set(headers
    plugin_api.h backend.h joint_group.h stereo_camera.h camera.h lifecycle.h status.h stamp.h params.h observation.h
    sim_clock.h target_placer.h ground_truth.h rig_clock.h joint_playback.h scene_config.h)
  set(digests "")
  set(per_header "")
  foreach(header ${headers})
    file(SHA256 ${EYEHAND_RIG_DIR}/${header} digest)
    string(APPEND digests "${header} ${digest}\n")
    string(SUBSTRING "${digest}" 0 16 short)
    string(APPEND per_header " | ${header} ${short}")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${EYEHAND_RIG_DIR}/${header})
  endforeach()
  string(SHA256 EYEHAND_RIG_INTERFACE_SHA256 "${digests}")
  # The whole hash first, then each header's own (its first 16 hex digits), so that a
  # mismatch names the header that differs.
  set(EYEHAND_RIG_INTERFACE_HEADERS "${EYEHAND_RIG_INTERFACE_SHA256}${per_header}")
  list(JOIN headers ", " EYEHAND_RIG_INTERFACE_HEADER_NAMES)
  configure_file(${EYEHAND_RIG_DIR}/build_fingerprint.h.in ${out_dir}/rig/build_fingerprint.h @ONLY)
endfunction()

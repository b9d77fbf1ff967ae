# eyehand::sim_backend — the simulated rig: the Bullet plant with its position servo and
# the EGL renderer behind the rig interface. An OBJECT library, so its self-registration
# (a static LinkedBackend) is linked into every program that names it.
add_library(eyehand_sim_backend OBJECT sim_backend.cc sim_components.cc camera_mount.cc scene_settings.cc
  scene_objects.cc scene_view.cc base_placement.cc
  physics_settings.cc joint_playback.cc command_modes.cc)
add_library(eyehand::sim_backend ALIAS eyehand_sim_backend)
target_link_libraries(eyehand_sim_backend
  PUBLIC eyehand_rig eyehand_sim eyehand_render
  PRIVATE nlohmann_json::nlohmann_json eyehand::warnings)

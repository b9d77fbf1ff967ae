# eyehand::render — headless OpenGL 3.3 core renderer of a model::RobotModel through EGL
# (Mesa surfaceless or device platform; no display, no GPU needed).
add_library(eyehand_render
  calibration_board.cc
  camera.cc
  egl_context.cc
  framebuffer.cc
  gpu_mesh.cc
  render_device.cc
  render_info.cc
  render_options.cc
  renderer.cc
  scene_geometry.cc
  sensor_noise.cc
  shader_program.cc
  tessellate.cc)
add_library(eyehand::render ALIAS eyehand_render)
target_include_directories(eyehand_render PUBLIC ${EYEHAND_SOURCE_DIR})
target_include_directories(eyehand_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(eyehand_render
  PUBLIC eyehand::model Eigen3::Eigen opencv_core opencv_imgproc nlohmann_json::nlohmann_json
  PRIVATE eyehand::image_files OpenGL::OpenGL OpenGL::EGL eyehand::warnings)

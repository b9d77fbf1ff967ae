# eyehand::serve — the live viewer in the browser (`eyehand serve`, `train --serve`): the
# rig's loop or a protocol's observer publishes to a feed, and an HTTP server (cpp-httplib,
# Debian's libcpp-httplib-dev) serves it to the page in page/, with three.js from Debian's
# libjs-three at its installed path.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(eyehand_serve STATIC
  live_feed.cc viewer_scene.cc link_poses.cc state_message.cc feed_publisher.cc rig_driver.cc watch_observer.cc
  viewer_server.cc)
add_library(eyehand::serve ALIAS eyehand_serve)
target_include_directories(eyehand_serve PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_serve
  PUBLIC eyehand::rig eyehand::model eyehand::vision eyehand::protocols opencv_core opencv_imgproc Threads::Threads
  PRIVATE PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json eyehand::image_files eyehand::warnings)
target_compile_definitions(eyehand_serve PRIVATE EYEHAND_SERVE_PAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/page")

# The live viewer: its feed, scene and server over HTTP (serve_tests), and the page in
# headless Chromium (serve_browser_tests; Release tree only, see tools/test_sanitizers.sh).
find_package(OpenSSL REQUIRED)  # base64 of the browser's screenshots (EVP_DecodeBlock)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

eyehand_add_test(serve_tests SOURCES viewer_test.cc
  LIBS eyehand::serve eyehand::sim_backend PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json opencv_imgcodecs
  LABELS serve)
target_include_directories(serve_tests PRIVATE ${EYEHAND_SOURCE_DIR})

eyehand_add_test(serve_browser_tests SOURCES viewer_browser_test.cc headless_browser.cc
  LIBS eyehand::serve eyehand::sim_backend eyehand::render OpenSSL::Crypto nlohmann_json::nlohmann_json opencv_imgcodecs
  LABELS serve PROPERTIES TIMEOUT 120)
target_include_directories(serve_browser_tests PRIVATE ${EYEHAND_SOURCE_DIR})
# The screenshot the README shows (assets/figures/serve_viewer.png) is written here.
target_compile_definitions(serve_browser_tests PRIVATE EYEHAND_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/tests")

# The program: `eyehand serve` until Ctrl-C.
eyehand_add_test(serve_program_tests SOURCES serve_program_test.cc LIBS eyehand::rig PkgConfig::CPP_HTTPLIB LABELS serve)
target_include_directories(serve_program_tests PRIVATE ${EYEHAND_SOURCE_DIR})
target_compile_definitions(serve_program_tests PRIVATE EYEHAND_PROGRAM="$<TARGET_FILE:eyehand>")
add_dependencies(serve_program_tests eyehand)

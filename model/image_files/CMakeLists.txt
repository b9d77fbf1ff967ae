# eyehand::image_files — images as bytes and files (PNG, JPEG, BMP) through OpenCV's
# imgcodecs, which live in a module of their own (libeyehand_image_codecs.so) loaded on first
# use: linked into the libraries, imgcodecs would cost every start of the program 0.11 s.
add_library(eyehand_image_files image_files.cc)
add_library(eyehand::image_files ALIAS eyehand_image_files)
target_include_directories(eyehand_image_files PUBLIC ${EYEHAND_SOURCE_DIR})
target_include_directories(eyehand_image_files SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(eyehand_image_files PUBLIC eyehand::core opencv_core PRIVATE eyehand::warnings)

eyehand_add_module(eyehand_image_codecs SOURCES image_codecs_module.cc LIBS opencv_core opencv_imgcodecs
  LOADED_BY eyehand_image_files)

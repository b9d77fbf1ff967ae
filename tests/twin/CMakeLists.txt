# The digital twin: its camera stream through the opencv backend, and the whole twin
# (a child `eyehand twin`) driven through its rig file by the eyehand program.
eyehand_add_test(twin_tests SOURCES frame_stream_test.cc LIBS eyehand::twin eyehand::rig eyehand::vision LABELS twin)
target_include_directories(twin_tests PRIVATE ${EYEHAND_SOURCE_DIR})

# One test binary per tests/protocols/<name>_test.cc.
file(GLOB EYEHAND_PROTOCOL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${EYEHAND_PROTOCOL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  eyehand_add_test(protocols_${name} SOURCES ${src} LIBS eyehand::protocols LABELS protocols)
endforeach()

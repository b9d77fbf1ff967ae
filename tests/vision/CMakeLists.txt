# Tests of eyehand::vision: one binary per <name>_test.cc, benchmarks per <name>_bench.cc.
# Synthetic frames come from synthetic_scene.h (OpenCV drawing with exact disk coverage).
file(GLOB EYEHAND_VISION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${EYEHAND_VISION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  eyehand_add_test(vision_${name} SOURCES ${src} LIBS eyehand::vision LABELS vision)
endforeach()
file(GLOB EYEHAND_VISION_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(src ${EYEHAND_VISION_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${name})  # vision_bench.cc -> bench_vision
  eyehand_add_benchmark(bench_${name} SOURCES ${src} LIBS eyehand::vision)
endforeach()

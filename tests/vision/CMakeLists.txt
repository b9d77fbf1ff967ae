# Tests of eyehand::vision: one binary per <name>_test.cc, benchmarks per <name>_bench.cc.
# Synthetic frames come from synthetic_scene.h (OpenCV drawing with exact disk coverage).
eyehand_add_folder_tests(PREFIX vision LIBS eyehand::vision LABELS vision)

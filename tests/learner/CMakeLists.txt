# One test binary per tests/learner/<name>_test.cc, one benchmark per <name>_bench.cc.
# The determinism test's scalar reference must never use a fused multiply-add, whatever flags
# the build passes; it calls SLEEF directly, as the library does.
set_source_files_properties(hebbian_determinism_test.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
eyehand_add_folder_tests(PREFIX learner LIBS eyehand::learner PkgConfig::SLEEF LABELS learner)

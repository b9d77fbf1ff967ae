# One test binary per tests/learner/<name>_test.cc, one benchmark per <name>_bench.cc.
# The determinism test's scalar reference must never use a fused multiply-add, whatever flags
# the build passes; it calls SLEEF directly, as the library does.
set_source_files_properties(hebbian_determinism_test.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
eyehand_add_folder_tests(PREFIX learner LIBS eyehand::learner PkgConfig::SLEEF LABELS learner)
# The learner tests run the networks' Eigen arithmetic in their own code (reference
# solutions, training loops): compiled at -O0 (EYEHAND_TEST_CODE_OPTIONS, the instrumented
# tree) they ran up to three times slower (Mlp.FitsSmoothPointingLikeMap 31 s), more than
# the compile time saved, so they keep the optimisation of the libraries.
if(EYEHAND_TEST_CODE_OPTIONS)
  set_property(TARGET learner_tests PROPERTY COMPILE_OPTIONS "")
endif()

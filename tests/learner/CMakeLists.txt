# One test binary per tests/learner/<name>_test.cc, one benchmark per <name>_bench.cc.
eyehand_add_folder_tests(PREFIX learner LIBS eyehand::learner LABELS learner)

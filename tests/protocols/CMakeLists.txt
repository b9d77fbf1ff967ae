# One test binary per tests/protocols/<name>_test.cc.
eyehand_add_folder_tests(PREFIX protocols LIBS eyehand::protocols LABELS protocols)

# The installed package used as a lab would use it (label `install`): cmake --install into
# a scratch prefix, out-of-tree builds against find_package(eyehand), the .deb unpacked.
add_test(NAME install_tree_out_of_tree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/tests/install_scratch)
add_test(NAME install_deb_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/tests/deb_scratch ${PROJECT_VERSION})
set_tests_properties(install_tree_out_of_tree install_deb_package PROPERTIES LABELS install TIMEOUT 600)
# Seconds: configure only, with no test or benchmark library (the packaging contract).
add_test(NAME install_minimal_configure
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/minimal_configure_test.sh ${EYEHAND_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/minimal_configure_scratch)
set_tests_properties(install_minimal_configure PROPERTIES LABELS install TIMEOUT 120)

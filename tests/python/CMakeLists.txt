# The Python module's tests (label `python`), run with pytest against build/python.
if(NOT TARGET eyehand_python)
  return()
endif()
add_executable(stage1_reference stage1_reference.cc)
target_link_libraries(stage1_reference PRIVATE eyehand::learner eyehand::warnings)
set_target_properties(stage1_reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

add_test(NAME python_module
  COMMAND ${EYEHAND_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES LABELS python TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${EYEHAND_PYTHON_DIR};EYEHAND_ASSETS_DIR=${EYEHAND_ASSETS_DIR};EYEHAND_TEST_FIXTURES=${EYEHAND_TEST_FIXTURES};EYEHAND_STAGE1_REFERENCE=$<TARGET_FILE:stage1_reference>;EYEHAND_PLANAR_URDF=${CMAKE_SOURCE_DIR}/tests/install/fk_program/planar_arm.urdf")

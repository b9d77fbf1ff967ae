# The layers the build keeps (label `layering`): every include of the libraries and the
# program against tests/layering/layers.txt, which README's Layout section quotes, and the
# check itself failing on planted back doors.
find_program(EYEHAND_LAYERS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EYEHAND_LAYERS_PYTHON)
  find_program(EYEHAND_LAYERS_PYTHON python3 REQUIRED)
endif()
add_test(NAME layering
  COMMAND ${EYEHAND_LAYERS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${EYEHAND_SOURCE_DIR}
          --readme ${EYEHAND_SOURCE_DIR}/README.md)
add_test(NAME layering_catches_a_back_door
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/plant_back_door.sh ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          ${CMAKE_CURRENT_SOURCE_DIR}/layers.txt)
set_tests_properties(layering layering_catches_a_back_door PROPERTIES LABELS layering TIMEOUT 60)

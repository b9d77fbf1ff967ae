# The documentation's own tests (label `docs`): the links of README.md and docs/ resolve,
# and docs/getting-started.md's shell blocks run as written against this build.
# Both scripts need only Python's standard library.
find_program(EYEHAND_DOCS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EYEHAND_DOCS_PYTHON)
  find_program(EYEHAND_DOCS_PYTHON python3 REQUIRED)
endif()

add_test(NAME docs_links
  COMMAND ${EYEHAND_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py ${EYEHAND_SOURCE_DIR})
set_tests_properties(docs_links PROPERTIES LABELS docs TIMEOUT 30)

# The page's commands call build/bin/eyehand and the Python module in build/python.
add_test(NAME docs_getting_started
  COMMAND ${EYEHAND_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_getting_started.py ${EYEHAND_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# Labelled python too: its Python block loads the module, which an instrumented build
# cannot load into python3, so the sanitizer tree leaves it out with the python tests.
set_tests_properties(docs_getting_started PROPERTIES LABELS "docs;python" TIMEOUT 300)

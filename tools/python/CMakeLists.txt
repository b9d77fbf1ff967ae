# The Python module `eyehand` (pybind11): the rig, vision, learner and robot model on
# NumPy arrays. Needs Debian's python3-dev, python3-numpy and pybind11-dev: without them
# configuring fails (a module and its tests that vanished silently would pass CI), unless
# -DEYEHAND_PYTHON=OFF says to build without it. In the build tree it is
# build/python/eyehand*.so (PYTHONPATH=build/python), installed into
# lib/python3/dist-packages beside the package.
# -DEYEHAND_PYTHON=OFF leaves it out (the sanitizer tree: an instrumented module cannot be
# loaded into Debian's uninstrumented interpreter, so its tests run in the Release tree).
option(EYEHAND_PYTHON "build the Python module (needs python3-dev, python3-numpy, pybind11-dev)" ON)
if(NOT EYEHAND_PYTHON)
  return()
endif()
# Debian's interpreter, which the packages above serve, unless one is named: a python3
# earlier on PATH (a virtual environment) may lack NumPy or the headers.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG QUIET)
if(NOT (Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "the Python module needs python3-dev, python3-numpy and pybind11-dev (tools/deps.txt): "
                      "install them, or configure with -DEYEHAND_PYTHON=OFF to build without the module and its tests")
endif()

include(GNUInstallDirs)
pybind11_add_module(eyehand_python MODULE
  module.cc status_errors.cc model_bindings.cc rig_bindings.cc vision_bindings.cc learner_bindings.cc)
target_compile_definitions(eyehand_python PRIVATE EYEHAND_VERSION="${PROJECT_VERSION}")
target_link_libraries(eyehand_python PRIVATE
  eyehand::rig eyehand::sim_backend eyehand::vision eyehand::learner eyehand::model)
set(EYEHAND_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set(EYEHAND_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
set(EYEHAND_INSTALL_PYTHONDIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
file(RELATIVE_PATH python_to_lib
  ${CMAKE_INSTALL_PREFIX}/${EYEHAND_INSTALL_PYTHONDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(eyehand_python PROPERTIES
  OUTPUT_NAME eyehand
  LIBRARY_OUTPUT_DIRECTORY ${EYEHAND_PYTHON_DIR}
  INSTALL_RPATH "$ORIGIN/${python_to_lib}")
install(TARGETS eyehand_python LIBRARY DESTINATION ${EYEHAND_INSTALL_PYTHONDIR} COMPONENT runtime)

add_subdirectory(protocols)
add_subdirectory(sweep)
add_subdirectory(twin)
add_subdirectory(serve)
add_subdirectory(eyehand)
add_subdirectory(python)  # the `eyehand` Python module, when pybind11 is found

add_subdirectory(protocols)
add_subdirectory(sweep)
add_subdirectory(eyehand)

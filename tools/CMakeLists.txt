add_subdirectory(protocols)
add_subdirectory(eyehand)

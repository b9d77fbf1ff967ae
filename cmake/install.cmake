# Installation and packaging: `cmake --install build --prefix P` installs the program,
# its plugins and assets, the public headers, the libraries and an exported CMake
# package (find_package(eyehand CONFIG) -> eyehand::model, eyehand::rig_api, ...);
# `cpack -G DEB` in the build folder makes a Debian package of the same tree.
#
# Libraries: shared, with SONAME libeyehand_X.so.MAJOR.MINOR (0.x: every minor release
# may change the ABI), so a PRIVATE dependency (Bullet, EGL, assimp, urdfdom) stays out
# of the exported link interface and users link only what the headers need.
# eyehand::rig_api (and the mock backend it serves) stays static and position-
# independent: every plugin links its own copy, so a plugin built against one eyehand
# release carries the interface code it was compiled with (the ABI tag checks the rest).
# The sim backend is an OBJECT library (its self-registration must be linked in, not
# left in an archive): exported as its object files, eyehand::sim_backend.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(EYEHAND_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/eyehand)
set(EYEHAND_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/eyehand)
# The plugin loader searches the lib folder beside the program's folder (bin/../lib).
set(EYEHAND_INSTALL_PLUGINDIR lib)

set(EYEHAND_SHARED_TARGETS
  eyehand_image_files eyehand_model eyehand_sim eyehand_render eyehand_vision eyehand_learner eyehand_rig eyehand_protocols eyehand_contract)
set(EYEHAND_STATIC_TARGETS eyehand_core eyehand_rig_api eyehand_rig_mock)
set(EYEHAND_OBJECT_TARGETS eyehand_sim_backend)

foreach(target ${EYEHAND_SHARED_TARGETS} ${EYEHAND_STATIC_TARGETS} ${EYEHAND_OBJECT_TARGETS})
  # eyehand_model -> eyehand::model
  string(REGEX REPLACE "^eyehand_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  # The folders name the source root as their include folder; installed, it is
  # include/eyehand (so `#include "model/robot_model.h"` works in both).
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    set(dirs)
  endif()
  set(wrapped)
  foreach(dir ${dirs})
    list(APPEND wrapped "$<BUILD_INTERFACE:${dir}>")
  endforeach()
  list(APPEND wrapped "$<INSTALL_INTERFACE:${EYEHAND_INSTALL_INCLUDEDIR}>")
  set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES ${wrapped})
  get_target_property(system_dirs ${target} INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  if(system_dirs)
    set(wrapped)
    foreach(dir ${system_dirs})
      list(APPEND wrapped "$<BUILD_INTERFACE:${dir}>")
    endforeach()
    set_property(TARGET ${target} PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${wrapped})
  endif()
endforeach()

foreach(target ${EYEHAND_SHARED_TARGETS})
  set_target_properties(${target} PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "$ORIGIN"
    DEFINE_SYMBOL "")  # no exports macro: nothing uses one, and objects stay ccache-identical
endforeach()

# A static library's PRIVATE dependencies appear in its link interface as LINK_ONLY;
# the warning flags are a build-time target only, so they are not exported.
foreach(target ${EYEHAND_STATIC_TARGETS} ${EYEHAND_OBJECT_TARGETS})
  get_target_property(libs ${target} INTERFACE_LINK_LIBRARIES)
  list(FILTER libs EXCLUDE REGEX "eyehand::warnings|eyehand_warnings")
  set_property(TARGET ${target} PROPERTY INTERFACE_LINK_LIBRARIES ${libs})
endforeach()

# The program and the plugins find the libraries relative to themselves.
file(RELATIVE_PATH EYEHAND_BIN_TO_LIB
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(eyehand PROPERTIES INSTALL_RPATH "$ORIGIN/${EYEHAND_BIN_TO_LIB}")
set_target_properties(eyehand_mock_plugin PROPERTIES INSTALL_RPATH "$ORIGIN")

install(TARGETS ${EYEHAND_SHARED_TARGETS} ${EYEHAND_STATIC_TARGETS}
  EXPORT eyehandTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT development
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS ${EYEHAND_OBJECT_TARGETS} EXPORT eyehandTargets
  OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/eyehand/objects COMPONENT development)
install(TARGETS eyehand RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS eyehand_mock_plugin LIBRARY DESTINATION ${EYEHAND_INSTALL_PLUGINDIR} COMPONENT runtime)

# The shipped assets (URDF, meshes, rig descriptions); the program looks for them in
# ../share/eyehand/assets beside its own folder before the source tree it was built from.
install(DIRECTORY ${EYEHAND_ASSETS_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/eyehand/assets COMPONENT runtime)
# The live viewer's page (`eyehand serve`), found the same way (bin/../share/eyehand/serve);
# three.js is Debian's libjs-three, read from its own installed path.
install(DIRECTORY ${EYEHAND_SOURCE_DIR}/tools/serve/page/ DESTINATION ${CMAKE_INSTALL_DATADIR}/eyehand/serve COMPONENT runtime)

# Public headers, keeping their source-tree paths (model/..., rig/..., tools/protocols/...).
foreach(folder model sim vision learner rig tools/protocols)
  install(DIRECTORY ${EYEHAND_SOURCE_DIR}/${folder}/ DESTINATION ${EYEHAND_INSTALL_INCLUDEDIR}/${folder}
    COMPONENT development FILES_MATCHING PATTERN "*.h"
    PATTERN "bullet_scene.h" EXCLUDE)  # internal to eyehand::sim: it includes Bullet
endforeach()

install(FILES ${EYEHAND_GENERATED_DIR}/rig/build_fingerprint.h DESTINATION ${EYEHAND_INSTALL_INCLUDEDIR}/rig
  COMPONENT development)
# eyehand_rig_plugin() for plugins built against the installed package.
install(FILES ${CMAKE_CURRENT_LIST_DIR}/rig_plugin.cmake ${CMAKE_CURRENT_LIST_DIR}/rig_plugin_exports.map
  DESTINATION ${EYEHAND_INSTALL_CMAKEDIR} COMPONENT development)

install(EXPORT eyehandTargets NAMESPACE eyehand:: DESTINATION ${EYEHAND_INSTALL_CMAKEDIR} COMPONENT development)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/eyehandConfig.cmake.in
  ${CMAKE_BINARY_DIR}/eyehandConfig.cmake INSTALL_DESTINATION ${EYEHAND_INSTALL_CMAKEDIR})
# 0.x: a minor release may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/eyehandConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/eyehandConfig.cmake ${CMAKE_BINARY_DIR}/eyehandConfigVersion.cmake
  DESTINATION ${EYEHAND_INSTALL_CMAKEDIR} COMPONENT development)

# --- Debian packages: cpack -G DEB makes two, from the install components ---
# eyehand: the program, its plugins, the shared libraries, the assets, the Python module;
# eyehand-dev: headers, static and object libraries, the CMake package, .so links.
set(CPACK_PACKAGE_NAME eyehand)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "eyehand maintainers <eyehand@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Simulator and learning platform for robot hand-eye coordination")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Depends: what dpkg-shlibdeps finds the binaries linked against, plus what is opened
# at run time and so invisible to it: Mesa's EGL vendor and software rasteriser.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_BINARY_DIR}/lib)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME eyehand)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "gnuplot-nox, python3-numpy, libjs-three")  # figures; the Python module; the viewer
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME eyehand-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# What the exported package's find_dependency() calls and public headers need.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "eyehand (= ${PROJECT_VERSION}), libeigen3-dev, libopencv-dev, libyaml-cpp-dev, nlohmann-json3-dev")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SHLIBDEPS OFF)  # no program of its own
include(CPack)

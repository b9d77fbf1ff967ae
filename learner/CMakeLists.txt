# eyehand::learner — networks and their training. Eigen only: no simulator, no OpenCV.
file(GLOB EYEHAND_LEARNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(eyehand_learner ${EYEHAND_LEARNER_SOURCES})
add_library(eyehand::learner ALIAS eyehand_learner)
target_include_directories(eyehand_learner PUBLIC ${EYEHAND_SOURCE_DIR})
# SLEEF (libsleef-dev): exp and log that do not depend on the CPU (learner/portable_math.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET GLOBAL sleef)
target_link_libraries(eyehand_learner PUBLIC eyehand::core Eigen3::Eigen PRIVATE PkgConfig::SLEEF eyehand::warnings)
# No fused multiply-add from contracted a * b + c, whatever -march a build uses: trained weights
# then depend only on the source and the seed, not on the CPU or its FMA unit (tested bit for
# bit against a scalar reference in tests/learner/hebbian_determinism_test.cc).
target_compile_options(eyehand_learner PRIVATE -ffp-contract=off)

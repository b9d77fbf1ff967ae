// The entry point an out-of-tree backend plugin exports (see README.md, "Writing a rig backend plugin").
//
// The plugin of backend NAME is a shared library named libeyehand_NAME_plugin.so
// (CMake: eyehand_rig_plugin(target NAME), cmake/rig_plugin.cmake) that defines
//
//   extern "C" const EyehandRigPluginV1* eyehand_rig_plugin_v1(void);
//
// returning a pointer to a static descriptor. The descriptor hands C++ objects
// across, so the plugin must be built like the program that loads it: the loader
// checks abi_version (the descriptor's own layout) and then the build fingerprint
// (the rig interface headers, the compiler, the C++ standard library and the
// versions of yaml-cpp, OpenCV and Eigen, each as the plugin's compiler saw them) and
// refuses a mismatch with a message naming the file and every part that differs.
#pragma once

#include "rig/backend.h"
#include "rig/build_fingerprint.h"  // generated: the interface header hash

#include <Eigen/Core>
#include <opencv2/core/version.hpp>

#include <cstdint>

namespace eyehand::rig {
// The layout of EyehandRigPluginV1. What the descriptor's objects are made of is the
// fingerprint's job; this changes only with the descriptor itself.
inline constexpr std::uint32_t kRigPluginAbiVersion = 4;  // 4: the build fingerprint
}  // namespace eyehand::rig

#define EYEHAND_RIG_STRINGIFY_(x) #x
#define EYEHAND_RIG_STRINGIFY(x) EYEHAND_RIG_STRINGIFY_(x)
#if defined(__clang__)
#define EYEHAND_RIG_COMPILER "clang " __clang_version__
#elif defined(__GNUC__)
#define EYEHAND_RIG_COMPILER "gcc " __VERSION__
#else
#define EYEHAND_RIG_COMPILER "unknown compiler"
#endif
#if defined(_GLIBCXX_RELEASE)
#define EYEHAND_RIG_STANDARD_LIBRARY \
  "libstdc++ " EYEHAND_RIG_STRINGIFY(_GLIBCXX_RELEASE) ", _GLIBCXX_USE_CXX11_ABI=" EYEHAND_RIG_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define EYEHAND_RIG_STANDARD_LIBRARY "libc++ " EYEHAND_RIG_STRINGIFY(_LIBCPP_VERSION) ", ABI " EYEHAND_RIG_STRINGIFY(_LIBCPP_ABI_VERSION)
#else
#define EYEHAND_RIG_STANDARD_LIBRARY "unknown standard library"
#endif
#define EYEHAND_RIG_EIGEN_VERSION                                                    \
  EYEHAND_RIG_STRINGIFY(EIGEN_WORLD_VERSION) "." EYEHAND_RIG_STRINGIFY(EIGEN_MAJOR_VERSION) "." \
      EYEHAND_RIG_STRINGIFY(EIGEN_MINOR_VERSION)
// yaml-cpp has no version macro: the project that compiles this unit states what it compiles
// against (eyehand_rig_state_yaml_cpp in cmake/rig_plugin.cmake, called by eyehand_rig_plugin).
#if defined(EYEHAND_RIG_YAML_CPP)
#define EYEHAND_RIG_YAML_CPP_FINGERPRINT EYEHAND_RIG_YAML_CPP
#else
#define EYEHAND_RIG_YAML_CPP_FINGERPRINT "not stated (build the plugin with eyehand_rig_plugin())"
#endif
// The fingerprint of the translation unit that expands it: a plugin's descriptor and
// the loader both use it, so each side states how it was built.
#define EYEHAND_RIG_BUILD_FINGERPRINT                                                                     \
  {                                                                                                       \
    EYEHAND_RIG_INTERFACE_SHA256, EYEHAND_RIG_COMPILER, EYEHAND_RIG_STANDARD_LIBRARY, EYEHAND_RIG_YAML_CPP_FINGERPRINT, \
        CV_VERSION, EYEHAND_RIG_EIGEN_VERSION                                                             \
  }

extern "C" {

// How a plugin (or the program) was built; every field a string, compared whole.
struct EyehandRigBuildFingerprint {
  const char* interface_headers;  // SHA-256 of the rig interface headers
  const char* compiler;           // "gcc 12.2.0"
  const char* standard_library;   // "libstdc++ 12, _GLIBCXX_USE_CXX11_ABI=1"
  const char* yaml_cpp;           // "0.7.0, headers <SHA-256 of its headers>"
  const char* opencv;             // "4.6.0"
  const char* eigen;              // "3.4.0"
};

struct EyehandRigPluginV1 {
  std::uint32_t abi_version;  // kRigPluginAbiVersion the plugin was built with
  const char* name;           // the backend name rig files use: "backend: <name>"
  const char* description;    // one line for `eyehand backends`
  // Creates the backend for one rig. Ownership passes to the caller, who deletes it
  // (virtual destructor) before unloading the library. Throws ConfigError for bad
  // parameters, std::runtime_error when the device cannot be opened.
  eyehand::rig::Backend* (*create)(const eyehand::rig::BackendContext& context);
  EyehandRigBuildFingerprint build;  // EYEHAND_RIG_BUILD_FINGERPRINT
};

// The symbol the loader looks up.
#define EYEHAND_RIG_PLUGIN_ENTRY_POINT "eyehand_rig_plugin_v1"
typedef const EyehandRigPluginV1* (*EyehandRigPluginEntryV1)(void);

}  // extern "C"

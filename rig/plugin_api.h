// The entry point an out-of-tree backend plugin exports (see README.md, "Writing a rig backend plugin").
//
// The plugin of backend NAME is a shared library named libeyehand_NAME_plugin.so
// (CMake: eyehand_rig_plugin(target NAME), cmake/rig_plugin.cmake) that defines
//
//   extern "C" const EyehandRigPluginV1* eyehand_rig_plugin_v1(void);
//
// returning a pointer to a static descriptor. The descriptor hands C++ objects across
// (the rig's classes, std::string and std::vector, cv::Mat, YAML::Node, Eigen matrices),
// so the plugin must agree with the program on how those are laid out. The loader checks
// abi_version (the descriptor's own layout) and then the build fingerprint, which states
// what decides those layouts, each as the plugin's compiler saw it: the rig interface
// headers (by hash, per header), the C++ standard library and its ABI macros, Eigen's
// version and alignment, the versions of OpenCV and yaml-cpp (yaml-cpp's headers by hash),
// and the size and alignment of every type that crosses the boundary. It refuses a
// mismatch with a message naming the file and every part, header or type that differs.
// Which compiler made the plugin is not part of it: clang against the same libstdc++ and
// headers lays everything out as gcc does, and the layouts say so.
#pragma once

#include "rig/backend.h"
#include "rig/build_fingerprint.h"  // generated: the interface header hashes

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/core/version.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::rig {
// The layout of EyehandRigPluginV1. What the descriptor's objects are made of is the
// fingerprint's job; this changes only with the descriptor itself.
inline constexpr std::uint32_t kRigPluginAbiVersion = 5;  // 5: layouts, ABI macros, per-header hashes; no compiler
}  // namespace eyehand::rig

#define EYEHAND_RIG_STRINGIFY_(x) #x
#define EYEHAND_RIG_STRINGIFY(x) EYEHAND_RIG_STRINGIFY_(x)
#if defined(_GLIBCXX_DEBUG)
#define EYEHAND_RIG_GLIBCXX_DEBUG "1"
#else
#define EYEHAND_RIG_GLIBCXX_DEBUG "0"
#endif
#if defined(_GLIBCXX_ASSERTIONS)
#define EYEHAND_RIG_GLIBCXX_ASSERTIONS "1"
#else
#define EYEHAND_RIG_GLIBCXX_ASSERTIONS "0"
#endif
#if defined(_GLIBCXX_RELEASE)
#define EYEHAND_RIG_STANDARD_LIBRARY                                                                 \
  "libstdc++ " EYEHAND_RIG_STRINGIFY(_GLIBCXX_RELEASE) ", _GLIBCXX_USE_CXX11_ABI=" EYEHAND_RIG_STRINGIFY( \
      _GLIBCXX_USE_CXX11_ABI) ", _GLIBCXX_DEBUG=" EYEHAND_RIG_GLIBCXX_DEBUG
#elif defined(_LIBCPP_VERSION)
#define EYEHAND_RIG_STANDARD_LIBRARY "libc++ " EYEHAND_RIG_STRINGIFY(_LIBCPP_VERSION) ", ABI " EYEHAND_RIG_STRINGIFY(_LIBCPP_ABI_VERSION)
#else
#define EYEHAND_RIG_STANDARD_LIBRARY "unknown standard library"
#endif
// Eigen's fixed-size types (Isometry3d, Vector4d) are aligned to EIGEN_MAX_STATIC_ALIGN_BYTES,
// which -mavx2 or -march=native raise from 16 to 32: the structs holding them grow.
#define EYEHAND_RIG_EIGEN                                                                                      \
  EYEHAND_RIG_STRINGIFY(EIGEN_WORLD_VERSION) "." EYEHAND_RIG_STRINGIFY(EIGEN_MAJOR_VERSION) "." EYEHAND_RIG_STRINGIFY( \
      EIGEN_MINOR_VERSION) ", EIGEN_MAX_STATIC_ALIGN_BYTES=" EYEHAND_RIG_STRINGIFY(EIGEN_MAX_STATIC_ALIGN_BYTES)      \
      ", EIGEN_MAX_ALIGN_BYTES=" EYEHAND_RIG_STRINGIFY(EIGEN_MAX_ALIGN_BYTES)
#if defined(EIGEN_VECTORIZE_AVX512)
#define EYEHAND_RIG_EIGEN_VECTORIZATION "AVX512"
#elif defined(EIGEN_VECTORIZE_AVX2)
#define EYEHAND_RIG_EIGEN_VECTORIZATION "AVX2"
#elif defined(EIGEN_VECTORIZE_AVX)
#define EYEHAND_RIG_EIGEN_VECTORIZATION "AVX"
#elif defined(EIGEN_VECTORIZE_SSE4_2)
#define EYEHAND_RIG_EIGEN_VECTORIZATION "SSE4.2"
#elif defined(EIGEN_VECTORIZE_SSE2)
#define EYEHAND_RIG_EIGEN_VECTORIZATION "SSE2"
#elif defined(EIGEN_VECTORIZE_NEON)
#define EYEHAND_RIG_EIGEN_VECTORIZATION "NEON"
#elif defined(EIGEN_VECTORIZE)
#define EYEHAND_RIG_EIGEN_VECTORIZATION "other"
#else
#define EYEHAND_RIG_EIGEN_VECTORIZATION "none"
#endif
// yaml-cpp has no version macro: the project that compiles this unit states what it compiles
// against (eyehand_rig_state_yaml_cpp in cmake/rig_plugin.cmake, called by eyehand_rig_plugin).
#if defined(EYEHAND_RIG_YAML_CPP)
#define EYEHAND_RIG_YAML_CPP_FINGERPRINT EYEHAND_RIG_YAML_CPP
#else
#define EYEHAND_RIG_YAML_CPP_FINGERPRINT "not stated (build the plugin with eyehand_rig_plugin())"
#endif
// The fingerprint of the translation unit that expands it: a plugin's descriptor and
// the loader both use it, so each side states how it was built.
#define EYEHAND_RIG_BUILD_FINGERPRINT                                                                                 \
  {                                                                                                                   \
    EYEHAND_RIG_INTERFACE_HEADERS, EYEHAND_RIG_STANDARD_LIBRARY, EYEHAND_RIG_YAML_CPP_FINGERPRINT, CV_VERSION,         \
        EYEHAND_RIG_EIGEN, ::eyehand::rig::abi::kTypeLayouts,                                                         \
        sizeof ::eyehand::rig::abi::kTypeLayouts / sizeof ::eyehand::rig::abi::kTypeLayouts[0],                        \
        "_GLIBCXX_ASSERTIONS=" EYEHAND_RIG_GLIBCXX_ASSERTIONS ", Eigen vectorisation " EYEHAND_RIG_EIGEN_VECTORIZATION \
  }

extern "C" {

// The size and alignment of one type that crosses the plugin boundary, in bytes.
struct EyehandRigTypeLayout {
  const char* name;
  std::uint32_t size;
  std::uint32_t align;
};

// How a plugin (or the program) was built. Compared part by part, except `stated`.
struct EyehandRigBuildFingerprint {
  const char* interface_headers;  // "<SHA-256 of all> | backend.h <16 hex> | ..." (the rig interface headers)
  const char* standard_library;   // "libstdc++ 12, _GLIBCXX_USE_CXX11_ABI=1, _GLIBCXX_DEBUG=0"
  const char* yaml_cpp;           // "0.7.0, headers <SHA-256 of all> | yaml-cpp/anchor.h <16 hex> | ..."
  const char* opencv;             // "4.6.0"
  const char* eigen;              // "3.4.0, EIGEN_MAX_STATIC_ALIGN_BYTES=16, EIGEN_MAX_ALIGN_BYTES=16"
  const EyehandRigTypeLayout* layouts;  // every type that crosses the boundary
  std::uint32_t layout_count;
  // What changes code but no layout, stated for the listing and not compared: each side's
  // inline code is its own (the version script exports nothing else), so they may differ.
  const char* stated;  // "_GLIBCXX_ASSERTIONS=0, Eigen vectorisation SSE2"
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

namespace eyehand::rig::abi {
#define EYEHAND_RIG_LAYOUT(...) EyehandRigTypeLayout{#__VA_ARGS__, sizeof(__VA_ARGS__), alignof(__VA_ARGS__)}
// Every type a call across the boundary passes, returns or derives from, and the library
// types inside them. Each side's own copy (inline, hidden in a plugin).
inline constexpr EyehandRigTypeLayout kTypeLayouts[] = {
    EYEHAND_RIG_LAYOUT(BackendContext), EYEHAND_RIG_LAYOUT(ComponentContext), EYEHAND_RIG_LAYOUT(Params),
    EYEHAND_RIG_LAYOUT(ConfigError), EYEHAND_RIG_LAYOUT(Status), EYEHAND_RIG_LAYOUT(SampleStamp),
    EYEHAND_RIG_LAYOUT(JointSpec), EYEHAND_RIG_LAYOUT(JointGroupSpec), EYEHAND_RIG_LAYOUT(JointGroupState),
    EYEHAND_RIG_LAYOUT(JointCommand), EYEHAND_RIG_LAYOUT(StereoSpec), EYEHAND_RIG_LAYOUT(StereoFrame),
    EYEHAND_RIG_LAYOUT(CameraSpec), EYEHAND_RIG_LAYOUT(CameraFrame), EYEHAND_RIG_LAYOUT(Component),
    EYEHAND_RIG_LAYOUT(JointGroup), EYEHAND_RIG_LAYOUT(StereoCamera), EYEHAND_RIG_LAYOUT(Camera),
    EYEHAND_RIG_LAYOUT(Backend), EYEHAND_RIG_LAYOUT(SimClock), EYEHAND_RIG_LAYOUT(TargetPlacer),
    EYEHAND_RIG_LAYOUT(GroundTruth), EYEHAND_RIG_LAYOUT(JointPlayback), EYEHAND_RIG_LAYOUT(RigClock),
    EYEHAND_RIG_LAYOUT(std::string), EYEHAND_RIG_LAYOUT(std::vector<double>),
    EYEHAND_RIG_LAYOUT(std::shared_ptr<int>), EYEHAND_RIG_LAYOUT(std::unique_ptr<JointGroup>),
    EYEHAND_RIG_LAYOUT(std::filesystem::path), EYEHAND_RIG_LAYOUT(std::optional<Eigen::Vector3d>),
    EYEHAND_RIG_LAYOUT(std::function<void()>), EYEHAND_RIG_LAYOUT(cv::Mat), EYEHAND_RIG_LAYOUT(cv::Rect),
    EYEHAND_RIG_LAYOUT(YAML::Node), EYEHAND_RIG_LAYOUT(Eigen::Vector3d), EYEHAND_RIG_LAYOUT(Eigen::Vector4d),
    EYEHAND_RIG_LAYOUT(Eigen::Isometry3d),
};
#undef EYEHAND_RIG_LAYOUT
}  // namespace eyehand::rig::abi

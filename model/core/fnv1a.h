// FNV-1a, 64 bit: the one implementation behind the saved-network checksum (learner), derived
// seeds and sweep point ids (rig, tools/sweep) and the rig-file hash of dump manifests.
// Header-only and dependency-free, on floor 0 (model/core) with everything every layer shares.
#pragma once

#include <cstddef>
#include <cstdint>

namespace eyehand {

// FNV-1a's offset basis and prime (64 bit).
inline constexpr std::uint64_t kFnv1a64OffsetBasis = 0xcbf29ce484222325ull;
inline constexpr std::uint64_t kFnv1a64Prime = 0x100000001b3ull;

// The hash of `size` bytes at `data`, continuing from `h` (pass a previous result to hash
// several pieces as one).
constexpr std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t h = kFnv1a64OffsetBasis) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= kFnv1a64Prime;
  }
  return h;
}

}  // namespace eyehand

// Seeds: every random draw in a backend derives from the rig's seed.
#pragma once

#include "model/core/fnv1a.h"

#include <cstdint>
#include <string>

namespace eyehand::rig {

// The rig seed mixed with a name (SplitMix64 of seed ^ FNV-1a(name)): independent,
// reproducible streams per component, per tick, per purpose.
std::uint64_t derive_seed(std::uint64_t seed, const std::string& name);

// FNV-1a, 64 bit (model/core/fnv1a.h), e.g. the hash dump manifests carry.
using eyehand::fnv1a64;

// The offset basis derived seeds and sweep point ids start from. It is not FNV's
// (14695981039346656037, of which it lacks the last digit), but every seed a rig derives and
// every sweep point id (the folder names a resumed sweep finds its points by) depends on it,
// so it stays.
inline constexpr std::uint64_t kSeedHashBasis = 1469598103934665603ull;

}  // namespace eyehand::rig

// Seeds: every random draw in a backend derives from the rig's seed.
#pragma once

#include <cstdint>
#include <string>

namespace eyehand::rig {

// The rig seed mixed with a name (SplitMix64 of seed ^ FNV-1a(name)): independent,
// reproducible streams per component, per tick, per purpose.
std::uint64_t derive_seed(std::uint64_t seed, const std::string& name);

// FNV-1a, 64 bit, of a byte string (also the hash dump manifests carry).
std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t h = 1469598103934665603ull);

}  // namespace eyehand::rig

#include "rig/seed.h"

namespace eyehand::rig {

std::uint64_t derive_seed(std::uint64_t seed, const std::string& name) {
  std::uint64_t x = seed ^ fnv1a64(name.data(), name.size(), kSeedHashBasis);
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace eyehand::rig

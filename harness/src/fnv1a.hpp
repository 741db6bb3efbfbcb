// FNV-1a (64 bit), the hash behind run ids and sweep digests: fixed by its definition, so ids
// stay the same across compilers, platforms and runs (std::hash promises none of that).
#pragma once

#include <cstdint>
#include <string_view>

namespace mapfbench {

inline constexpr uint64_t kFnv1aOffset = 1469598103934665603ULL;

// The hash of `s` continued from `h`, so a digest can be built piece by piece.
inline uint64_t fnv1a(std::string_view s, uint64_t h = kFnv1aOffset) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace mapfbench

// Counter-based randomness: every random choice is a pure hash of (seed, agent, timestep,
// purpose), so results never depend on thread count or evaluation order.
#pragma once

#include <cstdint>

namespace mapfbench {

// Purposes keep the streams of different decisions independent.
enum class RngPurpose : uint64_t {
  tie_break = 1,
  priority = 2,
  order = 3,
  generator = 4,
  lacam = 5,
  refine = 6,
  user = 100,
};

constexpr uint64_t mix64(uint64_t x) {
  // splitmix64 finaliser: a bijective avalanche mix.
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// counter_hash before its last argument: counter_hash(s, a, t, p, x) ==
// counter_hash_finish(counter_hash_prefix(s, a, t, p), x), so a caller hashing many `extra`
// values for one (seed, agent, timestep, purpose), e.g. PIBT's candidate cells, mixes the
// prefix once.
constexpr uint64_t counter_hash_prefix(uint64_t seed, uint64_t agent, uint64_t timestep,
                                       RngPurpose purpose) {
  uint64_t h = mix64(seed ^ 0x6a09e667f3bcc909ULL);
  h = mix64(h ^ agent);
  h = mix64(h ^ timestep);
  return mix64(h ^ static_cast<uint64_t>(purpose));
}
constexpr uint64_t counter_hash_finish(uint64_t prefix, uint64_t extra) {
  return mix64(prefix ^ extra);
}

constexpr uint64_t counter_hash(uint64_t seed, uint64_t agent, uint64_t timestep,
                                RngPurpose purpose, uint64_t extra = 0) {
  return counter_hash_finish(counter_hash_prefix(seed, agent, timestep, purpose), extra);
}

// Uniform in [0, 1) from a hash (53 mantissa bits).
constexpr double hash_to_unit(uint64_t h) { return double(h >> 11) * 0x1.0p-53; }

// A small sequential generator for planners that need a stream (e.g. LaCAM's node insertion);
// seeded from counter_hash so it is still a pure function of the seed and purpose.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias negligible for planning).
  uint64_t below(uint64_t n) {
    __extension__ using U128 = unsigned __int128;
    return static_cast<uint64_t>((static_cast<U128>(next()) * n) >> 64);
  }
  double unit() { return hash_to_unit(next()); }
  // For std::shuffle.
  using result_type = uint64_t;
  static constexpr uint64_t min() { return 0; }
  static constexpr uint64_t max() { return ~0ULL; }
  uint64_t operator()() { return next(); }

 private:
  uint64_t state_;
};

}  // namespace mapfbench

// The one source of randomness in the core: a seeded PCG32, so a seed fixes a world.
#pragma once
#include <cstdint>

namespace phago {

class Rng {
public:
  explicit Rng(uint64_t seed) {
    state_ = 0;
    next();
    state_ += seed + 0x853c49e6748fea9bULL;
    next();
  }
  uint32_t next() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + 1442695040888963407ULL;
    uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32 - rot) & 31));
  }
  uint64_t next64() {
    const uint64_t lo = next();
    return lo | uint64_t(next()) << 32;
  }
  float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); } // [0, 1)
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }

private:
  uint64_t state_;
};

} // namespace phago

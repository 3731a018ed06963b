// A seeded random source whose draws are the same on every platform and standard library.
#pragma once

#include <cstdint>
#include <random>

namespace qtree {

// Deterministic random numbers: std::mt19937_64 with our own (portable) draws.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  // Uniform integer in [0, n); n must be positive.
  uint64_t UniformIndex(uint64_t n);
  // Uniform real in [0, 1).
  double Uniform01();
  // Uniform real in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace qtree

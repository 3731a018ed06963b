// Portable random draws.
#include "common/rng.h"

namespace qtree {

uint64_t Rng::UniformIndex(uint64_t n) {
  // rejection sampling keeps the draw unbiased
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do {
    x = engine_();
  } while (x >= limit);
  return x % n;
}

double Rng::Uniform01() {
  // 53 random bits into the mantissa
  return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace qtree

// The random stream of the plant. ACSL's UNIF cannot be reproduced, so every port of
// the model draws from SplitMix64 (DESIGN §3) and gets the same flights from a seed.
//
// Thread safety: a value; one stream per thread.
#pragma once

#include <cstdint>

namespace augur::plant {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t Next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  // ACSL's UNIF(a, b): uniform in [a, b) from the top 53 bits.
  double Uniform(double a, double b) {
    const double u = static_cast<double>(Next() >> 11) * 0x1.0p-53;
    return a + (b - a) * u;
  }

 private:
  std::uint64_t state_;
};

}  // namespace augur::plant

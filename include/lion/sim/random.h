#pragma once
/// Deterministic random numbers for the simulator: the same seed gives the same sequence on
/// every platform (xoshiro256** seeded by SplitMix64, and our own distributions, because
/// std::normal_distribution is implementation-defined).
#include <cmath>
#include <cstdint>

namespace lion::sim {

/// Mixes a seed with a stream name into an independent seed (SplitMix64 over FNV-1a).
std::uint64_t deriveSeed(std::uint64_t seed, const char* stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  /// Next 64 random bits (xoshiro256**).
  std::uint64_t bits() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(bits() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Marsaglia polar method, both values used).
  double normal();
  double normal(double sigma) { return sigma * normal(); }
  bool bernoulli(double p) { return uniform() < p; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace lion::sim

#pragma once
/// Deterministic random numbers for the simulator: the same seed gives the same sequence on
/// every platform (std::mt19937_64 is specified bit-exactly; the distributions below are
/// ours because std::normal_distribution is implementation-defined).
#include <cmath>
#include <cstdint>
#include <random>

namespace lion::sim {

/// Mixes a seed with a stream name into an independent seed (SplitMix64 over FNV-1a).
std::uint64_t deriveSeed(std::uint64_t seed, const char* stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller, both values used).
  double normal();
  double normal(double sigma) { return sigma * normal(); }
  bool bernoulli(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace lion::sim

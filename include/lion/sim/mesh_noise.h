#pragma once
/// Seeded gradient (Perlin) noise and fractal sums of it, for rock roughness and floor
/// unevenness. Pure functions of (position, seed): deterministic on every platform.
#include <cstdint>

namespace lion::sim {

/// 2-D / 3-D gradient noise with unit lattice spacing, roughly in [-1, 1], zero on the lattice.
double gradientNoise2(double x, double y, std::uint64_t seed);
double gradientNoise3(double x, double y, double z, std::uint64_t seed);

/// Fractal sum of octaves: octave k has wavelength wavelength / 2^k [m] and amplitude
/// amplitude * persistence^k [m]; each octave uses its own derived seed.
struct FractalNoise {
  double amplitude = 0.1;   ///< [m]
  double wavelength = 4.0;  ///< [m]
  int octaves = 4;
  double persistence = 0.5;
  std::uint64_t seed = 0;

  double eval2(double x, double y) const;
  double eval3(double x, double y, double z) const;
  /// Upper bound of |eval| (sum of the octave amplitudes).
  double bound() const;
};

/// Integer hash (SplitMix64 finaliser), for lattice gradients and derived seeds.
std::uint64_t mixHash(std::uint64_t x);

}  // namespace lion::sim

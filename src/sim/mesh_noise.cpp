#include "lion/sim/mesh_noise.h"

#include <cmath>

namespace lion::sim {
namespace {

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
double lerp(double a, double b, double t) { return a + t * (b - a); }

std::uint64_t latticeHash(std::int64_t i, std::int64_t j, std::int64_t k, std::uint64_t seed) {
  std::uint64_t h = mixHash(seed ^ 0x9E3779B97F4A7C15ULL);
  h = mixHash(h ^ static_cast<std::uint64_t>(i));
  h = mixHash(h ^ static_cast<std::uint64_t>(j));
  return mixHash(h ^ static_cast<std::uint64_t>(k));
}

// Dot product of one of 12 cube-edge gradients (3-D) with the offset.
double grad3(std::uint64_t h, double x, double y, double z) {
  switch (h % 12) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
  }
}

// One of 8 unit gradients (2-D).
double grad2(std::uint64_t h, double x, double y) {
  constexpr double s = 0.70710678118654752;
  switch (h % 8) {
    case 0: return x;
    case 1: return -x;
    case 2: return y;
    case 3: return -y;
    case 4: return s * (x + y);
    case 5: return s * (x - y);
    case 6: return s * (-x + y);
    default: return s * (-x - y);
  }
}

}  // namespace

std::uint64_t mixHash(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double gradientNoise2(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
  const double dx = x - fx, dy = y - fy;
  const double u = fade(dx), v = fade(dy);
  const double n00 = grad2(latticeHash(i, j, 0, seed), dx, dy);
  const double n10 = grad2(latticeHash(i + 1, j, 0, seed), dx - 1.0, dy);
  const double n01 = grad2(latticeHash(i, j + 1, 0, seed), dx, dy - 1.0);
  const double n11 = grad2(latticeHash(i + 1, j + 1, 0, seed), dx - 1.0, dy - 1.0);
  return 1.4 * lerp(lerp(n00, n10, u), lerp(n01, n11, u), v);
}

double gradientNoise3(double x, double y, double z, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy), k = static_cast<std::int64_t>(fz);
  const double dx = x - fx, dy = y - fy, dz = z - fz;
  const double u = fade(dx), v = fade(dy), w = fade(dz);
  double c[2][2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int d = 0; d < 2; ++d) c[a][b][d] = grad3(latticeHash(i + a, j + b, k + d, seed), dx - a, dy - b, dz - d);
  const double x00 = lerp(c[0][0][0], c[1][0][0], u), x10 = lerp(c[0][1][0], c[1][1][0], u);
  const double x01 = lerp(c[0][0][1], c[1][0][1], u), x11 = lerp(c[0][1][1], c[1][1][1], u);
  return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

double FractalNoise::eval2(double x, double y) const {
  double sum = 0.0, amp = amplitude, freq = 1.0 / wavelength;
  for (int k = 0; k < octaves; ++k) {
    sum += amp * gradientNoise2(x * freq, y * freq, mixHash(seed + static_cast<std::uint64_t>(k)));
    amp *= persistence;
    freq *= 2.0;
  }
  return sum;
}

double FractalNoise::eval3(double x, double y, double z) const {
  double sum = 0.0, amp = amplitude, freq = 1.0 / wavelength;
  for (int k = 0; k < octaves; ++k) {
    sum += amp * gradientNoise3(x * freq, y * freq, z * freq, mixHash(seed + static_cast<std::uint64_t>(k)));
    amp *= persistence;
    freq *= 2.0;
  }
  return sum;
}

double FractalNoise::bound() const {
  double sum = 0.0, amp = amplitude;
  for (int k = 0; k < octaves; ++k) {
    sum += amp;
    amp *= persistence;
  }
  return sum;
}

}  // namespace lion::sim

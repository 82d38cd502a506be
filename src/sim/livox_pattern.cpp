#include "lion/sim/livox_pattern.h"

#include <cmath>

namespace lion::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
/// Elevation phase of each line, in sweep periods: spread so that the four lines sit at
/// different heights at any instant.
constexpr double kLinePhase[LivoxMid360Pattern::kLines] = {0.0, 0.5, 0.25, 0.75};
/// Fractional part in [0, 1) of a product evaluated without losing the fraction for large t
/// (t of a ROS clock, ~1e9 s, times ~1e2 Hz would leave no fractional digits): t = whole
/// seconds + remainder, each multiplied separately.
double cycles(double t, double hz) {
  const double whole = std::floor(t);
  const double a = whole * hz, b = (t - whole) * hz;
  const double x = (a - std::floor(a)) + b;
  return x - std::floor(x);
}
}  // namespace

LivoxBeam LivoxMid360Pattern::beam(double t, int line) {
  const int l = ((line % kLines) + kLines) % kLines;
  LivoxBeam b;
  double rev = cycles(t, kRotorHz) + 0.25 * l;
  rev -= std::floor(rev);
  b.azimuth = 2.0 * kPi * rev;
  double u = cycles(t, kSweepHz) + kLinePhase[l];
  u -= std::floor(u);
  const double tri = u < 0.5 ? 2.0 * u : 2.0 - 2.0 * u;  // 0 -> 1 -> 0 over one period
  b.elevation = (kMinElevationDeg + (kMaxElevationDeg - kMinElevationDeg) * tri) * kDeg;
  return b;
}

double LivoxMid360Pattern::firingStep() {
  const double d_az = 2.0 * kPi * kRotorHz * kFiringPeriod;  // at the horizon
  const double d_el = 2.0 * (kMaxElevationDeg - kMinElevationDeg) * kDeg * kSweepHz * kFiringPeriod;
  return std::sqrt(d_az * d_az + d_el * d_el);
}

}  // namespace lion::sim

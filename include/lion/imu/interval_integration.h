#pragma once
/// Pre-integration over an arbitrary interval [t0, t1] (keyframe times need not be sample
/// times) from time-sorted IMU samples, with the reading model of ImuPropagator: the
/// interval is split at the sample times inside it, and each piece [a, b] holds the linear
/// interpolation of the samples around it evaluated at (a + b) / 2 (outside the samples'
/// span, the nearest sample is held). Second order with the mid-step-rotation
/// pre-integration, so the smoother's IMU factor and the IMU-rate output agree.
#include <cstddef>
#include <iterator>

#include "lion/core/types.h"
#include "lion/imu/preintegration.h"
#include "lion/imu/sample_interpolation.h"

namespace lion {

/// Integrates [t0, t1] into pre (which is not reset). Samples: [begin, end), sorted by
/// increasing time and finite (see imu_sanity.h; a stray duplicate or out-of-order sample
/// is skipped, never integrated backwards). Returns the number of pieces
/// integrated (0 when t1 <= t0 or there are no samples).
template <class It>
std::size_t integrateInterval(Preintegration& pre, It begin, It end, double t0, double t1) {
  if (!(t1 > t0) || begin == end) return 0;
  // Pieces end at the sample times inside (t0, t1), then at t1; `next` is the first sample
  // after the piece start. Samples not after the start (duplicates, out of order) are
  // skipped, so every piece has positive length and the pieces sum to t1 - t0.
  It next = begin;
  std::size_t pieces = 0;
  double a = t0;
  while (a < t1) {
    while (next != end && next->t <= a) ++next;
    const double b = (next != end && next->t < t1) ? next->t : t1;
    const ImuSample m = interpolateSample(begin, end, next, 0.5 * (a + b));
    pre.integrate(m.acc_B, m.omega_B, b - a);
    ++pieces;
    a = b;
  }
  return pieces;
}

}  // namespace lion

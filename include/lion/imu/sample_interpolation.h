#pragma once
/// Linear interpolation of IMU readings between samples (held constant beyond the ends).
#include "lion/core/types.h"

namespace lion {

/// Reading at time t between samples a and b (alpha clamped to [0, 1]; b held if b.t <= a.t).
inline ImuSample lerpSample(const ImuSample& a, const ImuSample& b, double t) {
  if (!(b.t > a.t)) return ImuSample{t, b.acc_B, b.omega_B};  // degenerate pair: hold b
  double alpha = (t - a.t) / (b.t - a.t);
  alpha = alpha < 0.0 ? 0.0 : (alpha > 1.0 ? 1.0 : alpha);
  return ImuSample{t, a.acc_B + alpha * (b.acc_B - a.acc_B), a.omega_B + alpha * (b.omega_B - a.omega_B)};
}

/// Reading at t from sorted samples [begin, end), where `next` is the first sample with
/// time > t's piece start (end when none). Before the first / after the last sample the
/// nearest one is held.
template <class It>
ImuSample interpolateSample(It begin, It end, It next, double t) {
  if (next == end) {
    ImuSample s = *std::prev(end);
    s.t = t;
    return s;
  }
  if (next == begin) {
    ImuSample s = *begin;
    s.t = t;
    return s;
  }
  return lerpSample(*std::prev(next), *next, t);
}

}  // namespace lion

#include "lion/estimator/imu_buffer.h"

#include <algorithm>

namespace lion {

void ImuBuffer::dropBefore(double t) {
  // Keep the last sample with t_i <= t: it holds over t.
  while (samples_.size() >= 2 && samples_[1].t <= t) samples_.pop_front();
}

std::size_t ImuBuffer::integrate(double a, double b, const PieceFn& f) const {
  if (samples_.empty() || !(a < b)) return 0;
  // First sample whose hold interval reaches past a.
  auto it = std::upper_bound(samples_.begin(), samples_.end(), a,
                             [](double t, const ImuSample& s) { return t < s.t; });
  std::size_t i = (it == samples_.begin()) ? 0 : static_cast<std::size_t>(it - samples_.begin()) - 1;
  std::size_t pieces = 0;
  double t = a;
  while (t < b) {
    const double hold_end = (i + 1 < samples_.size()) ? samples_[i + 1].t : b;
    const double end = std::min(b, std::max(hold_end, t));
    if (end > t) {
      f(samples_[i].acc_B, samples_[i].omega_B, t, end - t);
      ++pieces;
      t = end;
    }
    if (i + 1 < samples_.size()) {
      ++i;
    } else if (t < b) {
      // Past the last sample: the last reading holds until b.
      f(samples_[i].acc_B, samples_[i].omega_B, t, b - t);
      ++pieces;
      t = b;
    }
  }
  return pieces;
}

}  // namespace lion

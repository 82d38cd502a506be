#pragma once
/// Recent IMU samples, with integration over arbitrary time intervals. A sample at t_i is
/// held constant over [t_i, t_{i+1}) (zero-order hold); the first sample also covers the
/// time just before it, the last one the time after it (until the next sample arrives).
#include <deque>
#include <functional>

#include "lion/core/types.h"

namespace lion {

class ImuBuffer {
 public:
  void push(const ImuSample& s) { samples_.push_back(s); }
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  const ImuSample& front() const { return samples_.front(); }
  const ImuSample& back() const { return samples_.back(); }
  double latestTime() const { return samples_.empty() ? -1e300 : samples_.back().t; }
  const std::deque<ImuSample>& samples() const { return samples_; }

  /// Drops samples no longer needed to integrate from time t on (keeps the one holding at t).
  void dropBefore(double t);

  /// Calls f(acc_B, omega_B, t_start, dt) for each held piece of [a, b] (a < b), in order.
  /// Returns the number of pieces (0 when the buffer is empty or a >= b).
  using PieceFn = std::function<void(const Vec3& acc_B, const Vec3& omega_B, double t_start, double dt)>;
  std::size_t integrate(double a, double b, const PieceFn& f) const;

 private:
  std::deque<ImuSample> samples_;
};

}  // namespace lion

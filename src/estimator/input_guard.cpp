#include "lion/core/log_time.h"
#include "lion/estimator/input_guard.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace lion {

const char* toString(InputVerdict v) {
  switch (v) {
    case InputVerdict::kAccept: return "accepted";
    case InputVerdict::kDuplicate: return "duplicate timestamp";
    case InputVerdict::kOutOfOrder: return "out-of-order timestamp";
    case InputVerdict::kInvalid: return "invalid (NaN/Inf or empty)";
  }
  return "?";
}

double StreamStats::rate() const {
  const double span = last_t - first_t;
  return (accepted > 1 && span > 0.0) ? static_cast<double>(accepted - 1) / span : 0.0;
}

namespace {
constexpr std::size_t kLearnedIntervals = 15;  ///< the period is the median of this many intervals
}

StreamGuard::StreamGuard(std::string name, double gap_threshold) : gap_threshold_(gap_threshold) {
  stats_.name = std::move(name);
}

StreamGuard StreamGuard::learning(std::string name, double min_gap, double factor) {
  StreamGuard g(std::move(name), min_gap);
  g.factor_ = factor;
  return g;
}

double StreamGuard::gapThreshold() const {
  if (factor_ <= 0.0) return gap_threshold_;
  if (intervals_.size() < 2) return std::numeric_limits<double>::infinity();
  return std::max(gap_threshold_, factor_ * stats_.period);
}

void StreamGuard::learn(double dt) {
  if (factor_ <= 0.0) return;
  intervals_.push_back(dt);
  if (intervals_.size() > kLearnedIntervals) intervals_.pop_front();
  std::vector<double> v(intervals_.begin(), intervals_.end());
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  stats_.period = v[v.size() / 2];
}

InputVerdict StreamGuard::check(double t, bool payload_valid) {
  InputVerdict v = InputVerdict::kAccept;
  std::size_t* counter = nullptr;
  if (!std::isfinite(t) || !payload_valid) {
    v = InputVerdict::kInvalid;
    counter = &stats_.invalid;
  } else if (stats_.accepted > 0 && t == stats_.last_t) {
    v = InputVerdict::kDuplicate;
    counter = &stats_.duplicates;
  } else if (stats_.accepted > 0 && t < stats_.last_t) {
    v = InputVerdict::kOutOfOrder;
    counter = &stats_.out_of_order;
  }
  if (counter) {
    ++*counter;
    if (drop_log_.allow(t)) {
      const std::string last =
          stats_.accepted > 0 ? fmt::format("last accepted {:.6f}", stats_.last_t) : std::string("none accepted yet");
      spdlog::warn("{} input at {} dropped: {} ({}; {} so far){}", stats_.name, sinceStartAndStamp(t, 6), toString(v), last, *counter,
                   drop_log_.suppressedNote());
    }
    return v;
  }
  if (stats_.accepted == 0) {
    stats_.first_t = t;
  } else {
    const double dt = t - stats_.last_t;
    const double threshold = gapThreshold();
    stats_.max_gap = std::max(stats_.max_gap, dt);
    stats_.in_gap = dt > threshold;
    if (stats_.in_gap) {
      ++stats_.gaps;
      if (gap_log_.allow(t)) {
        spdlog::warn("{} gap of {:.3f} s before {} (threshold {:.3f} s; {} so far){}", stats_.name, dt, sinceStartAndStamp(t, 6),
                     threshold, stats_.gaps, gap_log_.suppressedNote());
      }
    } else {
      learn(dt);  // a gap does not teach the period
    }
  }
  stats_.last_t = t;
  ++stats_.accepted;
  return v;
}

bool isFinite(const ImuSample& s) { return std::isfinite(s.t) && s.acc_B.allFinite() && s.omega_B.allFinite(); }

bool isFinite(const WheelSample& s) {
  return std::isfinite(s.t) && std::isfinite(s.v_forward) && std::isfinite(s.yaw_rate) && std::isfinite(s.var_v_forward) &&
         std::isfinite(s.var_yaw_rate);
}

}  // namespace lion

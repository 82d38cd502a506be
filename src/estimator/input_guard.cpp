#include "lion/estimator/input_guard.h"

#include <spdlog/spdlog.h>

#include <cmath>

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

StreamGuard::StreamGuard(std::string name, double gap_threshold) : gap_threshold_(gap_threshold) {
  stats_.name = std::move(name);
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
    // Log the first few of each kind, then every 1000th, so a flood cannot drown the log.
    if (*counter <= 5 || *counter % 1000 == 0) {
      spdlog::warn("{} input at t={:.6f} dropped: {} (last accepted {:.6f}; {} so far)", stats_.name, t, toString(v),
                   stats_.last_t, *counter);
    }
    return v;
  }
  if (stats_.accepted == 0) {
    stats_.first_t = t;
  } else {
    const double dt = t - stats_.last_t;
    stats_.max_gap = std::max(stats_.max_gap, dt);
    stats_.in_gap = dt > gap_threshold_;
    if (stats_.in_gap) {
      ++stats_.gaps;
      spdlog::warn("{} gap of {:.3f} s before t={:.6f} (threshold {:.3f} s)", stats_.name, dt, t, gap_threshold_);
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

#include "lion/core/log_time.h"
#include "lion/imu/imu_sanity.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace lion {
namespace {
constexpr double kSameTime = 1e-9;  ///< [s], ROS stamps are integer nanoseconds

bool shouldLog(std::size_t count) { return count <= 5 || count % 1000 == 0; }
}  // namespace

std::string ImuCheckLimits::validate() const {
  if (!(gap.max_interval > 0.0)) return "gap max_interval must be > 0";
  if (!(saturation.accel > 0.0) || !(saturation.gyro > 0.0)) return "saturation limits must be > 0";
  return "";
}

std::string describeImuIssues(std::uint32_t issues) {
  static const std::pair<ImuIssue, const char*> kNames[] = {
      {kImuNonFinite, "non_finite"}, {kImuDuplicate, "duplicate"},          {kImuOutOfOrder, "out_of_order"},
      {kImuGap, "gap"},              {kImuAccelSaturated, "accel_saturated"}, {kImuGyroSaturated, "gyro_saturated"}};
  std::string out;
  for (const auto& [bit, name] : kNames) {
    if ((issues & bit) == 0u) continue;
    if (!out.empty()) out += ",";
    out += name;
  }
  return out;
}

ImuSampleCheck checkImuSample(const ImuSample& s, const ImuSample* previous, const ImuCheckLimits& limits) {
  ImuSampleCheck c;
  if (!std::isfinite(s.t) || !s.acc_B.allFinite() || !s.omega_B.allFinite()) {
    c.issues |= kImuNonFinite;
    return c;
  }
  if (previous != nullptr) {
    c.dt = s.t - previous->t;
    if (std::abs(c.dt) <= kSameTime) {
      c.issues |= kImuDuplicate;
    } else if (c.dt < 0.0) {
      c.issues |= kImuOutOfOrder;
    } else if (limits.gap.isGap(c.dt)) {
      c.issues |= kImuGap;
    }
  }
  if (limits.saturation.accelSaturated(s.acc_B)) c.issues |= kImuAccelSaturated;
  if (limits.saturation.gyroSaturated(s.omega_B)) c.issues |= kImuGyroSaturated;
  return c;
}

ImuSampleCheck ImuSanityMonitor::check(const ImuSample& s) {
  const ImuSampleCheck c = checkImuSample(s, last_ ? &*last_ : nullptr, limits_);
  ImuSanityCounters& n = counters_;
  if (c.has(kImuNonFinite) && shouldLog(++n.non_finite)) {
    spdlog::warn("IMU: non-finite sample ({} so far) dropped", n.non_finite);
  }
  if (c.has(kImuDuplicate) && shouldLog(++n.duplicate)) {
    spdlog::warn("IMU: duplicated timestamp {:.9f} ({} so far) dropped", s.t, n.duplicate);
  }
  if (c.has(kImuOutOfOrder) && shouldLog(++n.out_of_order)) {
    spdlog::warn("IMU: out-of-order sample {}, {:.6f} s before the previous ({} so far) dropped", sinceStartAndStamp(s.t, 6), -c.dt,
                 n.out_of_order);
  }
  if (!c.usable()) return c;
  if (c.has(kImuGap) && shouldLog(++n.gaps)) {
    spdlog::warn("IMU: gap of {:.3f} s before {} (max {:.3f} s; {} so far)", c.dt, sinceStartAndStamp(s.t, 6), limits_.maxInterval(),
                 n.gaps);
  }
  if (c.has(kImuAccelSaturated) && shouldLog(++n.accel_saturated)) {
    spdlog::warn("IMU: accelerometer saturated at {} ({} so far)", sinceStartAndStamp(s.t, 6), n.accel_saturated);
  }
  if (c.has(kImuGyroSaturated) && shouldLog(++n.gyro_saturated)) {
    spdlog::warn("IMU: gyroscope saturated at {} ({} so far)", sinceStartAndStamp(s.t, 6), n.gyro_saturated);
  }
  ++n.accepted;
  n.max_interval = std::max(n.max_interval, c.dt);
  last_ = s;
  return c;
}

}  // namespace lion

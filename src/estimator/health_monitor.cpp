#include "lion/estimator/health_monitor.h"

#include <algorithm>
#include <cstdio>

namespace lion {

HealthMonitor::HealthMonitor(const HealthConfig& config) : config_(config) {}

void HealthMonitor::start(double t) {
  started_ = true;
  last_lidar_t_ = t;
  last_kf_t_ = t;
  have_kf_velocity_ = false;
  starving_ = false;
}

void HealthMonitor::closeLidarStretch(double t) {
  const double d = t - last_lidar_t_;
  totals_.longest_without_lidar = std::max(totals_.longest_without_lidar, d);
  if (d > config_.max_dead_reckoning) {
    ++totals_.dead_reckoning_episodes;
    totals_.time_without_lidar += d;
  }
}

std::string HealthMonitor::keyframe(double t, bool lidar_used, const Vec3& v_W) {
  if (!started_) start(t);
  const double dt = t - last_kf_t_;
  totals_.longest_keyframe_interval = std::max(totals_.longest_keyframe_interval, dt);
  if (lidar_used) {
    closeLidarStretch(t);
    last_lidar_t_ = t;
  }
  std::string why;
  char buf[160];
  const double speed = v_W.norm();
  totals_.max_speed = std::max(totals_.max_speed, speed);
  if (speed > config_.max_speed) {
    std::snprintf(buf, sizeof(buf), "speed %.1f m/s above health.max_speed %.1f m/s", speed, config_.max_speed);
    why = buf;
  } else if (have_kf_velocity_ && dt > 1e-3) {
    const double acc = (v_W - last_v_W_).norm() / dt;
    totals_.max_acceleration = std::max(totals_.max_acceleration, acc);
    if (acc > config_.max_acceleration) {
      std::snprintf(buf, sizeof(buf), "acceleration %.1f m/s^2 above health.max_acceleration %.1f m/s^2", acc,
                    config_.max_acceleration);
      why = buf;
    }
  }
  if (!why.empty()) ++totals_.implausible_motion;
  last_kf_t_ = t;
  last_v_W_ = v_W;
  have_kf_velocity_ = true;
  starving_ = false;
  return why;
}

bool HealthMonitor::starving(double t) {
  if (!started_ || t - last_kf_t_ <= config_.max_keyframe_interval) return false;
  if (!starving_) ++totals_.starvation_episodes;
  starving_ = true;
  return true;
}

HealthTotals HealthMonitor::finish(double t) {
  if (started_ && t > last_lidar_t_) {
    closeLidarStretch(t);
    last_lidar_t_ = t;  // finish() twice does not count the stretch twice
  }
  if (started_) totals_.longest_keyframe_interval = std::max(totals_.longest_keyframe_interval, t - last_kf_t_);
  return totals_;
}

}  // namespace lion

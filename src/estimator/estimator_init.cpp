// Initialization from the first InitConfig::static_duration seconds of IMU data.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <vector>

#include "estimator_impl.h"
#include "lion/core/log_time.h"
#include "lion/imu/static_init.h"
#include <cmath>

namespace lion {

void Estimator::Impl::decideAccelUnit() {
  // At rest the accelerometer reads gravity: about 9.8 in m/s^2, about 1 in g. In between
  // (or moving hard) the readings stay as they are; the initializer then reports the magnitude.
  Vec3 mean = Vec3::Zero();
  for (const ImuSample& s : imu.samples()) mean += s.acc_B;
  mean /= static_cast<double>(imu.size());
  const double g = mean.norm();
  if (std::abs(g - 1.0) < 0.2) {
    accel_scale = kStandardGravity;
    imu.scaleAccel(accel_scale);
    summary.accel_in_g = true;
    spdlog::warn("the accelerometer reads {:.3f} at rest: its readings are in g, LION scales them by {} to m/s^2 "
                 "(imu.accel_unit: g says so and silences this)",
                 g, kStandardGravity);
  } else {
    accel_scale = 1.0;
  }
}

void Estimator::Impl::tryInitialize() {
  if (imu.empty() || imu.latestTime() - imu.front().t < config.init.static_duration) return;
  if (accel_scale == 0.0) decideAccelUnit();
  const std::vector<ImuSample> samples(imu.samples().begin(), imu.samples().end());
  const StaticInitResult r = estimateStaticInit(samples, config.init, config.imu.gravity);
  if (!r.valid) {
    // Not enough usable data yet (e.g. NaN-only): keep collecting, bounded.
    updateHealth(imu.latestTime(), HealthState::kInitializing, HealthEvent::kInitializationFailed, r.message);
    imu.dropBefore(imu.latestTime() - config.init.static_duration);
    return;
  }
  moving_start = !r.is_static;
  summary.init_large_gyro_mean = r.large_gyro_mean;
  if (moving_start) {
    spdlog::warn("LION started while moving ({}): best-effort gravity estimate, zero initial velocity assumed",
                 r.message);
  }
  init.t = imu.latestTime();
  init.state.t = init.t;
  init.state.T_W_B = makePose(r.R_W_B, Vec3::Zero());
  init.state.v_W = Vec3::Zero();
  init.bias.gyro = r.bias.gyro;
  init.bias.acc = Vec3::Zero();
  initialized = true;
  monitor.start(init.t);
  imu.dropBefore(init.t);
  if (method == EstimatorMethod::kLion) {
    smoother = std::make_unique<FixedLagSmoother>(config.smoother, config.extrinsics, g_W);
    restartOutput(init.state, init.bias, Mat6::Identity() * 1e-6);
  }
  const Mat3& R = r.R_W_B;
  const double roll = std::atan2(R(2, 1), R(2, 2)), pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  spdlog::info("initialized at {}: roll {:.2f} deg, pitch {:.2f} deg, gyro bias [{:.4f} {:.4f} {:.4f}] rad/s",
               sinceStartAndStamp(init.t), roll * 57.29578, pitch * 57.29578, r.bias.gyro.x(), r.bias.gyro.y(), r.bias.gyro.z());
  const bool suspect = moving_start || r.large_gyro_mean;
  updateHealth(init.t, suspect ? HealthState::kWarn : HealthState::kOk,
               suspect ? HealthEvent::kInitializedWhileMoving : HealthEvent::kNone, suspect ? r.message : "");
}

}  // namespace lion

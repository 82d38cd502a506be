#include "lion/hero/hero_runner.h"

#include <cmath>

#include "lion/estimator/input_guard.h"

namespace lion::hero {

namespace {
std::size_t validPoints(const LidarScan& scan) {
  std::size_t n = 0;
  for (const auto& p : scan.points)
    if (p.p_L.allFinite() && std::isfinite(p.dt)) ++n;
  return n;
}
}  // namespace

HeroRunner::HeroRunner(const LionConfig& config, HeroCallbacks callbacks)
    : config_(config),
      cb_(std::move(callbacks)),
      supervisor_(config.hero),
      imu_check_(ImuCheckLimits::fromConfig(config.imu)) {
  validateConfig(config_);
  lion_ = supervisor_.sourceIndex("lion");
  wio_ = supervisor_.sourceIndex("wio");
  supervisor_.on_switch = [this](const SwitchRecord& r) {
    if (cb_.on_switch) cb_.on_switch(r);
  };
  if (lion_ >= 0) {
    EstimatorCallbacks ecb = cb_.lion;
    ecb.on_odometry = [this](const OdometryOutput& o) {
      if (cb_.lion.on_odometry) cb_.lion.on_odometry(o);
      forward(lion_, o);
    };
    ecb.on_observability = [this](const ObservabilityOutput& o) {
      // Wheel-aided: the wheels observe what the scene does not. Slipping (the wheel factor
      // skipped): LION coasts on the IMU, and WIO would run on the same slipping wheels.
      const bool aided = config_.hero.trust_wheel_aided_lion && (o.wheel_aided || o.wheel_slip);
      supervisor_.monitor(lion_).kappa(o.t, o.kappa, aided);
      if (cb_.lion.on_observability) cb_.lion.on_observability(o);
    };
    lion_estimator_ = std::make_unique<Estimator>(config_, EstimatorMethod::kLion, ecb);
  }
  if (wio_ >= 0) wio_odometry_ = std::make_unique<WheelInertialOdometry>(config_.wio, config_.imu, config_.wheel);
}

HeroRunner::~HeroRunner() = default;

void HeroRunner::forward(int source, const OdometryOutput& o) {
  const auto s = supervisor_.addOutput(source, o);
  if (!s) return;
  ++outputs_;
  if (cb_.on_odometry) cb_.on_odometry(*s);
}

void HeroRunner::addImu(const ImuSample& imu) {
  const ImuSampleCheck check = imu_check_.check(imu);
  if (check.usable()) {
    const bool saturated = check.has(kImuAccelSaturated) || check.has(kImuGyroSaturated);
    for (std::size_t i = 0; i < supervisor_.numSources(); ++i) {
      auto& m = supervisor_.monitor(static_cast<int>(i));
      if (saturated) {
        m.inputFailure(SourceInput::kImu, imu.t, describeImuIssues(check.issues));
      } else {
        m.input(SourceInput::kImu, imu.t);
      }
    }
  }
  // The sources do their own input checks (and log them); rejected samples just do not
  // count as arrivals above.
  if (lion_estimator_) lion_estimator_->addImu(imu);
  if (wio_odometry_) {
    if (const auto o = wio_odometry_->addImu(imu)) {
      if (cb_.on_wio_odometry) cb_.on_wio_odometry(*o);
      forward(wio_, *o);
    }
  }
}

void HeroRunner::addLidar(const LidarScan& scan) {
  if (lion_ >= 0 && std::isfinite(scan.stamp) &&
      validPoints(scan) >= static_cast<std::size_t>(config_.hero.min_scan_points)) {
    supervisor_.monitor(lion_).input(SourceInput::kLidar, scan.stamp);
  }
  if (lion_estimator_) lion_estimator_->addLidar(scan);
}

void HeroRunner::addWheel(const WheelSample& wheel) {
  if (wio_ >= 0 && isFinite(wheel)) supervisor_.monitor(wio_).input(SourceInput::kWheel, wheel.t);
  if (lion_estimator_) lion_estimator_->addWheel(wheel);
  if (wio_odometry_) wio_odometry_->addWheel(wheel);
}

void HeroRunner::finish() {
  if (lion_estimator_) lion_estimator_->finish();
}

std::optional<HealthOutput> HeroRunner::lionHealth() const {
  if (!lion_estimator_) return std::nullopt;
  return lion_estimator_->health();
}

std::optional<EstimatorSummary> HeroRunner::lionSummary() const {
  if (!lion_estimator_) return std::nullopt;
  return lion_estimator_->summary();
}

}  // namespace lion::hero

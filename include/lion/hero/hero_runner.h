#pragma once
/// HeRO as one pipeline: LION (the Estimator) and Wheel-Inertial Odometry run side by side
/// on the same sensor stream, and the Supervisor turns their outputs into one continuous,
/// IMU-rate stream. The runner feeds the sources' confidence tests: input arrivals (a
/// scan with fewer than hero.min_scan_points valid points does not count as one), IMU
/// saturation, LION's kappa(A_tt) per scan and each source's output health.
/// `lion run --method hero` and the ROS node use it.
#include <functional>
#include <memory>
#include <optional>

#include "lion/baselines/wio.h"
#include "lion/config/lion_config.h"
#include "lion/estimator/estimator.h"
#include "lion/hero/supervisor.h"
#include "lion/imu/imu_sanity.h"

namespace lion::hero {

struct HeroCallbacks {
  std::function<void(const SupervisedOutput&)> on_odometry;   ///< the supervised stream
  std::function<void(const SwitchRecord&)> on_switch;
  /// LION's own outputs (its on_odometry gets LION's unsupervised IMU-rate output).
  EstimatorCallbacks lion;
  std::function<void(const OdometryOutput&)> on_wio_odometry; ///< WIO's unsupervised output
};

class HeroRunner {
 public:
  /// Sources from config.hero.sources; throws ConfigError / std::invalid_argument.
  HeroRunner(const LionConfig& config, HeroCallbacks callbacks);
  ~HeroRunner();
  HeroRunner(const HeroRunner&) = delete;
  HeroRunner& operator=(const HeroRunner&) = delete;

  void addImu(const ImuSample& imu);
  void addLidar(const LidarScan& scan);
  void addWheel(const WheelSample& wheel);
  void finish();

  const Supervisor& supervisor() const { return supervisor_; }
  /// LION's summary (nullopt when LION is not one of the sources).
  std::optional<EstimatorSummary> lionSummary() const;
  /// LION's current health (nullopt when LION is not one of the sources).
  std::optional<HealthOutput> lionHealth() const;
  std::size_t outputs() const { return outputs_; }

 private:
  void forward(int source, const OdometryOutput& o);

  LionConfig config_;
  HeroCallbacks cb_;
  Supervisor supervisor_;
  int lion_ = -1, wio_ = -1;
  std::unique_ptr<Estimator> lion_estimator_;
  std::unique_ptr<WheelInertialOdometry> wio_odometry_;
  ImuSanityMonitor imu_check_;
  std::size_t outputs_ = 0;
};

}  // namespace lion::hero

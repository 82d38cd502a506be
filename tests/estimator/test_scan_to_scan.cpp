// The scan-to-scan baseline through the Estimator's public API, on a stream without IMU:
// a lidar moving at constant velocity through a synthetic room; the chain must follow it,
// and a scan GICP cannot use (and the next one, aligned against it) must be bridged by the
// constant-velocity guess.
#include <gtest/gtest.h>

#include <vector>

#include "lidar/synthetic_scene.h"
#include "lion/estimator/estimator.h"

namespace lion {
namespace {

TEST(ScanToScan, FollowsAConstantVelocityLidarWithoutImu) {
  LionConfig config;
  config.extrinsics.T_B_L = PoseConfig::fromPose(Pose::Identity());
  std::vector<KeyframeOutput> keyframes;
  std::vector<HealthOutput> health;
  EstimatorCallbacks cb;
  cb.on_keyframe = [&](const KeyframeOutput& k) { keyframes.push_back(k); };
  cb.on_health = [&](const HealthOutput& h) { health.push_back(h); };
  Estimator est(config, EstimatorMethod::kScanToScan, cb);
  const double v = 0.5, rate = 10.0;  // [m/s], [Hz]
  const int n = 30, bad = 20;         // scan `bad` has too few points for GICP
  for (int k = 0; k < n; ++k) {
    const Pose T_W_L = makePose(Mat3::Identity(), Vec3(v * k / rate, 0.0, 0.0));
    est.addLidar(test::roomScan(T_W_L, 100.0 + k / rate, k == bad ? 20 : 8000, 10 + k));
  }
  est.finish();
  ASSERT_EQ(keyframes.size(), static_cast<std::size_t>(n));
  EXPECT_TRUE(est.summary().initialized);
  EXPECT_EQ(est.summary().scans_without_lidar_factor, 2u);
  for (int k = 1; k < n; ++k) EXPECT_EQ(keyframes[k].lidar_used, k != bad && k != bad + 1) << k;
  // The two scans were bridged by the guess at the previous velocity: the chain stays on the truth.
  const Pose& last = keyframes.back().T_W_B;
  EXPECT_NEAR(last.translation().x(), v * (n - 1) / rate, 0.02);
  EXPECT_NEAR(last.translation().y(), 0.0, 0.02);
  EXPECT_LT(rotationAngleBetween(last.linear(), Mat3::Identity()), 0.005);
  bool saw_rejection = false;
  for (const HealthOutput& h : health) {
    if (h.event == HealthEvent::kScanToScanGicpRejected) {
      saw_rejection = true;
      EXPECT_EQ(h.state, HealthState::kWarn);
      EXPECT_EQ(h.reason, "GICP rejected: constant-velocity/IMU guess used");
    }
  }
  EXPECT_TRUE(saw_rejection);
  EXPECT_EQ(est.health().event, HealthEvent::kNone);
}

}  // namespace
}  // namespace lion

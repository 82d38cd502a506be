// Real data: the wheel-inertial odometry on a Clearpath Husky bag (robot_localization's
// test1.bag: Microstrain IMU ~30 Hz, wheel odometry ~10 Hz, GPS ~2.5 Hz), scored against the
// GPS track in local ENU. The initial heading and start point come from a 2D rigid fit over
// the first 30 m of GPS track; everything after that is drift.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "lion/baselines/wio.h"
#include "lion/eval/position_track.h"
#include "lion/io/bag_reader.h"
#include "lion/io/navsat.h"
#include "common/shared_data.h"

namespace lion {
namespace {

const std::string kBag = std::string(LION_SHARED_DIR) + "/data/husky_imu_wheel_gps/test1.bag";

/// IMU mounting of this bag (robot_localization test_ekf_localization_node_bag1.launch:
/// static_transform_publisher 0 -0.3 0.52 -pi/2 0 pi/2 base_link imu_link, i.e. yaw pitch roll).
Pose T_base_imu() {
  return makePose(expSO3(Vec3(0, 0, -M_PI / 2)) * expSO3(Vec3(M_PI / 2, 0, 0)), Vec3(0.0, -0.3, 0.52));
}

/// IMU noise from the covariances the driver puts in every message (per sample at 30 Hz):
/// angular velocity 4e-4 (rad/s)^2, linear acceleration 9.6e-3 (m/s^2)^2.
ImuConfig huskyImu() {
  ImuConfig imu;
  imu.rate = 30.0;
  imu.gyro_noise_density = std::sqrt(4e-4 / 30.0);
  imu.accel_noise_density = std::sqrt(9.604e-3 / 30.0);
  imu.gyro_random_walk = 1e-4;
  imu.accel_random_walk = 1e-3;
  return imu;
}

struct BagRun {
  Trajectory wio;
  Trajectory wheel_only;   ///< dead reckoning of the wheel speed and yaw rate alone
  WioStats stats;
};

BagRun runBag() {
  WioConfig cfg;
  const ImuConfig imu = huskyImu();
  WheelConfig wheel;
  wheel.T_B_wheel = PoseConfig::fromPose(T_base_imu().inverse());
  BagReaderOptions o;
  o.imu_topic = "/imu/data";
  o.wheel_topic = "/husky_velocity_controller/odom";
  o.lidar_topic = "";
  o.require_all_topics = true;
  BagReader reader(kBag, o);
  cfg.max_imu_step = 0.034;
  cfg.wheel_timeout = 0.5;
  WheelInertialOdometry wio(cfg, imu, wheel);
  BagRun run;
  SensorMessage m;
  double yaw = 0.0, t_last = -1.0;
  Vec3 p = Vec3::Zero();
  while (reader.next(m)) {
    if (m.kind == SensorMessage::Kind::kImu) {
      if (const auto out = wio.addImu(m.imu)) run.wio.push_back({out->t, out->T_W_B});
    } else if (m.kind == SensorMessage::Kind::kWheel) {
      wio.addWheel(m.wheel);
      if (t_last >= 0.0) {
        const double dt = m.wheel.t - t_last;
        p += Vec3(std::cos(yaw), std::sin(yaw), 0.0) * m.wheel.v_forward * dt;
        yaw += m.wheel.yaw_rate * dt;
      }
      t_last = m.wheel.t;
      run.wheel_only.push_back({m.wheel.t, makePose(expSO3(Vec3(0, 0, yaw)), p)});
    }
  }
  run.stats = wio.stats();
  return run;
}

TEST(NavSat, EnuOfKnownPoints) {
  // ECEF of the equator/prime meridian and of the pole, and ENU directions near a point.
  EXPECT_LT((geodeticToEcef(0, 0, 0) - Vec3(6378137.0, 0, 0)).norm(), 1e-6);
  EXPECT_NEAR(geodeticToEcef(90, 0, 0).z(), 6356752.314245, 1e-5);
  const LocalEnu enu(42.3758, -71.1474, 7.0);
  const double dlat = 1e-4;  // north by ~11.1 m at this latitude
  const Vec3 n = enu.toEnu(42.3758 + dlat, -71.1474, 7.0);
  EXPECT_NEAR(n.y(), 11.1, 0.1);
  EXPECT_NEAR(n.x(), 0.0, 1e-6);
  const Vec3 e = enu.toEnu(42.3758, -71.1474 + 1e-4, 7.0);
  EXPECT_NEAR(e.x(), 11.1 * std::cos(42.3758 * M_PI / 180.0), 0.1);
  EXPECT_NEAR(enu.toEnu(42.3758, -71.1474, 17.0).z(), 10.0, 1e-6);
  EXPECT_THROW(readNavSatFixes("/nonexistent.bag"), BagError);
}

TEST(NavSat, WrongTopicOfARealBagIsAnError) {
  LION_REQUIRE_SHARED_FILE(kBag);
  EXPECT_THROW(readNavSatFixes(kBag, "/imu/data"), BagError);
  EXPECT_THROW(readNavSatFixes(kBag, "/no_such_topic"), BagError);
}

TEST(WioHusky, DriftAgainstGpsStaysWithinTheMeasuredBound) {
  LION_REQUIRE_SHARED_FILE(kBag);
  const std::vector<NavSatFix> fixes = readNavSatFixes(kBag, "/fix");
  ASSERT_EQ(fixes.size(), 989u);  // as `rosbag info`
  const std::vector<StampedPosition> gps = fixesToEnu(fixes);
  ASSERT_EQ(gps.size(), 989u);

  const BagRun run = runBag();
  ASSERT_GT(run.wio.size(), 11000u);
  EXPECT_EQ(run.stats.imu_dropped, 0u);

  PositionTrackOptions opt;
  opt.align_distance = 30.0;
  const PositionTrackResult wio = comparePositionTrack(gps, run.wio, opt);
  const PositionTrackResult wheel = comparePositionTrack(gps, run.wheel_only, opt);
  std::printf("GPS path %.1f m over %.1f s; 2D fit on %zu fixes (first %.0f m)\n", wio.path_length, wio.duration,
              wio.align_pairs, opt.align_distance);
  std::printf("WIO:        RMSE %.2f m (%.2f %%), max %.2f m, final %.2f m (%.2f %%), heading fit %.3f rad\n", wio.rmse,
              wio.rmse_percent, wio.max_error, wio.final_error, wio.final_percent, wio.heading_correction);
  std::printf("wheel only: RMSE %.2f m (%.2f %%), max %.2f m, final %.2f m (%.2f %%)\n", wheel.rmse,
              wheel.rmse_percent, wheel.max_error, wheel.final_error, wheel.final_percent);
  if (const char* dir = std::getenv("LION_WIO_HUSKY_OUT")) {
    writeTum(std::string(dir) + "/wio.tum", run.wio);
    std::ofstream out(std::string(dir) + "/gps_enu.txt");
    for (const auto& g : gps) out << g.t << ' ' << g.p.x() << ' ' << g.p.y() << ' ' << g.p.z() << '\n';
  }
  EXPECT_GT(wio.path_length, 250.0);
  // Bounds: the measured numbers (docs/experiments/2026-12-13-wio.md) with some margin. Measured: GPS path
  // 345 m; WIO RMSE 6.65 m (1.9 %), final 17.9 m (5.2 %), max 18.0 m; wheel-only dead
  // reckoning RMSE 9.6 m (2.8 %), final 17.2 m (5.0 %). (Before the heading-known lock and
  // the standstill-only wheel yaw rate: RMSE 12.2 m, final 12.4 m, max 19.1 m.)
  EXPECT_LT(wio.rmse_percent, 2.5);
  EXPECT_LT(wio.final_percent, 6.0);
  EXPECT_LT(wio.max_error, 20.0);
}

}  // namespace
}  // namespace lion

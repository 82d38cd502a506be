// The Livox Mid-360 model: its pattern's field of view, points per frame, non-repetition,
// per-point times and lines; the IMU in g; the handheld-mid360 scenario.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "lion/config/sensor_config.h"
#include "lion/sim/imu_model.h"
#include "lion/sim/lidar_model.h"
#include "lion/sim/livox_pattern.h"
#include "lion/sim/scenario.h"
#include "lion/sim/spline_trajectory.h"
#include "lion/sim/world.h"
#include "../sim/test_meshes.h"

namespace lion::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

Pose standing(double) { return makePose(Mat3::Identity(), Vec3(-6.0, -2.0, 1.3)); }

LidarModelConfig mid360(bool noiseless) {
  LidarModelConfig c;
  c.model = "livox-mid360";
  c.min_range = 0.1;
  c.mask_body = false;
  c.rate_error_sigma = 0.0;  // frames of the device clock, as the scenario sets
  c.noiseless = noiseless;
  return c;
}

/// 1 x 1 deg cells of azimuth x elevation hit by the scan's beams (directions in L).
std::set<int> cells(const LidarScan& scan) {
  std::set<int> s;
  for (const LidarPoint& p : scan.points) {
    const Vec3 d = p.p_L.cast<double>().normalized();
    double az = std::atan2(-d.y(), d.x());
    if (az < 0.0) az += 2.0 * kPi;
    const int a = std::min(359, static_cast<int>(az / kDeg));
    const int e = static_cast<int>(std::floor(std::asin(std::clamp(d.z(), -1.0, 1.0)) / kDeg)) + 7;
    s.insert(e * 360 + a);
  }
  return s;
}

TEST(LivoxPattern, BeamsStayInTheFieldOfViewAndFillIt) {
  double el_min = 1e9, el_max = -1e9;
  std::set<int> az_bins;
  const double t0 = 1234.5678;
  for (int k = 0; k < 50000; ++k) {  // 1 s of firings
    for (int line = 0; line < LivoxMid360Pattern::kLines; ++line) {
      const LivoxBeam b = LivoxMid360Pattern::beam(t0 + k * LivoxMid360Pattern::kFiringPeriod, line);
      ASSERT_GE(b.elevation, -7.0 * kDeg - 1e-12);
      ASSERT_LE(b.elevation, 52.0 * kDeg + 1e-12);
      ASSERT_GE(b.azimuth, 0.0);
      ASSERT_LT(b.azimuth, 2.0 * kPi);
      el_min = std::min(el_min, b.elevation);
      el_max = std::max(el_max, b.elevation);
      az_bins.insert(static_cast<int>(b.azimuth / (10.0 * kDeg)));
    }
  }
  EXPECT_LT(el_min, -6.5 * kDeg);
  EXPECT_GT(el_max, 51.5 * kDeg);
  EXPECT_EQ(az_bins.size(), 36u);
  EXPECT_NEAR(LivoxMid360Pattern::firingStep(), 1.1 * kDeg, 0.2 * kDeg);
}

TEST(LivoxPattern, PresetIsFourLinesAt200kPointsPerSecond) {
  const LidarSpec s = lidarSpec("livox-mid360", 10.0);
  EXPECT_TRUE(s.livox_pattern);
  EXPECT_EQ(s.elevations.size(), 4u);
  EXPECT_NEAR(s.elevations.size() / s.firing_period, 200000.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.max_range, 70.0);
  EXPECT_FALSE(lidarSpec("vlp16", 10.0).livox_pattern);
}

TEST(LivoxMid360, FramesHold20kPointsWithTimesAndLines) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModel lidar(mid360(false), Pose::Identity(), 3, 100.0);
  for (int f = 0; f < 5; ++f) {
    const double stamp = lidar.nextStamp();
    const LidarScan scan = lidar.nextSweep(*world, standing);
    EXPECT_DOUBLE_EQ(scan.stamp, stamp);
    EXPECT_EQ(scan.time_source, PointTimeSource::kMeasured);
    EXPECT_NEAR(static_cast<double>(scan.points.size()), 20000.0, 1000.0) << "frame " << f;
    float dt_min = 1e9f, dt_max = -1e9f;
    int per_line[4] = {0, 0, 0, 0};
    for (const LidarPoint& p : scan.points) {
      ASSERT_GE(p.dt, 0.0f);
      ASSERT_LT(p.dt, 0.1f);
      ASSERT_LT(p.ring, 4);
      ++per_line[p.ring];
      dt_min = std::min(dt_min, p.dt);
      dt_max = std::max(dt_max, p.dt);
    }
    EXPECT_LT(dt_min, 1e-4f);   // the stamp is the first firing's time
    EXPECT_GT(dt_max, 0.099f);  // the times spread over the frame
    for (int n : per_line) EXPECT_NEAR(n, 5000, 300);
  }
}

TEST(LivoxMid360, PointsLieInTheFieldOfView) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModel lidar(mid360(true), Pose::Identity(), 4, 100.0);
  const LidarScan scan = lidar.nextSweep(*world, standing);
  ASSERT_GT(scan.points.size(), 19000u);
  for (const LidarPoint& p : scan.points) {
    const double el = std::asin(std::clamp(static_cast<double>(p.p_L.normalized().z()), -1.0, 1.0));
    ASSERT_GE(el, -7.0 * kDeg - 1e-5);
    ASSERT_LE(el, 52.0 * kDeg + 1e-5);
  }
}

TEST(LivoxMid360, PatternDoesNotRepeatAndCoverageDensifies) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModel lidar(mid360(true), Pose::Identity(), 5, 100.0);
  std::vector<LidarScan> frames;
  for (int f = 0; f < 10; ++f) frames.push_back(lidar.nextSweep(*world, standing));
  // Frames k and k + 1: no beam of frame k + 1 repeats a direction of frame k.
  const auto dirs = [](const LidarScan& s) {
    std::set<std::tuple<int, int, int>> d;
    for (const LidarPoint& p : s.points) {
      const Vec3 u = p.p_L.cast<double>().normalized() * 1e4;  // 0.1 mrad grid
      d.insert({static_cast<int>(std::lround(u.x())), static_cast<int>(std::lround(u.y())), static_cast<int>(std::lround(u.z()))});
    }
    return d;
  };
  const auto d0 = dirs(frames[0]), d1 = dirs(frames[1]);
  std::size_t common = 0;
  for (const auto& d : d1) common += d0.count(d);
  EXPECT_LT(common, d1.size() / 100) << "frames 0 and 1 share " << common << " of " << d1.size() << " beam directions";
  // Coverage of a 1 x 1 deg grid of the field (360 x 59 cells) after 0.1 s and after 1 s.
  const std::set<int> c01 = cells(frames[0]);
  std::set<int> c1;
  for (const LidarScan& s : frames) {
    const std::set<int> c = cells(s);
    c1.insert(c.begin(), c.end());
  }
  const double n_cells = 360.0 * 59.0;
  EXPECT_LT(c01.size() / n_cells, 0.8);
  EXPECT_GT(c1.size() / n_cells, 0.95);
  EXPECT_GT(static_cast<double>(c1.size()), 1.3 * static_cast<double>(c01.size()));
}

TEST(LivoxMid360, SpinningPresetsAreUnaffected) {
  // A spinning preset still fires whole columns along its ring elevations.
  const auto world = World::fromMesh(test::boxRoom());
  LidarModelConfig c;
  c.noiseless = true;
  c.mask_body = false;
  LidarModel lidar(c, Pose::Identity(), 6, 100.0);
  const LidarScan scan = lidar.nextSweep(*world, standing);
  for (const LidarPoint& p : scan.points) {
    const double el = std::asin(std::clamp(static_cast<double>(p.p_L.normalized().z()), -1.0, 1.0));
    ASSERT_NEAR(el, lidar.spec().elevations[p.ring], 1e-4);
  }
}

const SplineTrajectory& still() {
  static const SplineTrajectory s(0.0, 0.1, std::vector<Vec6>(40, Vec6::Zero()));
  return s;
}

Vec3 meanAccel(const ImuModelConfig& c) {
  ImuModel imu(c, 7);
  Vec3 sum = Vec3::Zero();
  const int n = 400;
  for (int i = 0; i < n; ++i) sum += imu.measure(still(), 0.5 + i / c.rate).acc_B;
  return sum / n;
}

TEST(ImuOutputUnit, ReportsGWhenAsked) {
  ImuModelConfig c;
  c.initial_accel_bias = {0.0, 0.0, 0.0};
  const Vec3 mps2 = meanAccel(c);
  c.output_unit = "g";
  const Vec3 g = meanAccel(c);
  EXPECT_NEAR(mps2.norm(), 9.81, 0.01);
  EXPECT_NEAR(g.norm(), 1.0, 0.005);
  EXPECT_NEAR(g.norm(), 9.81 / kStandardGravity, 0.002);
  EXPECT_LT((g * kStandardGravity - mps2).norm(), 1e-9);  // the same draws, only the unit differs
  c.noiseless = true;
  EXPECT_NEAR(meanAccel(c).z(), 9.81 / kStandardGravity, 1e-12);
}

TEST(ImuOutputUnit, RejectsAnUnknownUnit) {
  EXPECT_THROW(loadScenarioString("imu:\n  output_unit: furlong\n"), std::exception);
}

TEST(HandheldMid360, ScenarioLoadsWithTheMid360AndItsImu) {
  const Scenario s = loadScenarioFile(std::string(LION_SOURCE_DIR) + "/config/scenarios/handheld-mid360.yaml");
  EXPECT_EQ(s.lidar.model, "livox-mid360");
  EXPECT_EQ(s.imu.output_unit, "g");
  EXPECT_EQ(s.platform, "handheld");
  EXPECT_GE(s.duration, 60.0);
  EXPECT_LE(s.duration, 120.0);
  EXPECT_DOUBLE_EQ(s.lidar.rate_error_sigma, 0.0);
  EXPECT_NEAR(s.T_B_L.translation[2], 0.04412, 1e-9);
}

}  // namespace
}  // namespace lion::sim

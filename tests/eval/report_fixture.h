#pragma once
// A small directory of runs for the `lion report` tests, with closed-form metrics:
//   groundtruth.tum        100 m straight line along x at 1 m/s, 1001 poses from t = 100 s
//   sim/calibration.yaml   T_B_L translation (0.2, 0.1, 0), kappa_threshold 9
//   lion/                  x scaled by 1.01 (t(m) = 0.01 sqrt(3335) m, final error 1 m),
//                          observability.csv (3 scans), extrinsics.csv, switches.csv (at 60 s)
//   alpha/                 the ground truth itself (zero error)
//   broken/                odometry.tum malformed on line 3 (skipped with a warning)
//   notes/                 no odometry.tum (not a method)
// writeRunFixtureWithoutGroundTruth(): the same without groundtruth.tum and sim/, lion with
// a health.csv (OK, OK, WARN, OK) - what a user's real runs look like.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "fixtures.h"

namespace lion::testing {

/// An empty directory per test: LION_BINARY_DIR/suite/<test name> (ctest runs tests in parallel).
inline std::filesystem::path reportTestDir(const std::string& suite) {
  const std::filesystem::path dir =
      std::filesystem::path(LION_BINARY_DIR) / suite / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeReportFixture(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  for (const char* sub : {"sim", "lion", "alpha", "broken", "notes"}) fs::create_directories(dir / sub);
  const Trajectory gt = straightLine(1001, 0.1, 1.0);
  writeTum((dir / "groundtruth.tum").string(), gt);
  Trajectory scaled = gt;
  for (auto& p : scaled) p.T.translation().x() *= 1.01;
  writeTum((dir / "lion" / "odometry.tum").string(), scaled);
  writeTum((dir / "alpha" / "odometry.tum").string(), gt);
  std::ofstream(dir / "broken" / "odometry.tum") << "# t tx ty tz qx qy qz qw\n100 0 0 0 0 0 0 1\n100.1 0.1 zero\n";
  std::ofstream(dir / "notes" / "readme.txt") << "not a method\n";
  std::ofstream(dir / "sim" / "calibration.yaml")
      << "extrinsics:\n  T_B_L:\n    translation: [0.2, 0.1, 0.0]\n    rotation_xyzw: [0, 0, 0, 1]\n"
         "observability:\n  kappa_threshold: 9\n";
  std::ofstream(dir / "lion" / "observability.csv")
      << "t,kappa,lambda_min,lambda_mid,lambda_max,e_min_x,e_min_y,e_min_z,e_mid_x,e_mid_y,e_mid_z,e_max_x,e_max_y,"
         "e_max_z,kappa_schur,degenerate\n"
         "100.1,2,50,80,100,1,0,0,0,0,1,0,1,0,2.5,0\n"
         "130.0,12.5,10,50,125,1,0,0,0,0,1,0,1,0,14,1\n"
         "190.0,4,30,60,120,0.6,0.8,0,-0.8,0.6,0,0,0,1,4.5,0\n";
  std::ofstream(dir / "lion" / "extrinsics.csv") << "t,tx,ty,tz,qx,qy,qz,qw\n100.1,0.2,0,0,0,0,0,1\n150,0.2,0.09,0,0,0,0,1\n";
  std::ofstream(dir / "lion" / "switches.csv")
      << "t,from,to,reason\n100.000000000,none,lion,start\n160.000000000,lion,wio,lion: degenerate; kappa 12.5\n";
}

inline void writeRunFixtureWithoutGroundTruth(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  writeReportFixture(dir);
  fs::remove(dir / "groundtruth.tum");
  fs::remove_all(dir / "sim");
  std::ofstream(dir / "lion" / "health.csv")
      << "t,state,imu_rate,lidar_rate,wheel_rate,imu_max_gap,lidar_max_gap,imu_dropped,lidar_dropped,scans,"
         "scans_without_lidar,kappa,frontend_ms,backend_ms,gicp_first_try,gicp_recovered,gicp_failed,reason\n"
         "100.1,OK,200,10,0,0.005,0.1,0,0,1,0,nan,8.0,3.0,1,0,0,\n"
         "120.0,OK,200,10,0,0.005,0.1,0,0,200,0,2,9.5,3.5,200,0,0,\n"
         "130.0,WARN,200,10,0,0.005,0.1,0,0,300,0,12.5,12.5,4.0,300,0,0,low observability; kappa 12.5\n"
         "190.0,OK,200,10,0,0.005,0.1,0,0,900,0,4,9.0,3.0,900,0,0,\n";
}

}  // namespace lion::testing

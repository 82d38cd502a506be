// The real Velodyne pair from small_gicp (/work/shared/data/gicp_pair): from identity,
// GICP must land within 2 cm and 0.5 deg of the reference pose.
#include <gtest/gtest.h>

#include <fstream>

#include "lidar/synthetic_scene.h"
#include "lion/io/point_cloud_file.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/observability.h"
#include "lion/lidar/preprocess.h"
#include "common/shared_data.h"

namespace lion {
namespace {

const std::string kDir = std::string(LION_SHARED_DIR) + "/data/gicp_pair/";

Pose readReference() {
  std::ifstream in(kDir + "T_target_source.txt");
  Mat4 M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) in >> M(r, c);
  EXPECT_TRUE(in.good() || in.eof());
  Pose T = Pose::Identity();
  T.matrix() = M;
  T.linear() = orthonormalize(T.linear());
  return T;
}

TEST(RealPair, AlignsFromIdentityToTheReference) {
  LION_REQUIRE_SHARED_FILE(kDir + "target.ply");
  const LidarScan target_scan = readPointCloudFile(kDir + "target.ply");
  const LidarScan source_scan = readPointCloudFile(kDir + "source.ply");
  EXPECT_EQ(source_scan.points.size(), 69792u);
  PreprocessConfig pre;  // defaults: the voxel size the estimator uses
  const RangeLimits range{0.5, 100.0};
  const PreprocessResult target = preprocessScan(target_scan, pre, range);
  const PreprocessResult source = preprocessScan(source_scan, pre, range);
  const GicpResult r = Gicp(GicpConfig{}).align(*target.cloud, *source.cloud, Pose::Identity());
  const Pose ref = readReference();
  const double dt = test::translationError(r.T_target_source, ref);
  const double dr = test::rotationErrorDeg(r.T_target_source, ref);
  std::cout << "[ measured ] gicp_pair voxel " << pre.voxel_size << " m: " << source.cloud->size() << " / "
            << target.cloud->size() << " points, " << r.iterations << " iterations, " << r.num_inliers
            << " inliers, error to reference " << dt * 1000.0 << " mm, " << dr << " deg\n";
  EXPECT_TRUE(r.converged);
  EXPECT_LT(dt, 0.02);
  EXPECT_LT(dr, 0.5);
  // The outdoor scene constrains every translation direction.
  const ObservabilityResult obs = computeObservability(*source.cloud, ObservabilityConfig{});
  std::cout << "[ measured ] gicp_pair source kappa(A_tt) " << obs.kappa << "\n";
  EXPECT_TRUE(std::isfinite(obs.kappa));
}

}  // namespace
}  // namespace lion

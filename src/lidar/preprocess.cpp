#include "lion/lidar/preprocess.h"

#include <cmath>
#include <vector>

#include "lion/lidar/voxel_grid.h"

namespace lion {

PreprocessResult preprocessScan(const LidarScan& scan, const PreprocessConfig& config, const RangeLimits& range,
                                const LidarMotion& T_Lend_L, const Vec3& grid_shift) {
  PreprocessResult out;
  PreprocessStats& st = out.stats;
  st.input_points = scan.points.size();
  out.end_time = scanEndTime(scan);

  const bool deskew = config.deskew && static_cast<bool>(T_Lend_L);
  const double min2 = range.min_range * range.min_range;
  const double max2 = range.max_range * range.max_range;
  // Scratch buffers reused across calls on a thread (no page faults per scan).
  thread_local std::vector<Vec3> points;
  thread_local std::vector<double> times;
  points.clear();
  times.clear();
  points.reserve(scan.points.size());
  if (deskew) times.reserve(scan.points.size());
  for (const LidarPoint& lp : scan.points) {
    const Vec3 p = lp.p_L.cast<double>();
    if (!p.allFinite() || !std::isfinite(lp.dt)) {
      ++st.non_finite;
      continue;
    }
    const double r2 = p.squaredNorm();
    if (r2 < min2 || r2 > max2) {
      ++st.out_of_range;
      continue;
    }
    points.push_back(p);
    if (deskew) times.push_back(scan.stamp + static_cast<double>(lp.dt));
  }
  if (deskew) {
    deskewPoints(points, times, T_Lend_L, config.deskew_time_step);
    st.deskewed = true;
  }
  VoxelGridResult grid = voxelGridDownsample(points, config.voxel_size, grid_shift);
  st.out_of_grid = grid.dropped_out_of_grid;
  st.output_points = grid.points.size();
  out.cloud = std::make_shared<const PreprocessedCloud>(std::move(grid.points), config.covariance_neighbors,
                                                        config.covariance_epsilon);
  return out;
}

}  // namespace lion

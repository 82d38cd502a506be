#pragma once
/// Scan preprocessing for registration: drop non-finite points, range crop, deskew to the
/// scan end time, voxel-grid downsampling, per-point covariances and k-d tree.
#include <cstddef>
#include <limits>

#include "lion/config/estimator_config.h"
#include "lion/core/types.h"
#include "lion/lidar/deskew.h"
#include "lion/lidar/preprocessed_cloud.h"

namespace lion {

/// Range crop on the distance from the lidar origin [m] (from LidarConfig).
struct RangeLimits {
  double min_range = 0.0;
  double max_range = std::numeric_limits<double>::infinity();
};

struct PreprocessStats {
  std::size_t input_points = 0;
  std::size_t non_finite = 0;     ///< NaN/Inf coordinates or times, dropped
  std::size_t out_of_range = 0;   ///< outside [min_range, max_range], dropped
  std::size_t out_of_grid = 0;    ///< too far from the origin for the voxel grid, dropped
  std::size_t output_points = 0;  ///< voxels
  bool deskewed = false;          ///< false when config.deskew is off or no motion was given
};

struct PreprocessResult {
  PreprocessedCloudPtr cloud;     ///< points in L at end_time (deskewed) or as measured
  double end_time = 0.0;          ///< scanEndTime(scan) [s]
  PreprocessStats stats;
};

/// Runs the whole chain. T_Lend_L may be empty (no IMU: points stay as measured).
/// An empty or all-invalid scan gives an empty cloud (never throws for bad points).
/// grid_shift: see voxelGridDownsample. With -T_L_W.translation() of the predicted pose
/// at the scan end (the lidar position in W, in L's axes) the voxel grid is anchored in
/// the world (up to the rotation), so consecutive scans sample a wall at the same places
/// instead of at sensor-fixed places (which would pull scan matching towards no motion).
PreprocessResult preprocessScan(const LidarScan& scan, const PreprocessConfig& config, const RangeLimits& range,
                                const LidarMotion& T_Lend_L = {}, const Vec3& grid_shift = Vec3::Zero());

}  // namespace lion

#pragma once
/// The lidar-IMU extrinsic a recording states itself: the IMU and lidar messages'
/// header frame_id, and the static transform tree (/tf_static, tf2_msgs/TFMessage) that
/// links them. T_B_L maps lidar points into the IMU frame B (the frame_id of the IMU).
#include <string>

#include "lion/core/se3.h"

namespace lion {

struct LionConfig;

struct StaticExtrinsic {
  bool found = false;
  Pose T_B_L = Pose::Identity();
  std::string imu_frame, lidar_frame;
  std::string chain;     ///< "imu_link -> base_link -> velodyne" (the frames walked)
  std::string why_not;   ///< when !found: what is missing
  std::size_t transforms = 0;  ///< static transforms in the recording
};

/// Reads the frames and /tf_static of the recording at `path` (any format
/// lion/io/recording.h opens). Never throws for a missing topic or frame (why_not says
/// it); throws BagError for a recording that cannot be read.
StaticExtrinsic readStaticExtrinsic(const std::string& path, const std::string& imu_topic,
                                    const std::string& lidar_topic, const std::string& tf_topic = "/tf_static");

/// Which T_B_L a run uses, and why.
struct ExtrinsicChoice {
  Pose T_B_L = Pose::Identity();
  std::string source;    ///< "config file", "/tf_static (imu_link -> velodyne)", "default (identity)"
  std::string warning;   ///< a clash between the config's and the recording's, or "" 
};

/// extrinsics.from_tf: the recording's T_B_L unless the config file sets T_B_L
/// (`config_sets_T_B_L`); a difference above 1 cm or 0.5 deg between the two is a warning,
/// whichever is used (also with from_tf off).
ExtrinsicChoice chooseExtrinsic(const LionConfig& config, bool config_sets_T_B_L, const StaticExtrinsic& tf);

/// "t [x y z] m, rpy [r p y] deg" for logs.
std::string describeExtrinsic(const Pose& T_B_L);

}  // namespace lion

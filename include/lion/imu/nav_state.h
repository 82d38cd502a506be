#pragma once
/// Navigation state of the IMU body and IMU biases.
#include "lion/core/se3.h"

namespace lion {

struct ImuBias {
  Vec3 acc = Vec3::Zero();    ///< accelerometer bias [m/s^2]
  Vec3 gyro = Vec3::Zero();   ///< gyroscope bias [rad/s]
};

struct NavState {
  double t = 0.0;             ///< [s]
  Pose T_W_B = Pose::Identity();
  Vec3 v_W = Vec3::Zero();    ///< [m/s]
};

}  // namespace lion

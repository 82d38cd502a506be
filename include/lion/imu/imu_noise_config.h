#pragma once
/// ImuNoise from the imu config section (the densities are the same keys and units).
#include "lion/config/sensor_config.h"
#include "lion/imu/preintegration.h"

namespace lion {

inline ImuNoise imuNoiseFromConfig(const ImuConfig& imu) {
  ImuNoise n;
  n.accel_noise_density = imu.accel_noise_density;
  n.gyro_noise_density = imu.gyro_noise_density;
  n.accel_random_walk = imu.accel_random_walk;
  n.gyro_random_walk = imu.gyro_random_walk;
  return n;
}

}  // namespace lion

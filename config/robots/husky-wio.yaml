# WIO on a Clearpath Husky with a Microstrain IMU (robot_localization's test bags, e.g.
# ../shared/data/husky_imu_wheel_gps/test1.bag): `lion run BAG --config this --method wio`.
# No lidar on this robot: the lidar topic (default /velodyne_points) is absent from the bag.
imu:
  topic: /imu/data
  rate: 30.0
  gyro_noise_density: 0.003651     # sqrt(4e-4 / 30): the driver's per-sample covariance
  accel_noise_density: 0.017892    # sqrt(9.604e-3 / 30)
  gyro_random_walk: 1.0e-4
  accel_random_walk: 1.0e-3
wheel:
  topic: /husky_velocity_controller/odom
  # base_link in the IMU frame: the inverse of robot_localization's static transform
  # base_link -> imu_link (0 -0.3 0.52, yaw -pi/2, roll pi/2).
  T_B_wheel:
    translation: [-0.3, -0.52, 0.0]
    rotation_xyzw: [-0.5, 0.5, 0.5, 0.5]
wio:
  max_imu_step: 0.034
  wheel_timeout: 0.5

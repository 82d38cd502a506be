# Road, motion-compensated: the road scenario (same world and, for the same seed, the same
# trajectory) with every cloud written already deskewed, KITTI-style: each point in the lidar
# frame at the scan stamp (the sweep start), from the exact motion, and no per-point time
# field in the PointCloud2 (calibration.yaml says lidar.time_field: none).
# Road (a stand-in for real car recordings LION has never seen, KITTI-like): a car at
# 10-20 m/s through a town grid (world kind street: flat ground, block-shaped buildings of
# varied heights and set-backs along both sides, gaps, street poles, parked cars), six 90 deg
# turns at intersections taken at about 6 m/s, a Velodyne HDL-64E-class lidar on the roof
# (64 rings, +2.0..-24.8 deg, 10 Hz, 120 m; 1024 columns per revolution here, half the real
# HDL-64E's 2083, to keep the bag at about 6 MB/s), the IMU in the car body (low vibration,
# pitch under braking, roll in turns) and wheel odometry (a car's: small scale errors, no
# skid-steer slip; `lion run` can ignore it).
name: road-compensated
description: road with motion-compensated (deskewed, KITTI-style) clouds; car at 10-20 m/s through a town grid, six 90 deg turns, HDL-64E-class lidar, 1.86 km
duration: 175
world:
  kind: street
  street:
    # Intersections at x = 126 i (i = 0..4), y = 96 j (j = 0..3).
    blocks_x: 4
    blocks_y: 3
    block_length: 110
    block_width: 80
    street_width: 16
route:
  # Along the street centre lines: east 494 m, north 192 m, west 252 m, north 96 m, west
  # 252 m, south 192 m, east 378 m.
  waypoints: [10, 0, 504, 0, 504, 192, 252, 192, 252, 288, 0, 288, 0, 96, 378, 96]
  mean_pause: 8        # pauses at intersections (traffic lights) fill the duration
robot:
  cruise_speed: 16.0
  speed_variation: 0.2
  leg_length: 200
  min_speed: 10.0
  max_speed: 20.0
  corner_speed: 6.0
  max_accel: 2.0
  max_yaw_rate: 1.0
  max_yaw_accel: 3.0
  lookahead: 12.0
  heading_gain: 1.5
  corner_preview: 120
  min_turn_radius: 5.0
  wheelbase: 2.7
  track: 1.6
  imu_height: 0.5
  vibration_z: 0.0002
  vibration_angle: 0.0005
  vibration_min_hz: 5
  vibration_max_hz: 12
  body_pitch_per_accel: 0.006
  body_roll_per_lateral_accel: 0.008
wheel:
  speed_noise: 0.05
  yaw_rate_noise: 0.005
  speed_scale_sigma: 0.01
  yaw_scale_sigma: 0.02
  wheel_asymmetry_sigma: 0.0002
  yaw_slip_sigma: 0.02
  slip_patch_rate: 0.0
lidar:
  model: hdl64
  columns: 1024
  # Every point in the lidar frame at the scan stamp (sweep start); no per-point time field.
  motion_compensated: true
  # The car body in B (IMU 0.5 m above the road): 4.5 x 1.8 m, roof 1.5 m above the road.
  body_min: [-2.2, -0.9, -0.35]
  body_max: [2.3, 0.9, 1.0]
T_B_L:
  translation: [0.3, 0.0, 1.23]   # 1.73 m above the road, as KITTI's
  rotation_xyzw: [0.0, 0.0, 0.0, 1.0]

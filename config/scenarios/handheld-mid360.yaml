# Handheld Livox Mid-360 rig: the Mid-360 on top of a hand-held pole, its built-in IMU
# (ICM-40609) as the body frame, walked through the `handheld` scenario's office and into
# its tunnel, up to past the tunnel's 4-way (113 m, 110 s). The lidar: 4 lines in a
# non-repetitive pattern over 360 x (-7..+52) deg, 200 000 points/s, 10 Hz frames, per-point
# times, range 0.1-70 m (40 m at 10 % reflectivity); the IMU at 200 Hz reporting its
# acceleration in g, as the Livox driver publishes it. Sources of the numbers:
# docs/modules/sim.md ("Livox Mid-360").
name: handheld-mid360
description: handheld Livox Mid-360 (non-repetitive 4-line pattern, built-in IMU in g) walked through an office into a tunnel
duration: 110
platform: handheld
world:
  kind: office-tunnel
  office:
    segments: ["room 8", "features 16", "left", "features 12", "right", "plain 16", "features 10"]
    corridor_width: 2.2
    height: 2.7
  tiles:
    rows: ["S0 S0 X0 S0 B2", ". . . . S1", ". . . . D1"]
    tile_size: 16
    tunnel_width: 4.0
    tunnel_height: 3.2
    arch_radius: 1.0
  props:
    timber_spacing: 10
    timber_probability: 0.5
    pipes: true
route:
  # Room, corridor, left corner, corridor, right corner, plain and features corridors, the
  # portal at x = 52.2, the tunnel, its 4-way at x = 92.2 (a stop there), on to x = 100.2.
  waypoints: [1.5, 0, 25.1, 0, 25.1, 14.2, 60.0, 14.2, 92.2, 14.2, 100.2, 14.2]
  stops: [4, 4]
  mean_pause: 6
robot:
  # Walking limits of the route follower (as the `handheld` scenario).
  cruise_speed: 1.25
  speed_variation: 0.15
  leg_length: 15
  min_speed: 0.9
  max_speed: 1.5
  corner_speed: 0.8
  max_accel: 1.0
  max_yaw_rate: 1.6
  max_yaw_accel: 8.0
  lookahead: 0.8
  heading_gain: 4.0
wheel:
  enabled: false
imu:
  # ICM-40609-D [TDK ICM-40609-D datasheet]: accelerometer noise 100 ug/sqrt(Hz) =
  # 9.8e-4 m/s^2/sqrt(Hz), gyro noise 4.5 mdps/sqrt(Hz) = 7.9e-5 rad/s/sqrt(Hz); 200 Hz
  # [Livox Mid-360 user manual]. Random walks and initial biases: the simulator's
  # defaults [ASSUMED] (the datasheet gives none).
  rate: 200
  accel_noise_density: 9.8e-4
  gyro_noise_density: 7.9e-5
  output_unit: g
lidar:
  model: livox-mid360
  rate_error_sigma: 0.0     # frames are 0.1 s of the device clock (no motor): dt in [0, 0.1)
  min_range: 0.1            # blind zone 0.1 m [Livox Mid-360 user manual]
  range_noise: 0.02         # range precision 2 cm (1 sigma) at 10 m [Livox Mid-360 user manual]
  beam_jitter: 0.0026       # angular precision 0.15 deg (1 sigma) [Livox Mid-360 user manual]
  # 70 m (the model's max_range) at 80 % reflectivity, 40 m at 10 %: the detection range
  # max_range * sqrt(reflectivity / detection_reflectivity) reaches 40 m at 10 % with 0.306.
  detection_reflectivity: 0.306
  mask_body: false
T_B_L:
  # The lidar in the IMU frame: the IMU chip sits at (11.0, 23.29, -44.12) mm in the point
  # cloud frame, axes aligned [Livox Mid-360 user manual], so the lidar origin is at minus
  # that in B.
  translation: [-0.011, -0.02329, 0.04412]
  rotation_xyzw: [0.0, 0.0, 0.0, 1.0]

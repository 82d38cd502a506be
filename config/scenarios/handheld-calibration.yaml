# Handheld calibration sequence: the handheld OS0-64 + IMU rig carried slowly through a
# structured room (walls, ceiling, the tile world's dead-end tunnels on both sides) while the
# user swings it on purpose: roll and pitch up to +-30 deg, yaw sweeps of +-40 deg on top of
# the walk's turns, and +-15 cm up and down (handheld.wave_*). Every axis of the lidar-IMU
# extrinsic is excited: the lever arm is seen through the rotation about each axis and the
# rotation through the turns. The lidar sits 10 cm in front of and 5 cm above the IMU,
# rotated Rz(-3 deg) Rx(2 deg).
name: handheld-calibration
description: handheld OS0-64 + IMU swung in roll, pitch, yaw and height while walked through a room (extrinsic calibration)
duration: 140
platform: handheld
world:
  kind: tiles
  tiles:
    rows: ["D0 R0 D2"]
    tile_size: 20
    room_size: 16
    room_height: 5
route:
  waypoints: [14, -4, 17, 4, 20, -4, 23, 4, 26, -4, 26, 4, 14, 4, 14, -4, 20, 0]
robot:
  cruise_speed: 0.6
  speed_variation: 0.1
  min_speed: 0.4
  max_speed: 0.8
  corner_speed: 0.4
  max_accel: 1.0
  max_yaw_rate: 1.0
  max_yaw_accel: 4.0
  lookahead: 0.8
  heading_gain: 4.0
handheld:
  nominal_speed: 0.6
  look_rate: 0.0
  tilt_rate: 0.0
  wave_roll: 0.52
  wave_pitch: 0.52
  wave_yaw: 0.7
  wave_height: 0.15
  wave_period: 5.0
wheel:
  enabled: false
lidar:
  model: os0-64
  columns: 512
  mask_body: false
T_B_L:
  translation: [0.1, 0.0, 0.05]
  rotation_xyzw: [0.0174464, -0.0004569, -0.0261730, 0.9995051]  # Rz(-3 deg) Rx(2 deg)

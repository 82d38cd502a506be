# Auto-calibration experiment (paper): the lidar translated 0.1 m along the IMU's y axis,
# no rotation; slalom over an undulating floor in a room so that the rotation (yaw from the
# turns, roll and pitch from the floor) excites the extrinsic.
name: calibration
description: slalom in a rough room with an undulating floor; lidar 0.1 m along IMU y
duration: 160
world:
  kind: tiles
  tiles:
    rows: ["D0 R0 D2"]
    tile_size: 20
    room_size: 16
    room_height: 5
  roughness:
    undulation_amplitude: 0.3
    undulation_wavelength: 8
route:
  waypoints: [14, -5, 17, 5, 20, -5, 23, 5, 26, -5, 26, 5, 14, 5, 14, -5, 20, 0]
robot:
  cruise_speed: 0.7
  max_yaw_rate: 1.0
lidar:
  model: vlp16
  # The IMU sits on top of the chassis here: the body box lies below it.
  body_min: [-0.55, -0.35, -0.5]
  body_max: [0.55, 0.35, -0.05]
T_B_L:
  translation: [0.0, 0.1, 0.0]
  rotation_xyzw: [0.0, 0.0, 0.0, 1.0]

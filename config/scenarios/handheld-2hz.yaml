# Handheld rig at 2 Hz: the handheld scenario (same world and, for the same seed, the same
# trajectory) with the lidar turning at 2 Hz, 1024 columns per revolution: 0.5 s sweeps, so
# the motion distortion of a sweep is five times larger.
# Handheld rig (a stand-in for real handheld recordings LION has never seen): an Ouster
# OS0-64-class lidar (64 rings over -45..+45 deg, 512 columns, 50 m) with an IMU, carried by
# a walking person through an office building and on into a rough tunnel (world kind
# office-tunnel: the office's far end opens into the tile tunnel). 6-DoF motion: ~1.25 m/s
# walk with a 2 Hz step bob (3 cm peak to peak), roll/pitch/yaw sway, hand tremor, fast turns
# at the corridor corners (92 deg/s, the follower's yaw-rate limit, plus the sway: about 100 deg/s), look-around yaw
# excursions of the same peak rate and occasional 15-29 deg pitch swings. No wheel odometry, no
# robot body in the lidar's view.
name: handheld-2hz
description: handheld OS0-64 at 2 Hz + IMU walked through an office into a tunnel (6-DoF gait, fast turns, no wheels)
duration: 170
platform: handheld
world:
  kind: office-tunnel
  office:
    # Ends at (52.2, 14.2) heading +x; the tunnel's first tile starts there.
    segments: ["room 8", "features 16", "left", "features 12", "right", "plain 16", "features 10"]
    corridor_width: 2.2
    height: 2.7
  tiles:
    # Tile centres x = 60.2 + 16 q, y = 14.2 - 16 r: straight, straight, 4-way with dead-end
    # stubs, straight, a bend to the south, straight, dead end.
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
  # portal at x = 52.2, the tunnel, its 4-way (a stop there), the bend (radius 8 m), south.
  waypoints: [1.5, 0, 25.1, 0, 25.1, 14.2, 60.0, 14.2, 92.2, 14.2, 116.2, 14.2,
              119.26, 13.59, 121.86, 11.86, 123.59, 9.26, 124.2, 6.2, 124.2, -15.0]
  stops: [4, 4]
  mean_pause: 6
robot:
  # Walking limits of the route follower (a person turns fast at corners).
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
lidar:
  model: os0-64
  columns: 1024
  rate: 2
  mask_body: false
T_B_L:
  translation: [0.0, 0.0, 0.1]
  rotation_xyzw: [0.0, 0.0, 0.0, 1.0]

# JPL-Corridor (paper, observability figure): an office corridor, feature-rich at both
# ends (doors, recesses, furniture: kappa(A_tt) about 2) and plain in the middle (smooth
# walls: kappa above 13).
name: jpl-corridor
description: office corridor, features at both ends, 36 m plain section in the middle
duration: 120
world:
  kind: office
  office:
    segments: ["room 6", "features 12", "plain 36", "features 12", "room 6"]
    corridor_width: 2.4
    height: 2.7
route:
  waypoints: [2, 0, 70, 0]
robot:
  cruise_speed: 0.8
lidar:
  model: vlp16
T_B_L:
  translation: [0.12, 0.0, 0.35]
  rotation_xyzw: [0.0, 0.0, 0.0, 1.0]

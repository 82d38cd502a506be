# Arch Coal Mine (paper, observability figure): a straight shaft followed by an
# intersection. In the shaft the geometry does not constrain motion along its axis
# (kappa(A_tt) > 10), at the 4-way intersection it does (kappa about 4). The cross arms are
# short dead-end stubs: the X0's north and south openings lead to '.', so rock closes them at
# the tile edge, 8 m from the centre (16 m tiles; 10 m stubs of 20 m tiles measure kappa ~3,
# 20 m S1 cross tunnels ~1.3: isotropic).
name: arch-coal-mine
description: straight coal-mine shaft into a 4-way intersection at x = 80 m and on through it (117.5 m end wall to end wall)
duration: 180
world:
  kind: tiles
  tiles:
    rows: [". . . . . . . .", "D0 S0 S0 S0 S0 X0 S0 D2", ". . . . . . . ."]   # X0 at x = 80, D2 at 112
    tile_size: 16
    tunnel_width: 5.5
    tunnel_height: 2.6
    arch_radius: 0.5
    origin: [0, 16]   # the shaft (second row) along y = 0
route:
  waypoints: [2, 0, 80, 0, 112, 0]
  stops: [1, 5]
robot:
  cruise_speed: 0.8
lidar:
  model: vlp16
T_B_L:
  translation: [0.12, 0.0, 0.35]
  rotation_xyzw: [0.0, 0.0, 0.0, 1.0]

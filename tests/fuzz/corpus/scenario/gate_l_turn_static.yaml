# Gate scenario for classic VO (ctest label gate): a shortened sequence I. The robot drives
# 5 m along a brick corridor, turns left at a plain-plaster corner and drives 3.5 m along a
# concrete corridor; static scene, the paper camera and noise.
name: gate_l_turn_static
description: "Shortened sequence I: 5 m, a left turn at a plaster corner, 3.5 m"
duration_s: 20
seed: 303
floor_plan:
  corridors:
    - name: west
      centre_line: [[-2, 0], [3, 0]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: brick, seed: 11, contrast: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
    - name: corner
      centre_line: [[3, 0], [5, 0], [5, 1.5]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: plaster, seed: 14}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
    - name: north
      centre_line: [[5, 1.5], [5, 8]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: concrete, seed: 15, contrast: 2.5, scale: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
  props:
    - {type: door, corridor: west, side: left, at_m: 1.5}
    - {type: poster, corridor: west, side: right, at_m: 2, texture: {name: poster, seed: 21}}
    - {type: door, corridor: north, side: right, at_m: 3}
    - {type: poster, corridor: north, side: left, at_m: 2, every_m: 3, texture: {name: poster, seed: 24}}
  lighting: {spacing_m: 3.0}
camera:
  mount_height_m: 0.45
robot:
  mode: follow_path
  path: [[0, 0], [5, 0], [5, 3.5]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 30
  start_delay_s: 1.0

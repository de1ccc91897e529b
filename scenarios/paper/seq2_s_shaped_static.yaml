# Paper Table I, sequence II: S-shaped corridor, static scene, robot path 35 m.
# 12 m east, left turn, 10 m north, right turn, 13 m east.
name: seq2_s_shaped_static
description: "Table I sequence II: S-shaped corridor, static background, 35 m"
duration_s: 80
seed: 102
floor_plan:
  corridors:
    - name: south
      centre_line: [[-2, 0], [12, 0], [12, 3]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: brick, seed: 31, contrast: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
    - name: middle
      centre_line: [[12, 3], [12, 7]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: plaster, seed: 32}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
    - name: north
      centre_line: [[12, 7], [12, 10], [27, 10]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: concrete, seed: 33, contrast: 2.5, scale: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
  props:
    - {type: door, corridor: south, side: left, at_m: 4, every_m: 6, until_m: 11}
    - {type: poster, corridor: south, side: right, at_m: 3, every_m: 3, until_m: 12, texture: {name: poster, seed: 41}}
    - {type: notice_board, corridor: north, side: left, at_m: 6, texture: {name: noticeboard, seed: 42}}
    - {type: door, corridor: north, side: right, at_m: 8, every_m: 5}
    - {type: pillar, corridor: north, side: left, at_m: 10}
    - {type: poster, corridor: north, side: left, at_m: 13, every_m: 3.5, texture: {name: poster, seed: 43}}
    - {type: notice_board, corridor: north, side: right, at_m: 15.5, texture: {name: noticeboard, seed: 44}}
  lighting: {spacing_m: 3.0}
camera:
  mount_height_m: 0.45
robot:
  mode: follow_path
  path: [[0, 0], [12, 0], [12, 10], [25.2, 10]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 30
  start_delay_s: 1.0

# The acceptance of the multi-motion pipeline on the whole sequence (ctest scenario_seq2_s_shaped_static,
# label paper; docs/table1.md): the robot within 0.05 m and 0.5 deg in mode multi.
expect:
  mode: multi
  bounds:
    - {metric: robot.failed, max: 0}
    - {metric: robot.rmse_position_m, max: 0.05}
    - {metric: robot.rmse_rotation_deg, max: 0.5}

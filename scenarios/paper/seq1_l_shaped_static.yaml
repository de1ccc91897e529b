# Paper Table I, sequence I: L-shaped corridor, static scene, robot path 31 m.
# The robot drives 20 m along the first leg, turns left and drives 11 m along the second.
name: seq1_l_shaped_static
description: "Table I sequence I: L-shaped corridor, static background, 31 m"
duration_s: 70
seed: 101
floor_plan:
  corridors:
    - name: west
      centre_line: [[-2, 0], [14, 0]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: brick, seed: 11, contrast: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
    - name: corner
      centre_line: [[14, 0], [20, 0], [20, 3]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: plaster, seed: 14}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
    - name: north
      centre_line: [[20, 3], [20, 13.5]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: concrete, seed: 15, contrast: 2.5, scale: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
  props:
    - {type: door, corridor: west, side: left, at_m: 3, every_m: 7}
    - {type: poster, corridor: west, side: right, at_m: 2, every_m: 3.5, texture: {name: poster, seed: 21}}
    - {type: notice_board, corridor: west, side: left, at_m: 6.5, texture: {name: noticeboard, seed: 22}}
    - {type: pillar, corridor: west, side: right, at_m: 12}
    - {type: door, corridor: north, side: right, at_m: 4, every_m: 4}
    - {type: poster, corridor: north, side: left, at_m: 2, every_m: 3, texture: {name: poster, seed: 24}}
    - {type: notice_board, corridor: north, side: right, at_m: 2, texture: {name: noticeboard, seed: 23}}
    - {type: pillar, corridor: north, side: left, at_m: 9.5}
  lighting: {spacing_m: 3.0}
camera:
  mount_height_m: 0.45
robot:
  mode: follow_path
  path: [[0, 0], [20, 0], [20, 11.1]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 30
  start_delay_s: 1.0

# The acceptance of the multi-motion pipeline on the whole sequence (ctest scenario_seq1_l_shaped_static,
# label paper; docs/table1.md): the robot within 0.05 m and 0.5 deg in mode multi.
expect:
  mode: multi
  bounds:
    - {metric: robot.failed, max: 0}
    - {metric: robot.rmse_position_m, max: 0.05}
    - {metric: robot.rmse_rotation_deg, max: 0.5}

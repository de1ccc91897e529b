# Paper Table I, sequence IV: S-shaped corridor, robot path 26 m, one significant moving box
# walking the robot's path 1.5-4 m ahead of it.
name: seq4_s_shaped_one_box
description: "Table I sequence IV: S-shaped corridor, one box leading the robot, 26 m"
duration_s: 62
seed: 104
floor_plan:
  corridors:
    - name: south
      centre_line: [[-2, 0], [8, 0], [8, 2]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: brick, seed: 81, contrast: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
    - name: middle
      centre_line: [[8, 2], [8, 6]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: plaster, seed: 82}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
    - name: north
      centre_line: [[8, 6], [8, 8], [24, 8]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: concrete, seed: 83, contrast: 2.5, scale: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
  props:
    - {type: door, corridor: south, side: left, at_m: 3, every_m: 5, until_m: 8}
    - {type: poster, corridor: south, side: right, at_m: 2, every_m: 3, until_m: 9, texture: {name: poster, seed: 91}}
    - {type: notice_board, corridor: north, side: right, at_m: 5, texture: {name: noticeboard, seed: 92}}
    - {type: door, corridor: north, side: left, at_m: 6}
    - {type: poster, corridor: north, side: left, at_m: 10, every_m: 3.5, texture: {name: poster, seed: 93}}
    - {type: door, corridor: north, side: right, at_m: 11, every_m: 5}
    - {type: pillar, corridor: north, side: left, at_m: 16}
  lighting: {spacing_m: 3.0}
camera:
  mount_height_m: 0.45
robot:
  mode: follow_path
  path: [[0, 0], [8, 0], [8, 8], [18.2, 8]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 30
  start_delay_s: 1.0
movers:
  - id: 1
    name: walker
    size: [0.7, 1.0, 1.7]  # 0.7 m along its heading, 1.0 m wide as seen from behind
    texture: {name: crate, seed: 95}
    script: {type: lead, gap_min_m: 1.5, gap_max_m: 4.0, gap_period_s: 16}

# The acceptance of the multi-motion pipeline on the whole sequence (ctest scenario_seq4_s_shaped_one_box,
# label paper; docs/table1.md): the robot within 0.05 m and 0.5 deg in mode multi; every mover
# within 0.08 m (origin against the box centre), 0.05 m after the best body-frame offset and
# 1.5 deg, tracked over at least 90 % of the frames after its detection.
expect:
  mode: multi
  bounds:
    - {metric: robot.failed, max: 0}
    - {metric: robot.rmse_position_m, max: 0.05}
    - {metric: robot.rmse_rotation_deg, max: 0.5}
    - {metric: "objects[*].rmse_position_m", max: 0.08}
    - {metric: "objects[*].rmse_position_offset_m", max: 0.05}
    - {metric: "objects[*].rmse_rotation_deg", max: 1.5}
    - {metric: "objects[*].coverage_after_detection", min: 0.9}

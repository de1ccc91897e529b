# Paper Table I, sequence V: in an open hall the robot drives 4.5 m forward and 4.5 m back
# (9 m) without turning, while one box goes round a square track ahead of it and another
# rotates in place.
name: seq5_forward_back_two_boxes
description: "Table I sequence V: forward and back over 9 m, a box on a square track and a box rotating in place"
duration_s: 26
seed: 105
floor_plan:
  corridors:
    - name: entry
      centre_line: [[-6, 0], [-1, 0]]
      width_m: 2.4
      height_m: 2.7
      wall: {name: brick, seed: 111, contrast: 2.0}
      floor: {name: tiles, seed: 112, contrast: 2.0}
  open_areas:
    - name: hall
      centre: [5, 0]
      size: [12, 9]
      height_m: 2.7
      wall: {name: brick, seed: 113, contrast: 2.0}
      floor: {name: tiles, seed: 114, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 115}
  props:
    - {type: poster, corridor: entry, side: left, at_m: 1.5, every_m: 2.5, texture: {name: poster, seed: 121}}
    - {type: notice_board, corridor: entry, side: right, at_m: 2.5, texture: {name: noticeboard, seed: 122}}
  lighting: {spacing_m: 3.0}
camera:
  mount_height_m: 0.45
robot:
  mode: forward_back
  path: [[0, 0]]
  start_yaw_deg: 0
  forward_back_distance_m: 4.5
  forward_back_legs: 2
  pause_s: 1.0
  speed_mps: 0.5
  max_accel_mps2: 0.4
  start_delay_s: 1.0
movers:
  - id: 1
    name: square_runner
    size: [0.6, 0.6, 1.0]
    texture: {name: crate, seed: 131}
    script: {type: square, centre: [6.8, 1.0], side_m: 2.0, corner_radius_m: 0.4, speed_mps: 0.45}
  - id: 2
    name: spinner
    size: [0.9, 0.5, 1.2]
    texture: {name: crate, seed: 132}
    script: {type: rotate, centre: [6.2, -1.7], yaw_rate_deg_s: 25}

# The acceptance of the multi-motion pipeline on the whole sequence (ctest scenario_seq5_forward_back_two_boxes,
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

# Gate scenario for multi-motion VO (ctest label gate, the expect: block at the end): a box
# crosses a wide corridor 3.5 m in front of the robot, left to right, while the robot drives
# slowly ahead. The box enters the view from the side, crosses it in about 4 s and leaves it;
# the robot keeps seeing the static corridor around it.
name: gate_crossing_box
description: "A box crossing the view 3.5 m ahead of a slowly driving robot"
duration_s: 9
seed: 305
floor_plan:
  corridors:
    - name: hall
      centre_line: [[-2, 0], [10, 0]]
      width_m: 5.0
      height_m: 2.7
      wall: {name: brick, seed: 11, contrast: 2.0}
      floor: {name: tiles, seed: 12, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 13}
  props:
    - {type: poster, corridor: hall, side: left, at_m: 6, texture: {name: poster, seed: 21}}
    - {type: door, corridor: hall, side: right, at_m: 7}
  lighting: {spacing_m: 3.0}
camera:
  mount_height_m: 0.45
robot:
  mode: follow_path
  path: [[0, 0], [6, 0]]
  speed_mps: 0.25
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 30
  start_delay_s: 0.5
movers:
  - id: 1
    name: crosser
    size: [0.7, 0.7, 1.2]
    texture: {name: crate, seed: 71}
    script: {type: path, start_s: 1.0, speed_mps: 0.7, waypoints: [[4.5, 2.0], [4.5, -2.0]]}
# The gate (ctest scenario_gate_crossing_box, label gate): the multi-motion acceptance on the
# whole run. The box is in view from frame 0, stands still for 1 s (30 frames), then crosses:
# labelled within 30 frames of starting to move (frames_to_detect counts from when its motion
# shows in the images, docs/metrics.md), one label all the way.
expect:
  mode: multi
  bounds:
    - {metric: robot.failed, max: 0}
    - {metric: robot.rmse_position_m, max: 0.05}
    - {metric: robot.rmse_rotation_deg, max: 0.5}
    - {metric: segmentation.misclassification, max: 0.03}
    - {metric: segmentation.missed_objects, max: 0}
    - {metric: segmentation.false_objects, max: 0}
    - {metric: segmentation.id_switches, max: 0}
    - {metric: segmentation.frames_to_detect.1, min: 0, max: 30}

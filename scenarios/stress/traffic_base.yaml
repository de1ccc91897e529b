# Base of the stress scenarios: a straight 40 m corridor, 6 m wide, that the robot drives along
# its centre line. `mmvo traffic` adds the boxes (traffic_10/20/50.yaml are its output).
name: traffic_base
description: "Stress base: 40 m x 6 m corridor, the robot drives 35 m along its centre"
duration_s: 76
seed: 201
floor_plan:
  corridors:
    - name: main
      centre_line: [[0, 0], [40, 0]]
      width_m: 6.0
      height_m: 3.0
      wall: {name: brick, seed: 71, contrast: 2.0}
      floor: {name: tiles, seed: 72, contrast: 2.0}
      ceiling: {name: ceiling_tiles, seed: 73}
  props:
    - {type: door, corridor: main, side: left, at_m: 3, every_m: 7}
    - {type: poster, corridor: main, side: right, at_m: 2.5, every_m: 4, texture: {name: poster, seed: 74}}
  lighting: {spacing_m: 3.0}
robot:
  mode: follow_path
  path: [[2, 0], [37, 0]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  start_delay_s: 1.0

# Physics-driven movers (script type physics, simulated with Bullet): the robot pushes a small
# box along its path, a box slides into another, a tall box trips over on a grippy floor, and
# a scripted box shoves a physics box ahead of it. Same corridor as traffic_base.yaml.
name: physics_boxes
description: "Physics movers: pushed, sliding, colliding and tumbling boxes in a 40 m corridor"
duration_s: 76
seed: 202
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
movers:
  - id: 1
    name: pushed
    size: [0.4, 0.4, 0.4]
    texture: {name: crate, seed: 301}
    script: {type: physics, centre: [6, 0], mass_kg: 5}
  - id: 2
    name: slider
    size: [0.5, 0.5, 0.6]
    texture: {name: crate, seed: 302}
    script: {type: physics, centre: [12, 1.8], velocity: [3.5, 0], friction: 0.15, start_s: 14}
  - id: 3
    name: struck
    size: [0.6, 0.6, 0.8]
    texture: {name: wood, seed: 303}
    script: {type: physics, centre: [15.5, 1.8], friction: 0.4}
  - id: 4
    name: tripper
    size: [0.2, 0.2, 1.5]
    texture: {name: plaster, seed: 304}
    script: {type: physics, centre: [20, -1.8], velocity: [2.5, 0], friction: 1.0, start_s: 30}
  - id: 5
    name: shover
    size: [0.6, 0.6, 1.0]
    texture: {name: crate, seed: 305}
    script: {type: back_and_forth, waypoints: [[26, -1.8], [31, -1.8]], speed_mps: 0.4, start_s: 40}
  - id: 6
    name: shoved
    size: [0.4, 0.4, 0.5]
    texture: {name: crate, seed: 306}
    script: {type: physics, centre: [27.2, -1.8], mass_kg: 8}

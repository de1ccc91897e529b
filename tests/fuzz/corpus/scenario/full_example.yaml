# An L-shaped office corridor opening into a hall, a robot driving along it and one mover of
# every script type. Lengths in metres, angles in degrees, times in seconds.
name: office_l_corridor
description: L-shaped corridor into a hall; every prop and script type
duration_s: 40
seed: 7
floor_plan:
  corridors:
    - name: main
      centre_line: [[0, 0], [20, 0], [20, 12]]
      width_m: 2.4
      height_m: 2.7
      wall: plaster
      floor: {name: tiles, seed: 21, scale: 1.5}
      ceiling: ceiling_tiles
  open_areas:
    - name: hall
      centre: [20, 16]
      size: [8, 8]
      yaw_deg: 90
      height_m: 3.2
      floor: {name: carpet, seed: 5, contrast: 0.8}
  props:
    - {type: door, corridor: main, side: left, at_m: 3, every_m: 6, until_m: 18}
    - {type: poster, corridor: main, side: right, at_m: 5.5, texture: {name: poster, seed: 42}}
    - {type: notice_board, corridor: main, side: right, at_m: 12}
    - {type: pillar, corridor: main, side: left, at_m: 24}
  skirting: {enabled: true, height_m: 0.1}
  lighting: {spacing_m: 2.5, panel_size_m: 0.6, intensity: 1.2, ambient: 0.3}
camera:
  width: 672
  height: 376
  fx: 350
  fy: 350
  cx: 336
  cy: 188
  baseline_m: 0.12
  fps: 30
  supersampling: 3
  exposure_s: 0.008
  motion_blur: true
  noise: true
  mount_height_m: 0.5
  mount_pitch_deg: 5
lidar:
  mount_height_m: 0.3
  sigma_near_m: 0.01
robot:
  mode: follow_path
  path: [[1, 0], [20, 0], [20, 14]]
  speed_mps: 0.6
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 30
  start_delay_s: 0.5
movers:
  - id: 1
    name: walker
    size: [0.5, 0.4, 1.7]
    texture: {name: crate, seed: 101}
    script: {type: lead, gap_min_m: 2, gap_max_m: 3.5, gap_period_s: 15}
  - id: 2
    name: trolley
    size: [0.8, 0.5, 1.0]
    script: {type: path, start_s: 2, speed_mps: 0.8, waypoints: [[18, -0.6], [4, -0.6]]}
  - id: 3
    name: cart
    script:
      type: square
      centre: [21, 17]
      side_m: 3
      corner_radius_m: 0.4
      speed_mps: 0.5
  - id: 4
    name: spinner
    size: [0.6, 0.6, 0.8]
    script: {type: rotate, centre: [17.5, 18.5], yaw_rate_deg_s: 20, start_yaw_deg: 45}
  - id: 5
    name: pacer
    script: {type: back_and_forth, speed_mps: 0.4, waypoints: [[17, 13.5], [17, 19]]}
  - id: 6
    name: hesitant
    script:
      type: stop_and_go
      start_s: 5
      end_s: 35
      speed_mps: 0.7
      waypoints: [[16, 0.7], [6, 0.7]]
      go_s: 3
      stop_s: 2

# Written by: mmvo generate --shape L --length 20 --movers 2 --mover-kinds lead,crossing --seed 21 -o l_lead_crossing_seed21.yaml
# A generated scenario (docs/scenarios.md#generated-scenarios): the robot drives the
# centre line of the corridor's legs; every mover was placed clear of the walls, the
# robot and the other movers at every 0.05 s, and the whole checked as mmvo simulate
# checks it.
#   leg 1: 8.7 m of path, 2.5 m wide, concrete walls
#   leg 2: 11.3 m of path, 2.5 m wide, concrete walls
#   mover 1 (lead): walks the robot's path 1.7-3.3 m ahead of it
#   mover 2 (crossing): crosses the corridor at 6.7 m of the path, 0.67 m/s
# Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)
name: generated_L_seed21
description: "Generated: L-shaped corridor, 20 m path, 2 movers (seed 21)"
duration_s: 47
seed: 491834104
floor_plan:
  corridors:
    - name: leg1
      centre_line: [[-2, 0], [9.98257129582795, 0]]
      width_m: 2.5487874892847984
      height_m: 2.52228973130125
      wall: {name: concrete, seed: 748, scale: 1, contrast: 2.272200136315364, albedo: 0}
      floor: {name: tiles, seed: 290, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 363, scale: 1, contrast: 1, albedo: 0}
    - name: leg2
      centre_line: [[8.712103928162803, 1.2743937446423992], [8.712103928162803, -15.137402436993106]]
      width_m: 2.5409347353302962
      height_m: 2.52228973130125
      wall: {name: concrete, seed: 440, scale: 1, contrast: 2.0649958999010707, albedo: 0}
      floor: {name: tiles, seed: 290, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 363, scale: 1, contrast: 1, albedo: 0}
  open_areas:
    []
  props:
    - type: door
      corridor: leg1
      side: right
      at_m: 5.236914704430415
      every_m: 5.3118479518695185
      until_m: 9.712103928162803
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 275, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg1
      side: left
      at_m: 3.9543841547990404
      every_m: 3.581932879038009
      until_m: 9.712103928162803
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 306, scale: 1, contrast: 1, albedo: 0}
    - type: notice_board
      corridor: leg1
      side: right
      at_m: 7.892838680365174
      every_m: 0
      until_m: -1
      width_m: 1.2
      height_m: 0.9
      elevation_m: 1.4
      depth_m: 0.02
      texture: {name: noticeboard, seed: 985, scale: 1, contrast: 1, albedo: 0}
    - type: door
      corridor: leg2
      side: left
      at_m: 2.8581590277545335
      every_m: 6.619782256012192
      until_m: 11.562289816479597
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 90, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg2
      side: right
      at_m: 4.016764160225423
      every_m: 3.0058544130218467
      until_m: 11.562289816479597
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 409, scale: 1, contrast: 1, albedo: 0}
    - type: notice_board
      corridor: leg2
      side: left
      at_m: 6.168050155760629
      every_m: 0
      until_m: -1
      width_m: 1.2
      height_m: 0.9
      elevation_m: 1.4
      depth_m: 0.02
      texture: {name: noticeboard, seed: 940, scale: 1, contrast: 1, albedo: 0}
  skirting:
    enabled: true
    height_m: 0.08
    depth_m: 0.012
    texture: {name: flat, seed: 8, scale: 1, contrast: 1, albedo: 0.25}
  lighting:
    spacing_m: 3
    panel_size_m: 0.6
    intensity: 1
    ambient: 0.25
camera:
  width: 672
  height: 376
  fx: 350
  fy: 350
  cx: 336
  cy: 188
  baseline_m: 0.12
  fps: 30
  supersampling: 2
  exposure_s: 0.01
  motion_blur: false
  full_well_e: 6000
  read_noise_e: 8
  exposure_gain: 1
  gamma: 2.2
  vignetting: 0.15
  noise: true
  mount_height_m: 0.45
  mount_forward_m: 0.1
  mount_pitch_deg: 0
lidar:
  enabled: true
  beams: 1081
  fov_deg: 270
  range_min_m: 0.1
  range_max_m: 30
  rate_hz: 40
  sweep_s: 0.025
  sigma_near_m: 0.01
  sigma_far_m: 0.03
  split_m: 10
  mount_height_m: 0.3
  mount_forward_m: 0.15
  noise: true
robot:
  mode: follow_path
  path: [[0, 0], [8.712103928162803, 0], [8.712103928162803, -11.287896071837197]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 29.999999999999996
  start_delay_s: 1
  body_size: [0.5, 0.4, 0.5]
movers:
  - id: 1
    name: lead_1
    size: [0.7428746049355263, 0.6097941512491848, 1.7894759082329905]
    texture: {name: crate, seed: 226, scale: 1, contrast: 1, albedo: 0}
    script:
      type: lead
      start_s: 0
      end_s: 1000000000
      gap_min_m: 1.7076743177003821
      gap_max_m: 3.32250415941021
      gap_period_s: 14.035291603742671
  - id: 2
    name: crossing_2
    size: [0.5378018137429807, 0.34026324969834465, 0.9147595433012098]
    texture: {name: crate, seed: 963, scale: 1, contrast: 1, albedo: 0}
    script:
      type: path
      start_s: 5.862174640656406
      end_s: 1000000000
      speed_mps: 0.6745040463422957
      waypoints: [[6.730553152171513, -0.8054928377709089], [6.730553152171513, 0.8054928377709089]]
# The expectations below were added by hand (docs/scenarios.md#expectations): the robot at the
# multi-motion acceptance (0.05 m, 0.5 deg) and the segmentation's misclassification at 5 %.
expect:
  mode: multi
  bounds:
    - {metric: robot.rmse_position_m, max: 0.05}
    - {metric: robot.rmse_rotation_deg, max: 0.5}
    - {metric: segmentation.misclassification, max: 0.05}

# Written by: mmvo generate --shape L --length 20 --movers 2 --mover-kinds stop_and_go,physics --seed 23 -o l_stop_and_go_physics_seed23.yaml
# A generated scenario (docs/scenarios.md#generated-scenarios): the robot drives the
# centre line of the corridor's legs; every mover was placed clear of the walls, the
# robot and the other movers at every 0.05 s, and the whole checked as mmvo simulate
# checks it.
#   leg 1: 7.6 m of path, 2.7 m wide, concrete walls
#   leg 2: 12.4 m of path, 2.9 m wide, concrete walls
#   mover 1 (stop_and_go): goes and stops along leg 2 ahead of the robot, 0.37 m/s
#   mover 2 (physics): a loose box pushed along the corridor at 5.0 m, 2.8 m/s
# Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)
name: generated_L_seed23
description: "Generated: L-shaped corridor, 20 m path, 2 movers (seed 23)"
duration_s: 47
seed: 339663271
floor_plan:
  corridors:
    - name: leg1
      centre_line: [[-2, 0], [9.072493578920417, 0]]
      width_m: 2.701354215446494
      height_m: 2.555700544955655
      wall: {name: concrete, seed: 195, scale: 1, contrast: 2.4948394383351133, albedo: 0}
      floor: {name: tiles, seed: 214, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 299, scale: 1, contrast: 1, albedo: 0}
    - name: leg2
      centre_line: [[7.621824622616241, -1.350677107723247], [7.621824622616241, 15.743034931261057]]
      width_m: 2.9013379126083514
      height_m: 2.555700544955655
      wall: {name: concrete, seed: 134, scale: 1, contrast: 2.2734448635868967, albedo: 0}
      floor: {name: tiles, seed: 214, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 299, scale: 1, contrast: 1, albedo: 0}
  open_areas:
    []
  props:
    - type: door
      corridor: leg1
      side: left
      at_m: 4.437105245815241
      every_m: 6.047390619218692
      until_m: 8.621824622616241
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 519, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg1
      side: right
      at_m: 3.9717460491072627
      every_m: 3.396761991572688
      until_m: 8.621824622616241
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 503, scale: 1, contrast: 1, albedo: 0}
    - type: notice_board
      corridor: leg1
      side: left
      at_m: 7.460800555424587
      every_m: 0
      until_m: -1
      width_m: 1.2
      height_m: 0.9
      elevation_m: 1.4
      depth_m: 0.02
      texture: {name: noticeboard, seed: 438, scale: 1, contrast: 1, albedo: 0}
    - type: door
      corridor: leg2
      side: left
      at_m: 3.257253162635061
      every_m: 5.4306875381495185
      until_m: 12.728852485107005
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 6, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg2
      side: right
      at_m: 3.1182343999992668
      every_m: 3.4338508268365078
      until_m: 12.728852485107005
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 466, scale: 1, contrast: 1, albedo: 0}
    - type: notice_board
      corridor: leg2
      side: left
      at_m: 5.97259693170982
      every_m: 0
      until_m: -1
      width_m: 1.2
      height_m: 0.9
      elevation_m: 1.4
      depth_m: 0.02
      texture: {name: noticeboard, seed: 117, scale: 1, contrast: 1, albedo: 0}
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
  path: [[0, 0], [7.621824622616241, 0], [7.621824622616241, 12.378175377383759]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 29.999999999999996
  start_delay_s: 1
  body_size: [0.5, 0.4, 0.5]
movers:
  - id: 1
    name: stop_and_go_1
    size: [0.624061840183469, 0.47900001136911724, 1.0188210593986604]
    texture: {name: crate, seed: 380, scale: 1, contrast: 1, albedo: 0}
    script:
      type: stop_and_go
      start_s: 19.475857705038628
      end_s: 1000000000
      speed_mps: 0.37236758645725726
      waypoints: [[8.632993573235858, 2.321306581488713], [8.632993573235858, 11.766144457292022]]
      go_s: 2.3334490822058864
      stop_s: 1.7417275696865548
  - id: 2
    name: physics_2
    size: [0.3844973108458202, 0.34223422188294117, 0.2950585741908063]
    texture: {name: crate, seed: 262, scale: 1, contrast: 1, albedo: 0}
    script:
      type: physics
      start_s: 4.75055249307978
      centre: [5.034298434280335, 0.8433045933226755]
      start_yaw_deg: 3.3412277047258696
      velocity: [-2.758495562909058, 0]
      spin_deg_s: -8.233488148212402
      drop_height_m: 0
      mass_kg: 18.866421792569845
      friction: 0.31582761100456136
      restitution: 0.1
# The expectations below were added by hand (docs/scenarios.md#expectations): the robot at the
# multi-motion acceptance (0.05 m, 0.5 deg) and the segmentation's misclassification at 5 %.
expect:
  mode: multi
  bounds:
    - {metric: robot.rmse_position_m, max: 0.05}
    - {metric: robot.rmse_rotation_deg, max: 0.5}
    - {metric: segmentation.misclassification, max: 0.05}

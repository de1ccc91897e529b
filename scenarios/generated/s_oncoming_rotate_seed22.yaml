# Written by: mmvo generate --shape S --length 20 --movers 2 --mover-kinds oncoming,rotate --seed 22 -o s_oncoming_rotate_seed22.yaml
# A generated scenario (docs/scenarios.md#generated-scenarios): the robot drives the
# centre line of the corridor's legs; every mover was placed clear of the walls, the
# robot and the other movers at every 0.05 s, and the whole checked as mmvo simulate
# checks it.
#   leg 1: 8.6 m of path, 2.6 m wide, concrete walls
#   leg 2: 5.9 m of path, 2.9 m wide, plaster walls
#   leg 3: 5.6 m of path, 2.7 m wide, plaster walls
#   mover 1 (oncoming): comes down leg 1 towards the robot, 0.68 m/s
#   mover 2 (rotate): spins in place beside the path at 12.9 m, -35 deg/s
# Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)
name: generated_S_seed22
description: "Generated: S-shaped corridor, 20 m path, 2 movers (seed 22)"
duration_s: 49
seed: 142475198
floor_plan:
  corridors:
    - name: leg1
      centre_line: [[-2, 0], [10.025782449390668, 0]]
      width_m: 2.5631860074679587
      height_m: 2.8848285227271737
      wall: {name: concrete, seed: 467, scale: 1, contrast: 2.0345716075664146, albedo: 0}
      floor: {name: tiles, seed: 274, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 834, scale: 1, contrast: 1, albedo: 0}
    - name: leg2
      centre_line: [[8.576989509847586, -1.2815930037339793], [8.576989509847586, 7.23350390580154]]
      width_m: 2.8975858790861655
      height_m: 2.8848285227271737
      wall: {name: plaster, seed: 994, scale: 1, contrast: 1, albedo: 0}
      floor: {name: tiles, seed: 274, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 834, scale: 1, contrast: 1, albedo: 0}
    - name: leg3
      centre_line: [[7.128196570304503, 5.8649455028140896], [17.463077850777022, 5.8649455028140896]]
      width_m: 2.737116805974901
      height_m: 2.8848285227271737
      wall: {name: plaster, seed: 280, scale: 1, contrast: 1, albedo: 0}
      floor: {name: tiles, seed: 274, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 834, scale: 1, contrast: 1, albedo: 0}
  open_areas:
    []
  props:
    - type: door
      corridor: leg1
      side: right
      at_m: 3.782598726052678
      every_m: 5.322921747817487
      until_m: 9.576989509847586
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 662, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg1
      side: left
      at_m: 3.84148978993185
      every_m: 3.151441165079106
      until_m: 9.576989509847586
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 563, scale: 1, contrast: 1, albedo: 0}
    - type: notice_board
      corridor: leg1
      side: right
      at_m: 6.444059599961422
      every_m: 0
      until_m: -1
      width_m: 1.2
      height_m: 0.9
      elevation_m: 1.4
      depth_m: 0.02
      texture: {name: noticeboard, seed: 84, scale: 1, contrast: 1, albedo: 0}
    - type: door
      corridor: leg2
      side: right
      at_m: 3.7101399794989556
      every_m: 6.869017489037258
      until_m: 6.146538506548068
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 944, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg2
      side: left
      at_m: 3.5024586459728013
      every_m: 3.5143026633271894
      until_m: 6.146538506548068
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 710, scale: 1, contrast: 1, albedo: 0}
    - type: door
      corridor: leg3
      side: right
      at_m: 3.9766656852779487
      every_m: 6.6265776741544915
      until_m: 6.0068579268814055
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 218, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg3
      side: left
      at_m: 3.1851290079424617
      every_m: 3.6622156137948267
      until_m: 6.0068579268814055
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 815, scale: 1, contrast: 1, albedo: 0}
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
  path: [[0, 0], [8.576989509847586, 0], [8.576989509847586, 5.8649455028140896], [14.13505449718591, 5.8649455028140896]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 29.999999999999996
  start_delay_s: 1
  body_size: [0.5, 0.4, 0.5]
movers:
  - id: 1
    name: oncoming_1
    size: [0.4809328902896041, 0.43807888300175635, 0.7790677055374384]
    texture: {name: crate, seed: 625, scale: 1, contrast: 1, albedo: 0}
    script:
      type: path
      start_s: 0.5252880281704138
      end_s: 1000000000
      speed_mps: 0.6838967300214236
      waypoints: [[8.036523064702783, 0.8625535622331012], [1, 0.8625535622331012]]
  - id: 2
    name: rotate_2
    size: [0.3812364672833578, 0.1976438531272665, 0.8526756770559842]
    texture: {name: crate, seed: 928, scale: 1, contrast: 1, albedo: 0}
    script:
      type: rotate
      start_s: 0.3471691346216359
      end_s: 1000000000
      centre: [7.512908200558716, 4.357433364927573]
      yaw_rate_deg_s: -35.08847907962918
      start_yaw_deg: 61.40135591514526
# The expectations below were added by hand (docs/scenarios.md#expectations): the robot at the
# multi-motion acceptance (0.05 m, 0.5 deg) and the segmentation's misclassification at 5 %.
expect:
  mode: multi
  bounds:
    - {metric: robot.rmse_position_m, max: 0.05}
    - {metric: robot.rmse_rotation_deg, max: 0.5}
    - {metric: segmentation.misclassification, max: 0.05}

# Written by: mmvo generate --shape U --length 20 --movers 2 --mover-kinds lead,rotate --seed 24 -o u_lead_rotate_seed24.yaml
# A generated scenario (docs/scenarios.md#generated-scenarios): the robot drives the
# centre line of the corridor's legs; every mover was placed clear of the walls, the
# robot and the other movers at every 0.05 s, and the whole checked as mmvo simulate
# checks it.
#   leg 1: 6.9 m of path, 2.4 m wide, brick walls
#   leg 2: 6.9 m of path, 2.9 m wide, brick walls
#   leg 3: 6.2 m of path, 2.8 m wide, concrete walls
#   mover 1 (lead): walks the robot's path 1.6-4.0 m ahead of it
#   mover 2 (rotate): spins in place beside the path at 17.8 m, 29 deg/s
# Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)
name: generated_U_seed24
description: "Generated: U-shaped corridor, 20 m path, 2 movers (seed 24)"
duration_s: 49
seed: 141082805
floor_plan:
  corridors:
    - name: leg1
      centre_line: [[-2, 0], [8.344232046397622, 0]]
      width_m: 2.428520166368421
      height_m: 2.7773375950745356
      wall: {name: brick, seed: 89, scale: 1, contrast: 2.258018773999712, albedo: 0}
      floor: {name: tiles, seed: 941, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 360, scale: 1, contrast: 1, albedo: 0}
    - name: leg2
      centre_line: [[6.870439951023596, -1.2142600831842105], [6.870439951023596, 8.339741607851549]]
      width_m: 2.9475841907480493
      height_m: 2.7773375950745356
      wall: {name: brick, seed: 135, scale: 1, contrast: 2.380491061251421, albedo: 0}
      floor: {name: tiles, seed: 941, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 360, scale: 1, contrast: 1, albedo: 0}
    - name: leg3
      centre_line: [[8.344232046397622, 6.925607315558412], [-4.508305324951864, 6.925607315558412]]
      width_m: 2.8282685845862736
      height_m: 2.7773375950745356
      wall: {name: concrete, seed: 493, scale: 1, contrast: 2.048450848212185, albedo: 0}
      floor: {name: tiles, seed: 941, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 360, scale: 1, contrast: 1, albedo: 0}
  open_areas:
    []
  props:
    - type: door
      corridor: leg1
      side: right
      at_m: 3.6724146068440984
      every_m: 6.372291862964946
      until_m: 7.870439951023597
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 704, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg1
      side: left
      at_m: 3.8399316191392523
      every_m: 3.8622680663334132
      until_m: 7.870439951023597
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 475, scale: 1, contrast: 1, albedo: 0}
    - type: notice_board
      corridor: leg1
      side: right
      at_m: 6.8585605383265715
      every_m: 0
      until_m: -1
      width_m: 1.2
      height_m: 0.9
      elevation_m: 1.4
      depth_m: 0.02
      texture: {name: noticeboard, seed: 180, scale: 1, contrast: 1, albedo: 0}
    - type: door
      corridor: leg2
      side: left
      at_m: 4.1266957768877175
      every_m: 6.88093980307074
      until_m: 7.1398673987426235
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 386, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg2
      side: right
      at_m: 3.269751092492709
      every_m: 3.3358817930583724
      until_m: 7.1398673987426235
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 936, scale: 1, contrast: 1, albedo: 0}
    - type: door
      corridor: leg3
      side: right
      at_m: 3.569821326731811
      every_m: 5.4448631518149115
      until_m: 6.677744828792016
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 852, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: leg3
      side: left
      at_m: 3.1068407158144584
      every_m: 3.1866857914574647
      until_m: 6.677744828792016
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 23, scale: 1, contrast: 1, albedo: 0}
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
  path: [[0, 0], [6.870439951023596, 0], [6.870439951023596, 6.925607315558412], [0.6664872176056047, 6.925607315558412]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 29.999999999999996
  start_delay_s: 1
  body_size: [0.5, 0.4, 0.5]
movers:
  - id: 1
    name: lead_1
    size: [0.5571215210835528, 0.7473336986691793, 1.4690803952120197]
    texture: {name: crate, seed: 615, scale: 1, contrast: 1, albedo: 0}
    script:
      type: lead
      start_s: 0
      end_s: 1000000000
      gap_min_m: 1.617822028549134
      gap_max_m: 3.991422270799804
      gap_period_s: 17.316657729631526
  - id: 2
    name: rotate_2
    size: [0.2964928967598506, 0.2869523457265044, 0.93908822195258]
    texture: {name: crate, seed: 41, scale: 1, contrast: 1, albedo: 0}
    script:
      type: rotate
      start_s: 1.0024601359445586
      end_s: 1000000000
      centre: [2.852691176813864, 7.963434987413067]
      yaw_rate_deg_s: 28.79502445784001
      start_yaw_deg: -42.13807651345241
# The expectations below were added by hand (docs/scenarios.md#expectations): the robot at the
# multi-motion acceptance (0.05 m, 0.5 deg) and the segmentation's misclassification at 5 %.
expect:
  mode: multi
  bounds:
    - {metric: robot.rmse_position_m, max: 0.05}
    - {metric: robot.rmse_rotation_deg, max: 0.5}
    - {metric: segmentation.misclassification, max: 0.05}

# Written by: mmvo traffic scenarios/stress/traffic_base.yaml --movers 10 --seed 10 -o scenarios/stress/traffic_10.yaml
# Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)
name: traffic_base_traffic_10
description: "10 traffic boxes (seed 10) added to traffic_base"
duration_s: 76
seed: 201
floor_plan:
  corridors:
    - name: main
      centre_line: [[0, 0], [40, 0]]
      width_m: 6
      height_m: 3
      wall: {name: brick, seed: 71, scale: 1, contrast: 2, albedo: 0}
      floor: {name: tiles, seed: 72, scale: 1, contrast: 2, albedo: 0}
      ceiling: {name: ceiling_tiles, seed: 73, scale: 1, contrast: 1, albedo: 0}
  open_areas:
    []
  props:
    - type: door
      corridor: main
      side: left
      at_m: 3
      every_m: 7
      until_m: -1
      width_m: 0.9
      height_m: 2.05
      elevation_m: 1.025
      depth_m: 0.04
      texture: {name: wood, seed: 7, scale: 1, contrast: 1, albedo: 0}
    - type: poster
      corridor: main
      side: right
      at_m: 2.5
      every_m: 4
      until_m: -1
      width_m: 0.6
      height_m: 0.85
      elevation_m: 1.5
      depth_m: 0.003
      texture: {name: poster, seed: 74, scale: 1, contrast: 1, albedo: 0}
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
  path: [[2, 0], [37, 0]]
  speed_mps: 0.5
  max_accel_mps2: 0.4
  max_turn_rate_deg_s: 34.37746770784939
  start_delay_s: 1
  body_size: [0.5, 0.4, 0.5]
movers:
  - id: 101
    name: traffic_101
    size: [0.31803683552350454, 0.6036828874466957, 0.8467515338050563]
    texture: {name: tiles, seed: 1101, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.243276649622752
      end_s: 1000000000
      speed_mps: 0.311025922076583
      waypoints: [[36.53877620309559, -0.9507863736773012], [33.242912924318595, -0.9507863736773012]]
  - id: 102
    name: traffic_102
    size: [0.38555508722974674, 0.4739411917184953, 0.7927605954931888]
    texture: {name: poster, seed: 1102, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.037865209300774
      end_s: 1000000000
      speed_mps: 0.23730940367310618
      waypoints: [[11.497243087808133, -1.464202076036858], [14.127282064369588, -1.464202076036858]]
  - id: 103
    name: traffic_103
    size: [0.6110722121806751, 0.5844779312614794, 0.9225566980810553]
    texture: {name: poster, seed: 1103, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.435164791226133
      end_s: 1000000000
      speed_mps: 0.5604207498845355
      waypoints: [[11.068102141139674, 0.8128811986423807], [6.923448554970281, 0.8128811986423807]]
  - id: 104
    name: traffic_104
    size: [0.770683542829799, 0.6514773999268677, 1.589153004487237]
    texture: {name: flat, seed: 1104, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.022373918280172
      end_s: 1000000000
      speed_mps: 0.8824586451928833
      waypoints: [[15.010529430035424, -2.40720222626857], [20.603871232904538, -2.40720222626857]]
  - id: 105
    name: traffic_105
    size: [0.7421029320478927, 0.4394526110308917, 1.0065328078634224]
    texture: {name: noticeboard, seed: 1105, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.87343371095977
      end_s: 1000000000
      speed_mps: 0.8794886931272046
      waypoints: [[31.19759090597583, 0.936638258300547], [27.370507629829916, 0.936638258300547]]
  - id: 106
    name: traffic_106
    size: [0.5661090947513823, 0.3497575356785684, 0.7143403839797366]
    texture: {name: crate, seed: 1106, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.505840699781125
      end_s: 1000000000
      speed_mps: 0.5411109109210912
      waypoints: [[27.40928098563413, -1.9705391585959688], [23.519992487029075, -1.9705391585959688]]
  - id: 107
    name: traffic_107
    size: [0.6158402601690265, 0.7421931547887693, 1.5230118424792842]
    texture: {name: wood, seed: 1107, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.737523027732612
      end_s: 1000000000
      speed_mps: 0.846750188092287
      waypoints: [[31.33327685757242, -0.8505595002982591], [29.344154659769885, -0.8505595002982591]]
  - id: 108
    name: traffic_108
    size: [0.6288105317832402, 0.700633607717344, 0.7929838793304487]
    texture: {name: checker, seed: 1108, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.735689922573238
      end_s: 1000000000
      speed_mps: 0.5896430080647921
      waypoints: [[24.289809102136758, 2.483816344242615], [26.762113598511263, 2.483816344242615]]
  - id: 109
    name: traffic_109
    size: [0.5091613548552805, 0.5077479157808686, 0.9213757716250615]
    texture: {name: brick, seed: 1109, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.25305529487452
      end_s: 1000000000
      speed_mps: 0.7814425435411716
      waypoints: [[19.997584975154655, 1.6092215839708923], [14.558547487818412, 1.6092215839708923]]
  - id: 110
    name: traffic_110
    size: [0.6461239280860166, 0.6752102762633008, 1.7288648441297085]
    texture: {name: flat, seed: 1110, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 3.816956137115486
      end_s: 1000000000
      speed_mps: 0.31238356187058314
      waypoints: [[37.275746653215194, 1.9878930920406752], [32.850879483904805, 1.9878930920406752]]

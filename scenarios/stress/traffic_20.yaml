# Written by: mmvo traffic scenarios/stress/traffic_base.yaml --movers 20 --seed 20 -o scenarios/stress/traffic_20.yaml
# Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)
name: traffic_base_traffic_20
description: "20 traffic boxes (seed 20) added to traffic_base"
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
    size: [0.7090633340546557, 0.4053797295440155, 1.536392966677187]
    texture: {name: poster, seed: 1101, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 5.294224741621655
      end_s: 1000000000
      speed_mps: 0.8698164086027655
      waypoints: [[10.000409837757742, -1.3680417687892326], [7.088356489857471, -1.3680417687892326]]
  - id: 102
    name: traffic_102
    size: [0.4841552669885928, 0.613388821004496, 1.2150562142486714]
    texture: {name: tiles, seed: 1102, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.307293604089795
      end_s: 1000000000
      speed_mps: 0.6016611826420679
      waypoints: [[29.277284968532378, -2.0671546816412927], [24.640667285065447, -2.0671546816412927]]
  - id: 103
    name: traffic_103
    size: [0.49408704135505566, 0.574282388096417, 1.305190688405741]
    texture: {name: concrete, seed: 1103, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.506264324798609
      end_s: 1000000000
      speed_mps: 0.4483126371958
      waypoints: [[15.86186168311431, 2.212253942285083], [17.262852363679784, 2.212253942285083]]
  - id: 104
    name: traffic_104
    size: [0.7707978610465043, 0.5290455616149459, 1.5618907147658558]
    texture: {name: brick, seed: 1104, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.16307533825932
      end_s: 1000000000
      speed_mps: 0.5485794593808949
      waypoints: [[15.038397033822859, 1.7915868162297643], [9.98467314214408, 1.7915868162297643]]
  - id: 105
    name: traffic_105
    size: [0.3737035640388427, 0.4372172151696755, 1.7769039227372345]
    texture: {name: flat, seed: 1105, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.222824614367443
      end_s: 1000000000
      speed_mps: 0.38426053631432633
      waypoints: [[37.454887895311685, 1.9472589380874803], [35.73118206666029, 1.9472589380874803]]
  - id: 106
    name: traffic_106
    size: [0.599247256814841, 0.4458404537145948, 0.9086806682116133]
    texture: {name: brick, seed: 1106, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 5.380955776120597
      end_s: 1000000000
      speed_mps: 0.5151153792084081
      waypoints: [[32.88155476959559, 0.8754178095224892], [37.16131223617259, 0.8754178095224892]]
  - id: 107
    name: traffic_107
    size: [0.3316193150808572, 0.5307440284782764, 1.2998801980865573]
    texture: {name: brick, seed: 1107, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 5.028390470347923
      end_s: 1000000000
      speed_mps: 0.45896447947177343
      waypoints: [[10.833491007270142, -2.1579747871465766], [12.544796795017788, -2.1579747871465766]]
  - id: 108
    name: traffic_108
    size: [0.42530544949075577, 0.5439821370499074, 1.4767121308227171]
    texture: {name: wood, seed: 1108, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 3.547497769183857
      end_s: 1000000000
      speed_mps: 0.3888594762642211
      waypoints: [[26.42079524986086, 1.6738180968027359], [28.751344629136693, 1.6738180968027359]]
  - id: 109
    name: traffic_109
    size: [0.4108392358646393, 0.3649126149017347, 1.0656123505088846]
    texture: {name: flat, seed: 1109, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 0.8563535754384022
      end_s: 1000000000
      speed_mps: 0.7041747505728353
      waypoints: [[22.919304301267893, 1.222611634212588], [19.50469731888649, 1.222611634212588]]
  - id: 110
    name: traffic_110
    size: [0.6407776150032617, 0.5666516834685351, 0.8334862814484936]
    texture: {name: ceiling_tiles, seed: 1110, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.373317336923585
      end_s: 1000000000
      speed_mps: 0.41014197143597464
      waypoints: [[5.454269805990293, 1.7956940006770474], [6.904966433800226, 1.7956940006770474]]
  - id: 111
    name: traffic_111
    size: [0.4449930463442154, 0.6913405458549406, 0.5043389894876104]
    texture: {name: flat, seed: 1111, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.385014850409043
      end_s: 1000000000
      speed_mps: 0.9483422198595983
      waypoints: [[3.730229283197951, 0.819909543491518], [0.671868851355629, 0.819909543491518]]
  - id: 112
    name: traffic_112
    size: [0.575860249082288, 0.5054950808197045, 0.9517355770681443]
    texture: {name: brick, seed: 1112, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 1.406055342632393
      end_s: 1000000000
      speed_mps: 0.6855191823129547
      waypoints: [[29.56213739123203, 1.9860829515749052], [32.09555170145997, 1.9860829515749052]]
  - id: 113
    name: traffic_113
    size: [0.5635429175638074, 0.3807577019612351, 0.6303704970273784]
    texture: {name: crate, seed: 1113, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.803684518445555
      end_s: 1000000000
      speed_mps: 0.8886899034778291
      waypoints: [[8.682227179824551, -2.51871063199589], [5.908429754503882, -2.51871063199589]]
  - id: 114
    name: traffic_114
    size: [0.3178588750905464, 0.5748294850519808, 1.020716281258872]
    texture: {name: brick, seed: 1114, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.980702145153762
      end_s: 1000000000
      speed_mps: 0.20572835343948395
      waypoints: [[32.89255336265594, -1.7901549910476677], [30.40284296320906, -1.7901549910476677]]
  - id: 115
    name: traffic_115
    size: [0.6626513511589435, 0.3729337047345748, 0.627321088085566]
    texture: {name: carpet, seed: 1115, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 1.0129508057148173
      end_s: 1000000000
      speed_mps: 0.8961365862249651
      waypoints: [[5.909517346927364, -0.633751444157419], [2.734824241856609, -0.633751444157419]]
  - id: 116
    name: traffic_116
    size: [0.759873965887651, 0.556386183375899, 0.9862583682561179]
    texture: {name: flat, seed: 1116, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 0.7902262861575415
      end_s: 1000000000
      speed_mps: 0.576854370566537
      waypoints: [[31.04236984117947, -1.0544150683196947], [26.830032519798316, -1.0544150683196947]]
  - id: 117
    name: traffic_117
    size: [0.7976903209485169, 0.4815363236473819, 1.6021976727835863]
    texture: {name: ceiling_tiles, seed: 1117, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 5.654792534164149
      end_s: 1000000000
      speed_mps: 0.2676305848308948
      waypoints: [[16.889900605075795, -1.0880492767045278], [15.606163161744849, -1.0880492767045278]]
  - id: 118
    name: traffic_118
    size: [0.3158480207156923, 0.5605041672646002, 1.615586176747362]
    texture: {name: wood, seed: 1118, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 8.199134254960766
      end_s: 1000000000
      speed_mps: 0.3091711006002667
      waypoints: [[3.1796117943115814, -1.641972036231647], [1.939014198227082, -1.641972036231647]]
  - id: 119
    name: traffic_119
    size: [0.751396785839108, 0.7087968852350116, 0.9620636862919916]
    texture: {name: plaster, seed: 1119, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.222059120860088
      end_s: 1000000000
      speed_mps: 0.24165242045815313
      waypoints: [[29.396493281712356, 0.8937853409952243], [23.838642015119568, 0.8937853409952243]]
  - id: 120
    name: traffic_120
    size: [0.6199232598220643, 0.44184993379174814, 1.5252398595435956]
    texture: {name: crate, seed: 1120, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 8.660285287562274
      end_s: 1000000000
      speed_mps: 0.25219051633640577
      waypoints: [[14.02710273310522, 0.6763516813503463], [15.881267122349794, 0.6763516813503463]]

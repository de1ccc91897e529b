# Written by: mmvo traffic scenarios/stress/traffic_base.yaml --movers 50 --seed 50 -o scenarios/stress/traffic_50.yaml
# Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)
name: traffic_base_traffic_50
description: "50 traffic boxes (seed 50) added to traffic_base"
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
    size: [0.43352082034526174, 0.49247651163553674, 1.1787694350991704]
    texture: {name: brick, seed: 1101, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 3.353882596240616
      end_s: 1000000000
      speed_mps: 0.5165772236800477
      waypoints: [[34.03369453206331, -2.0883260610242216], [32.362358432552064, -2.0883260610242216]]
  - id: 102
    name: traffic_102
    size: [0.4314815562235257, 0.7062780711599358, 1.5626309450407931]
    texture: {name: crate, seed: 1102, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.333807099652451
      end_s: 1000000000
      speed_mps: 0.5029307929026104
      waypoints: [[37.907324639783425, 0.7616980426280975], [34.74879747886303, 0.7616980426280975]]
  - id: 103
    name: traffic_103
    size: [0.6799441681340557, 0.6616506793425541, 1.0526898150083746]
    texture: {name: checker, seed: 1103, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 8.754991082156621
      end_s: 1000000000
      speed_mps: 0.7296902739636926
      waypoints: [[7.152462342400934, -1.2617163841422858], [2.012213463614428, -1.2617163841422858]]
  - id: 104
    name: traffic_104
    size: [0.7852398039463224, 0.33447058773335403, 1.4474843571199356]
    texture: {name: crate, seed: 1104, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.795245740015892
      end_s: 1000000000
      speed_mps: 0.5439098367938398
      waypoints: [[21.402778429322012, -2.2982203908237127], [17.250121113730625, -2.2982203908237127]]
  - id: 105
    name: traffic_105
    size: [0.30188897244325597, 0.5979504429528919, 1.6266497424403303]
    texture: {name: checker, seed: 1105, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 0.45171719182710457
      end_s: 1000000000
      speed_mps: 0.6599245639966084
      waypoints: [[9.350818860643297, 1.458671362302887], [14.003193871077315, 1.458671362302887]]
  - id: 106
    name: traffic_106
    size: [0.45899765124360425, 0.486268924828667, 1.6822549849579413]
    texture: {name: plaster, seed: 1106, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 1.9896231720883328
      end_s: 1000000000
      speed_mps: 0.6284090383620581
      waypoints: [[26.904379418180685, -0.7419619623292852], [31.714997367921132, -0.7419619623292852]]
  - id: 107
    name: traffic_107
    size: [0.5395331796273491, 0.7659808437328712, 1.1727948415742615]
    texture: {name: concrete, seed: 1107, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.136377100412927
      end_s: 1000000000
      speed_mps: 0.6711574911796909
      waypoints: [[23.974799257148046, 1.3159777835997457], [22.891721623835235, 1.3159777835997457]]
  - id: 108
    name: traffic_108
    size: [0.7094882243542561, 0.4871628147278017, 0.9740893954023242]
    texture: {name: noticeboard, seed: 1108, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.827545829434849
      end_s: 1000000000
      speed_mps: 0.9382641013978885
      waypoints: [[20.750518701329145, -1.4840194366739572], [22.24786541176075, -1.4840194366739572]]
  - id: 109
    name: traffic_109
    size: [0.780375778885023, 0.4017318101339325, 1.5236182660138748]
    texture: {name: ceiling_tiles, seed: 1109, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 3.2641622449451946
      end_s: 1000000000
      speed_mps: 0.3994862250767548
      waypoints: [[11.531979761261544, -1.0242989501117215], [12.618351537647698, -1.0242989501117215]]
  - id: 110
    name: traffic_110
    size: [0.5820037970433012, 0.656184298822587, 1.622292272753137]
    texture: {name: brick, seed: 1110, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 5.514142108915293
      end_s: 1000000000
      speed_mps: 0.9221455891081729
      waypoints: [[3.9242947961979837, 2.3381460181781915], [5.512661012095409, 2.3381460181781915]]
  - id: 111
    name: traffic_111
    size: [0.5208267536071485, 0.4761205993498574, 0.6356273775542812]
    texture: {name: tiles, seed: 1111, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.863339877008634
      end_s: 1000000000
      speed_mps: 0.5534036360387689
      waypoints: [[13.4924514713952, -0.7011061742450844], [18.86004806183343, -0.7011061742450844]]
  - id: 112
    name: traffic_112
    size: [0.761458673716745, 0.3208692796449038, 1.3623957122573331]
    texture: {name: wood, seed: 1112, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.7461235655900404
      end_s: 1000000000
      speed_mps: 0.7304919039646369
      waypoints: [[1.7163195732738803, 1.2876207046879564], [2.7603541268273775, 1.2876207046879564]]
  - id: 113
    name: traffic_113
    size: [0.47324368108583603, 0.41438635138655683, 0.7459433214172776]
    texture: {name: brick, seed: 1113, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 0.7148574680705977
      end_s: 1000000000
      speed_mps: 0.771461216478974
      waypoints: [[12.73704958789007, -2.63108604882208], [18.07532833689185, -2.63108604882208]]
  - id: 114
    name: traffic_114
    size: [0.48373523635058285, 0.3886631718220039, 1.0414175302851942]
    texture: {name: brick, seed: 1114, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.1888610448372403
      end_s: 1000000000
      speed_mps: 0.23031989059891106
      waypoints: [[29.466195867032116, 2.2229669567517503], [34.88714961995581, 2.2229669567517503]]
  - id: 115
    name: traffic_115
    size: [0.5637559729432974, 0.780023513107914, 1.4278514065441268]
    texture: {name: concrete, seed: 1115, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.921111265548731
      end_s: 1000000000
      speed_mps: 0.4470274468768007
      waypoints: [[28.32912093536264, -2.0969071950280718], [31.50610156130017, -2.0969071950280718]]
  - id: 116
    name: traffic_116
    size: [0.3632492520448776, 0.6214720623164761, 1.2582264502896412]
    texture: {name: poster, seed: 1116, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.412565905994409
      end_s: 1000000000
      speed_mps: 0.6840870010171597
      waypoints: [[3.50740124686314, -2.3378573047086553], [4.652858911244232, -2.3378573047086553]]
  - id: 117
    name: traffic_117
    size: [0.649818740385345, 0.3085309561045983, 0.9661787664063964]
    texture: {name: tiles, seed: 1117, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.215921994139659
      end_s: 1000000000
      speed_mps: 0.6884957744265969
      waypoints: [[7.130825009010943, 1.2339535401846153], [5.591530564556789, 1.2339535401846153]]
  - id: 118
    name: traffic_118
    size: [0.49577751643383083, 0.6981423710542451, 1.1316423643285178]
    texture: {name: wood, seed: 1118, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.271057524166226
      end_s: 1000000000
      speed_mps: 0.6697475444118182
      waypoints: [[8.36412397292512, -2.2165398476140252], [12.770705764786376, -2.2165398476140252]]
  - id: 119
    name: traffic_119
    size: [0.6400063532234042, 0.7729125091259341, 0.7339940061855375]
    texture: {name: brick, seed: 1119, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.019032666274661
      end_s: 1000000000
      speed_mps: 0.3353928969483211
      waypoints: [[21.50357236323312, 1.2007324279988816], [16.123418770178404, 1.2007324279988816]]
  - id: 120
    name: traffic_120
    size: [0.7506736940653483, 0.7076683198790561, 0.6719436352940245]
    texture: {name: flat, seed: 1120, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.705142084988269
      end_s: 1000000000
      speed_mps: 0.5439610709150091
      waypoints: [[11.78517780366984, 2.278292717707814], [8.969065647872908, 2.278292717707814]]
  - id: 121
    name: traffic_121
    size: [0.6537981734535052, 0.49579392004525474, 1.4630660235687531]
    texture: {name: checker, seed: 1121, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.6724509278758832
      end_s: 1000000000
      speed_mps: 0.72598030115657
      waypoints: [[16.499382244631406, 2.3529315102106456], [15.098195732560878, 2.3529315102106456]]
  - id: 122
    name: traffic_122
    size: [0.7585213489841602, 0.43207348957506336, 1.5865828534203803]
    texture: {name: brick, seed: 1122, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.674286390365205
      end_s: 1000000000
      speed_mps: 0.5044179690966245
      waypoints: [[21.999357450207516, -0.5724635587017644], [24.5059198587026, -0.5724635587017644]]
  - id: 123
    name: traffic_123
    size: [0.4826698835977158, 0.32147747582525904, 0.8012334743107143]
    texture: {name: crate, seed: 1123, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.903962080549869
      end_s: 1000000000
      speed_mps: 0.38556675007412766
      waypoints: [[25.227466448436303, 2.605863247073623], [21.11673708732387, 2.605863247073623]]
  - id: 124
    name: traffic_124
    size: [0.5834577134897243, 0.5447398745136124, 0.5751080805890053]
    texture: {name: concrete, seed: 1124, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 8.589779259924073
      end_s: 1000000000
      speed_mps: 0.5328230189356079
      waypoints: [[26.05622829520224, -1.8785895745300623], [24.670560711012143, -1.8785895745300623]]
  - id: 125
    name: traffic_125
    size: [0.4277140846927096, 0.4323171231474228, 1.137555787360088]
    texture: {name: noticeboard, seed: 1125, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.962965544768575
      end_s: 1000000000
      speed_mps: 0.9124997234018011
      waypoints: [[6.118841582078389, -2.305336585059089], [7.528540373258989, -2.305336585059089]]
  - id: 126
    name: traffic_126
    size: [0.5649734782642453, 0.442634542718286, 1.4964140118760865]
    texture: {name: poster, seed: 1126, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 8.34229734366749
      end_s: 1000000000
      speed_mps: 0.7885355669695866
      waypoints: [[35.370090851503335, 2.530460051405911], [38.96015519502628, 2.530460051405911]]
  - id: 127
    name: traffic_127
    size: [0.3258635088331302, 0.5351562876450601, 0.8218791561400522]
    texture: {name: tiles, seed: 1127, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 1.2514773432733017
      end_s: 1000000000
      speed_mps: 0.5257592130609929
      waypoints: [[38.63837609871172, -0.7470535539213783], [35.54480768482759, -0.7470535539213783]]
  - id: 128
    name: traffic_128
    size: [0.4790338045862385, 0.6111210887489607, 1.1829524109478688]
    texture: {name: brick, seed: 1128, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.222999836431628
      end_s: 1000000000
      speed_mps: 0.47901521761828286
      waypoints: [[8.450010681865384, -0.948293647889018], [10.054246629780751, -0.948293647889018]]
  - id: 129
    name: traffic_129
    size: [0.454420911513519, 0.7345488941241138, 0.7403785642244234]
    texture: {name: plaster, seed: 1129, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 3.038586973399279
      end_s: 1000000000
      speed_mps: 0.6144021635797188
      waypoints: [[30.52397975776767, 1.1241907842973031], [32.65493606663909, 1.1241907842973031]]
  - id: 130
    name: traffic_130
    size: [0.7848969824122909, 0.31937057253414175, 1.5189397183459532]
    texture: {name: poster, seed: 1130, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 0.25258577187025844
      end_s: 1000000000
      speed_mps: 0.5126535626613999
      waypoints: [[10.946953927136269, 0.6854211367624718], [12.283269773049387, 0.6854211367624718]]
  - id: 131
    name: traffic_131
    size: [0.30136509403782047, 0.42793135895515105, 1.0607197844939034]
    texture: {name: poster, seed: 1131, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.466630516520091
      end_s: 1000000000
      speed_mps: 0.9635903405225783
      waypoints: [[27.200909512849066, 2.080255506315678], [24.290135644240515, 2.080255506315678]]
  - id: 132
    name: traffic_132
    size: [0.5464515251458602, 0.6959775679355477, 1.5157692254128508]
    texture: {name: concrete, seed: 1132, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 1.8244047201228275
      end_s: 1000000000
      speed_mps: 0.8456320391270744
      waypoints: [[13.918207496504502, -1.5948974118395798], [17.59226780426875, -1.5948974118395798]]
  - id: 133
    name: traffic_133
    size: [0.6631938132416322, 0.3048204632529501, 1.1342920994562486]
    texture: {name: checker, seed: 1133, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.2969483907931023
      end_s: 1000000000
      speed_mps: 0.7574525740458118
      waypoints: [[39.39431693864266, -2.2895158903052404], [36.73187942174871, -2.2895158903052404]]
  - id: 134
    name: traffic_134
    size: [0.48819987195357833, 0.7809060915381745, 1.0546359498018436]
    texture: {name: noticeboard, seed: 1134, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.0995536697861805
      end_s: 1000000000
      speed_mps: 0.7120355427719904
      waypoints: [[26.30702229814249, 1.1173657723035477], [28.24111512640246, 1.1173657723035477]]
  - id: 135
    name: traffic_135
    size: [0.7760139972109533, 0.3956581394498031, 0.9979564345561085]
    texture: {name: wood, seed: 1135, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 3.263515794411761
      end_s: 1000000000
      speed_mps: 0.8337768672952266
      waypoints: [[24.088762066116264, -1.1537856263304982], [25.3043968277342, -1.1537856263304982]]
  - id: 136
    name: traffic_136
    size: [0.640388248053875, 0.41039951267977137, 1.4120801785067474]
    texture: {name: checker, seed: 1136, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.940106690840932
      end_s: 1000000000
      speed_mps: 0.339780192296306
      waypoints: [[18.007600072437075, 2.5919854800490896], [21.070906855457178, 2.5919854800490896]]
  - id: 137
    name: traffic_137
    size: [0.5248416750102516, 0.6126780106386436, 0.7608891585000991]
    texture: {name: checker, seed: 1137, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 9.625053283937245
      end_s: 1000000000
      speed_mps: 0.4909280834686862
      waypoints: [[38.066282761028816, 1.6183738857243801], [34.52619589169884, 1.6183738857243801]]
  - id: 138
    name: traffic_138
    size: [0.7723052723785638, 0.726043358358675, 0.7703412969454497]
    texture: {name: wood, seed: 1138, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 5.591970480862882
      end_s: 1000000000
      speed_mps: 0.4193885309191764
      waypoints: [[1.3510210187361151, -2.4699178105293913], [2.444238252348498, -2.4699178105293913]]
  - id: 139
    name: traffic_139
    size: [0.38657515380387814, 0.5225385551635535, 0.7788669751069686]
    texture: {name: tiles, seed: 1139, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 4.792791040614355
      end_s: 1000000000
      speed_mps: 0.3945910843774247
      waypoints: [[23.78617573093223, -2.3008360491382787], [22.24218592622227, -2.3008360491382787]]
  - id: 140
    name: traffic_140
    size: [0.4635396018129401, 0.3859608123312762, 0.7502610377441761]
    texture: {name: flat, seed: 1140, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.216240718335143
      end_s: 1000000000
      speed_mps: 0.5408048021609533
      waypoints: [[39.17055260331762, -1.59520411780068], [36.441808806333974, -1.59520411780068]]
  - id: 141
    name: traffic_141
    size: [0.43132144799700867, 0.5580761707031718, 1.341125148194503]
    texture: {name: noticeboard, seed: 1141, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.681073802295976
      end_s: 1000000000
      speed_mps: 0.22559475245920713
      waypoints: [[0.6593107746574697, -0.464557821853377], [3.6446501269228313, -0.464557821853377]]
  - id: 142
    name: traffic_142
    size: [0.5993442994748083, 0.3027147627837315, 0.8390691959279054]
    texture: {name: checker, seed: 1142, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 2.774447117527105
      end_s: 1000000000
      speed_mps: 0.8741518578196017
      waypoints: [[32.409820492021815, -1.3032372180770015], [28.45220297705491, -1.3032372180770015]]
  - id: 143
    name: traffic_143
    size: [0.7548635874074632, 0.43624704543008264, 1.2520931159450828]
    texture: {name: poster, seed: 1143, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 7.0370211672274845
      end_s: 1000000000
      speed_mps: 0.7780103549395563
      waypoints: [[1.3985243072322289, 0.5761422319976015], [5.734703457795282, 0.5761422319976015]]
  - id: 144
    name: traffic_144
    size: [0.6789280617013778, 0.31366042360128177, 0.8781150086580204]
    texture: {name: carpet, seed: 1144, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 5.250857231112186
      end_s: 1000000000
      speed_mps: 0.9605026253524724
      waypoints: [[33.641638212676675, -0.7291471528903548], [34.88013736005861, -0.7291471528903548]]
  - id: 145
    name: traffic_145
    size: [0.5794785111519759, 0.4085969574614245, 1.5866107713720055]
    texture: {name: wood, seed: 1145, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 6.463193586286918
      end_s: 1000000000
      speed_mps: 0.29488461377124886
      waypoints: [[26.37297331109112, -2.619427805607585], [27.379939125409262, -2.619427805607585]]
  - id: 146
    name: traffic_146
    size: [0.514453213583399, 0.6208959115671595, 1.766778196907344]
    texture: {name: ceiling_tiles, seed: 1146, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 8.349156160581142
      end_s: 1000000000
      speed_mps: 0.37205878221214483
      waypoints: [[27.797750179869666, 2.1850978457610957], [29.41384660871551, 2.1850978457610957]]
  - id: 147
    name: traffic_147
    size: [0.7466588638814755, 0.39871850313167284, 1.36039060347268]
    texture: {name: plaster, seed: 1147, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 3.284461698155501
      end_s: 1000000000
      speed_mps: 0.6459790345755096
      waypoints: [[1.0648174688269305, 1.9911306260605235], [2.4640620589701827, 1.9911306260605235]]
  - id: 148
    name: traffic_148
    size: [0.6337962186218336, 0.3655444096593344, 1.678019164033184]
    texture: {name: flat, seed: 1148, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 5.037322227721498
      end_s: 1000000000
      speed_mps: 0.7427656052674838
      waypoints: [[8.020574668157165, 0.6677313635938562], [6.946206677465679, 0.6677313635938562]]
  - id: 149
    name: traffic_149
    size: [0.44140462915295625, 0.3768981786334529, 1.3272285443166714]
    texture: {name: brick, seed: 1149, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 3.7687489839774435
      end_s: 1000000000
      speed_mps: 0.3891923778116739
      waypoints: [[38.18973867094173, 0.06981685171989715], [39.316854724671344, 0.06981685171989715]]
  - id: 150
    name: traffic_150
    size: [0.6479452020264833, 0.3224471545860114, 1.6474995704919193]
    texture: {name: tiles, seed: 1150, scale: 1, contrast: 1, albedo: 0}
    script:
      type: back_and_forth
      start_s: 1.0510240888618083
      end_s: 1000000000
      speed_mps: 0.29560976883600604
      waypoints: [[6.284691913178215, 2.048634358475013], [7.513497940478063, 2.048634358475013]]

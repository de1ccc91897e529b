frontend:
  features:
    fast_threshold: 20
    min_fast_threshold: 7
    cell_px: 32
    max_per_cell: 6
    min_features: 800
    border_px: 12
    focus_fast_threshold: 7
    focus_cell_px: 8
    focus_max_per_cell: 2
  stereo:
    patch_radius: 5
    min_disparity_px: 1
    max_disparity_px: 96
    max_lr_difference_px: 1
    uniqueness: 0.9
    sigma_disparity_px: 0.25
  grid_cell_px: 16
odometry:
  match:
    radius_px: 12
    max_hamming: 64
    ratio: 0.85
  wide_radius_px: 40
  min_matches_narrow: 80
  min_inliers: 25
  pnp:
    threshold_px: 2
    confidence: 0.999
    max_iterations: 300
    seed: 1
  adjustment:
    pixel_sigma_px: 0.7
    chi2_stereo: 7.815
    chi2_mono: 5.991
    pose_iterations: 10
    pose_rounds: 2
    local_iterations: 5
    solver: mmvo
  map:
    window_keyframes: 6
    retained_keyframes: 30
    min_depth_m: 0.3
    max_depth_m: 25
    min_found_ratio: 0.25
    min_visible_for_ratio: 8
    max_fixed_observations: 4
  keyframe_interval: 5
  keyframe_min_matches: 500
  keyframe_min_interval: 3
  restart_on_loss: 1
tracking:
  keyframe_interval: 5
  keyframe_min_matches: 500
  keyframe_min_interval: 3
  match:
    max_hamming: 50
    ratio: 0.75
  guided_matching: 0
  guided_match:
    radius_px: 8
    max_hamming: 50
    ratio: 0.8
  flow_px_per_frame: 12
  max_flow_px: 120
  pixel_sigma: 0.5
  segmentation:
    hypotheses: 300
    max_rounds: 3
    seed: 1
  ego_ratio: 4
  same_motion_chi2: 11.34
  vote:
    weights: [1, 0.8, 0.6, 0.4]
    min_coefficient: 0.3
  association:
    min_share: 0.5
    min_votes: 5
    min_new_label_points: 15
  evidence:
    inlier_chi2: 16.27
    residual_cap_chi2: 32.5
    penalty_per_parameter: 1
    min_points: 6
    keep_margin_chi2: 4
    keep_still_movers: 1
  knn:
    k: 5
    max_distance_m: 0.3
    max_distance_per_m: 0.05
    image_radius_px: 10
    image_min_votes: 2
    min_agreement: 0.6
    min_votes: 3
  reid:
    recall_keyframes: 60
    max_hamming: 50
    ratio: 0.8
    min_matches: 12
    min_share: 0.15
    look_spacing_keyframes: 5
    max_looks: 8
    max_position_gap_m: 0.75
    max_mover_speed_mps: 1.5
  focus:
    enabled: 0
    max_features: 60
    margin_px: 12
    margin_per_frame_px: 8
    hold_frames: 10
    max_area_px2: 6000
  scan_baseline_frames: 15
  scan_min_frames: 10
  scan:
    neighbour_radius_m: 0.5
    neighbour_radius_per_m: 0.05
    min_neighbours: 4
    shift_chi2: 21.1
    inlier_chi2: 16.27
    residual_cap_chi2: 100
    min_points: 6
    max_extent_m: 2.5
    penalty_per_parameter: 2
    min_gain_chi2: 40
    grow_rounds: 3
    grow_margin_chi2: 9
    shed_margin_chi2: 9
  split_labels: 1
  rescan_confirms: 1
  rescan_min_share: 0.33
  split:
    link_m: 0.5
    link_per_m: 0.05
    min_points: 3
  object_extent_m: 2.5
  retire_after_keyframes: 10
  ground_band_m: 0.02
  mover_box_margin_m: 0
objects:
  origin: box_centre
  update: offline
  max_live_objects: 32
  track:
    min_features: 10
    min_segment_poses: 10
    start_max_sigma_z_m: 0.1
    gate_margin_m: 1.5
    motion_prior_rotation_deg: 0
    motion_prior_position_m: 0
    motion_prior_window: 10
    on_floor: true
    on_floor_max_tilt_deg: 15
    on_floor_max_sigma_z_m: 0.1
    on_floor_prior_tilt_deg: 0
    on_floor_prior_height_m: 0.02
    face_heading: true
    face_heading_min_points: 25
    face_heading_min_fit: 0.5
    face_heading_min_sigma_deg: 0.3
    face_heading_drift_deg: 5
    face_heading_jump_deg: 10
    face_heading_huber: 3
    face_heading_cauchy: 2
    face_heading_step_huber: 3
    face_heading_turn_accel_deg_s2: 30
    face_heading_turn_accel_huber: 1
    face_heading_recentre: true
    face_heading_recentre_min_share: 0.5
    face_centre: true
    face_centre_drift_m: 0.05
    face_centre_jump_m: 0.1
    face_centre_odometry_m: 0.03
    face_centre_odometry_sigmas: 1
    face_centre_huber: 3
    face_centre_measure:
      min_points: 20
      surface_sigma_m: 0.02
      huber_sigmas: 2
      gate_m: 0.3
    gap_turn_from_travel: true
    travel_window_s: 1
    travel_min_m: 0.15
    travel_heading: true
    travel_heading_min_frames: 30
    travel_heading_max_spread_deg: 10
    travel_heading_min_sigma_deg: 1
    min_landmark_found: 3
    relocalise_max_distance: 50
    relocalise_ratio: 0.8
    relocalise_min_inliers: 6
    relocalise_attempts: 10
    relocalise_upright: true
    relocalise_pnp:
      threshold_px: 2
      confidence: 0.999
      max_iterations: 300
      seed: 1
    origin:
      voxel_m: 0.05
      trim_share: 0.01
      min_seen_extent_m: 0.2
      min_side_views: 3
      yaw_step_deg: 1
      core_factor: 5
      core_min_radius_m: 0.3
      floor_clearance_m: 0.03
      side_tolerance_m: 0.05
      face_band_m: 0.2
      face_share: 0.3
      surface_gap_m: 0.1
      stray_share: 0.1
    odometry:
      match:
        radius_px: 12
        max_hamming: 64
        ratio: 0.85
      wide_radius_px: 40
      min_matches_narrow: 20
      min_inliers: 8
      pnp:
        threshold_px: 2
        confidence: 0.999
        max_iterations: 300
        seed: 1
      adjustment:
        pixel_sigma_px: 0.7
        chi2_stereo: 7.815
        chi2_mono: 5.991
        pose_iterations: 10
        pose_rounds: 2
        local_iterations: 5
        solver: mmvo
      map:
        window_keyframes: 6
        retained_keyframes: 30
        min_depth_m: 0.3
        max_depth_m: 25
        min_found_ratio: 0.25
        min_visible_for_ratio: 8
        max_fixed_observations: 4
      keyframe_interval: 5
      keyframe_min_matches: 40
      keyframe_min_interval: 1
      restart_on_loss: 0

# A three-robot triangle, leader in front: the formation of the paper's experiments.
# Every key below the formation block is optional; the values written here are the
# defaults (angles rounded to the degree's tenth), shownile documents them.
# Format: plugin/config/README.md.
formation:
  robots: [leader, left, right]
  leader: leader
  # Offsets in the leader's frame (x forward, y left) [m]. Rest width 1.8 m.
  shape:
    leader: [0.0, 0.0]
    left: [-1.2, 0.9]
    right: [-1.2, -0.9]
  angle_reference: leader_heading
  links:
    - {robots: [leader, left], kind: both}
    - {robots: [leader, right], kind: both}
  ?  - {robots: [left, right], kind: linear}

gains:
  spring_stiffness_N_per_m: 30.0
  link_damping_Ns_per_m: 26.0
  torsional_stiffness_Nm_per_rad: 20.0
  body_damping_Ns_per_m: 2.0
  max_link_force_N: 10.0

scan:
  security_distance_m: 1.5
  outlier_filter: {kind: radius, radius_m: 0.15, min_neighbors: 2}
  segmentation:
    split_distance_m: 0.04
    max_point_gap_m: 0.25
    min_points: 4
    merge_max_angle_deg: 5.0
    merge_max_distance_m: 0.05

environment:
  repulsion_gain_Nm2: 4.0
  corridor_angle_threshold_deg: 15.0
  influence_zone_margin_m: 0.3
  max_segment_force_N: 40.0
  max_environment_force_N: 40.0

motion_model:        # Pioneer 3-AT
  mass_kg: 12.0
  wheel_radius_m: 0.1075
  hadf_track_m: 0.2
  moment_arm_m: 0.05
  viscous_friction_Ns: 0.645
  inertial_coefficient_per_m2: 83.33

motion_limits:
  max_forward_mps: 0.7
  max_reverse_mps: 0.3
  max_angular_deg_per_s: 86.0
  max_linear_accel_mps2: 0.5
  max_angular_accel_deg_per_s2: 115.0
  deadband_linear_mps: 0.05
  deadband_angular_deg_per_s: 2.9

controller:
  control_period_s: 0.1
  teammate_timeout_s: 1.0
  scan_timeout_s: 0.5
  stale_teammate_policy: brake
  /ax_total_force_N: 40.0
  braking_limit: true      #(forward speed <= what stops short of the nearest return ahead
  footprint_length_m: 0.51
  footprint_width_m: 0.50
  stop_margin_m: 0.15

attraction:            # straight-line G_L, where the way is clear
  gain_N_per_m: 10.0
  max_force_N: 20.0
# A t.0
  torsional_stiffness_Nm_per_rad: 20.0
  body_damping_Ns_per_m: 2.0
  max_link_forc  goal_tole_eranc  sN: tuc1k
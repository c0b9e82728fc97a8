# A three-robot triangle, leader in front: the formation of the paper's experiments.
# Every key below the formation block is optional; the values written here are the
# defaults (angles rounded to the degree's tenth), shown so this file documents them.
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
    - {robots: [left, right], kind: linear}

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
  influence_zone_margin_m: 0.0
  endpoint_repulsion: true  # beyond a segment's ends, pushed off its line (k / d^2 from the end)
  endpoint_max_angle_deg: 70.0  # ... for lines within this of the robot's heading
  max_segment_force_N: 40.0
  max_environment_force_N: 40.0

robot:               # a Pioneer 3-AT: the controller drives it, the simulator moves it, the verifier checks it
  footprint: {length_m: 0.51, width_m: 0.50}
  actuator_time_constant_s: 0.15  # the wheels' lag behind a command
  command_latency_s: 0.0          # a command's worst delay from its cycle to the motors
  dynamics:          # the motion generator's model (eq. 10-11)
    mass_kg: 12.0
    wheel_radius_m: 0.1075
    half_track_m: 0.2
    moment_arm_m: 0.05
    viscous_friction_Ns: 0.645
    inertial_coefficient_per_m2: 83.33
  limits:
    max_forward_mps: 0.7
    max_reverse_mps: 0.3
    max_angular_deg_per_s: 86.0
    max_linear_accel_mps2: 0.5
    max_angular_accel_deg_per_s2: 115.0
    deadband_linear_mps: 0.05
    deadband_angular_deg_per_s: 2.9

controller:
  control_period_s: 0.1
  max_total_force_N: 40.0
  drive_backward: false    # the laser sees ahead only: forward speed >= 0
  inputs:
    teammate_timeout_s: 1.0
    scan_timeout_s: 0.5
    stale_teammate_policy: brake
  link_detour:             # a stalled follower's blocked links pull along the teammates' trails
    enabled: true
    trail_spacing_m: 0.1   # a trail keeps a teammate's position every this far
    trail_length_m: 10.0   # ... over this much of its way
  turn_round:              # a follower whose force stays behind it turns round towards it
    enabled: true
    behind_deg: 135.0        # "behind": the force's bearing from the heading is above this
    after_s: 3.0             # ... for this long
    min_force_fraction: 0.1  # ... and the force is at least this part of max_total_force_N
  governor:
    braking_limit:         # speeds that stop the footprint short of every return, remembered return and teammate
      enabled: true
      stop_margin_m: 0.15
      teammate_position_sigmas: 3.0  # a teammate's zone's margin: at least this many sigma of the two estimates' error
      return_memory_s: 3.0           # returns out of the laser's view count for this long
    give_way:              # a follower slows while one with the right of way is beside it
      enabled: true
      along_m: 0.8
      side_m: 1.5
      speed_mps: 0.05
    stall_relief:          # a follower held in place is pushed only across by walls it is past
      enabled: true
      stall_time_s: 12.0       # ... once it has not moved stall_distance_m in this long
      stall_distance_m: 0.25
      release_distance_m: 1.0  # ... until it is this far from where it stalled
      back_off: true           # a follower stalled while giving way backs off over its own track
      back_off_distance_m: 0.5 # ... this far at most
      back_off_speed_mps: 0.1

attraction:            # straight-line G_L, where the way is clear
  gain_N_per_m: 10.0
  max_force_N: 20.0
  goal_tolerance_m: 0.25

planner:               # the leader's planner-reactor: E*, D* Lite, ND
  global_inflation:             # E*: blocked within the footprint's inscribed radius plus
    lethal_margin_m: 0.05       # this, then a cost 1 + cost_scale exp(-decay (d - lethal))
    cost_radius_m: 0.8          # out to this
    cost_scale: 2.0
    cost_decay_per_m: 6.0
  prior_wall_tolerance_m: 0.1   # returns this close to a known wall are that wall
  global_map_range_m: 4.0       # the global map takes each beam this far
  exact_seed_radius_cells: 6.0
  local_window_cells: 160
  local_resolution_m: 0.05
  local_inflation:              # D* Lite: blocked as E*, no cost beyond
    lethal_margin_m: 0.05
    cost_radius_m: 0.8
    cost_scale: 0.0
    cost_decay_per_m: 6.0
  recentre_distance_m: 1.0
  local_goal_margin_m: 0.6
  local_goal_shift_m: 1.0
  lookahead_m: 1.0
  max_force_N: 20.0
  turn_gain: 1.0
  slow_down_distance_m: 1.5
  slow_down_min_fraction: 0.3
  goal_tolerance_m: 0.3
  stuck_time_s: 40.0
  stuck_distance_m: 0.25
  nd:
    sector_count: 180
    security_distance_m: 0.4
    discontinuity_m: 0.7
    max_range_m: 4.0

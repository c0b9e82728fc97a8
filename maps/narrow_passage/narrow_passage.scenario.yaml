# The paper's experiment with the real robots: three Pioneer 3-AT in the triangle through a
# zone where only one robot fits, 300 ms control cycle as on the robots, a real robot's
# sensor and localisation noise (SICK LMS200: about 1 cm; odometry with a laser-based
# correction: 1 cm, 0.5 degree). Map: narrow_passage.yaml.
name: narrow-passage
map: {yaml: narrow_passage.yaml}
formation: ../../plugin/config/triangle.yaml
start: {x_m: 2.0, y_m: 0.0, heading_deg: 0.0}
goal: [16.0, 0.0]
leader_planner: planner_reactor
seed: 1
duration_s: 200
physics_step_ms: 10
control_period_ms: 300
laser: {field_of_view_deg: 180, resolution_deg: 1.0, max_range_m: 8.0, noise_sigma_m: 0.01, forward_m: 0.16}
localisation: {position_sigma_m: 0.01, heading_sigma_deg: 0.5}
radio: {latency_ms: 20, loss: 0.0}
verify: true
# The paper's observations (README, "Reproducing the paper"): the zone is the 1.0 m wide
# part, x 8-10 m (scripts/mapgen/narrow_passage.py).
observations:
  single_file_zone: {name: narrow zone, polygon: [[8.0, -0.5], [10.0, -0.5], [10.0, 0.5], [8.0, 0.5]]}
  min_still_cycles_at_start: 20
  max_velocity_tracking_fraction: 0.10

# The paper's second simulation: the triangle guides people out of a campus, from the square
# where a fire starts to the safe area (maps/campus, scripts/mapgen/campus.py). The main
# street is blocked by a collapsed stand that the leader's prior map does not show, so its
# E* planner must replan around it; people walk in the square and the streets.
name: campus
map: {yaml: campus.yaml}
leader_map: {yaml: campus_prior.yaml}
formation: ../../plugin/config/triangle.yaml
start: {x_m: 12.0, y_m: 50.0, heading_deg: 0.0}
goal: [72.0, 50.0]
leader_planner: planner_reactor
seed: 1
duration_s: 900
physics_step_ms: 10
control_period_ms: 100
laser: {field_of_view_deg: 180, resolution_deg: 1.0, max_range_m: 8.0, noise_sigma_m: 0.01, forward_m: 0.16}
localisation: {position_sigma_m: 0.01, heading_sigma_deg: 0.5}
radio: {latency_ms: 20, loss: 0.0}
people:
  # In the square's north-west corner, away from the start.
  - {path: [[6.5, 58.0], [10.0, 58.0]], speed_mps: 0.5, back_and_forth: true}
  # Along the main street's north kerb, ahead of the formation.
  - {path: [[28.0, 53.0], [46.0, 53.0]], speed_mps: 0.6, start_s: 5, back_and_forth: false}
  # Up and down the north street and the south street.
  - {path: [[20.0, 86.5], [60.0, 86.5]], speed_mps: 1.0, back_and_forth: true}
  - {path: [[20.0, 13.5], [60.0, 13.5]], speed_mps: 1.0, back_and_forth: true}
  # In the safe area's north-east corner, away from its entries (x 62-70 at y 40 and 60).
  - {path: [[74.0, 57.5], [81.0, 57.5]], speed_mps: 0.8, back_and_forth: true}
verify: true
# The paper's observations (README, "Reproducing the paper"): the blocked part of the main
# street is x 49.5-58 (the stand at x 50-52; the passages leave the street west of it).
observations:
  blocked_street: {name: blocked main street, polygon: [[49.5, 46.0], [58.0, 46.0], [58.0, 54.0], [49.5, 54.0]]}

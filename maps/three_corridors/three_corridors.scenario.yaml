# The paper's first simulation: the triangle through three corridors joined by a right-angle
# and a 135-degree turn, the second one narrowing below the formation's width. Map: three_corridors.yaml.
name: three-corridors
map: {yaml: three_corridors.yaml}
formation: ../../plugin/config/triangle.yaml
start: {x_m: 2.0, y_m: 0.0, heading_deg: 0.0}
goal: [21.07, 14.43]
leader_planner: planner_reactor
seed: 1
duration_s: 240
physics_step_ms: 10
control_period_ms: 100
laser: {field_of_view_deg: 180, resolution_deg: 1.0, max_range_m: 8.0, noise_sigma_m: 0.01, forward_m: 0.16}
localisation: {position_sigma_m: 0.01, heading_sigma_deg: 0.5}
radio: {latency_ms: 20, loss: 0.0}
verify: true
# The paper's observations (README, "Reproducing the paper"): deformed in corridor 2's
# narrowing (x 9-12 m, y 11.3-18.7 m with its funnels, scripts/mapgen/three_corridors.py),
# its shape back after it, smooth turning.
observations:
  narrow_zones:
    - {name: narrowing of corridor 2, polygon: [[9.0, 11.3], [12.0, 11.3], [12.0, 18.7], [9.0, 18.7]]}
  max_turn_reversals_per_min: 12

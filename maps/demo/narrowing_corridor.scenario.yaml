# The default job: the triangle formation through a corridor narrower than itself, with
# the leader's planner-reactor, SICK-like lasers with 1 cm noise, noisy localisation and a
# radio with 20 ms latency. Format: README, "Scenario files".
name: narrowing-corridor
map: {yaml: narrowing_corridor.yaml}
formation: ../../plugin/config/triangle.yaml
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
goal: [25.0, 0.0]
leader_planner: planner_reactor
seed: 1
duration_s: 150
physics_step_ms: 10
control_period_ms: 100
laser: {field_of_view_deg: 180, resolution_deg: 1.0, max_range_m: 8.0, noise_sigma_m: 0.01, forward_m: 0.16}
localisation: {position_sigma_m: 0.01, heading_sigma_deg: 0.5}
radio: {latency_ms: 20, loss: 0.0}
verify: true

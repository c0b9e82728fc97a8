# The test suite's shortened campus (tests/integration/paper_experiments_test.cpp): the
# formation starts in the main street, 20 m before the blocked part, and runs until it has
# replanned and taken the detour through a passage; the safe area stays the goal.
base: campus.scenario.yaml
name: campus-short
start: {x_m: 30.0, y_m: 50.0, heading_deg: 0.0}
duration_s: 110

# The test suite's shortened narrow passage (tests/integration/paper_experiments_test.cpp):
# the same start, through the zone (x 8-10 m) to a goal 3 m past it.
base: narrow_passage.scenario.yaml
name: narrow-passage-short
goal: [13.0, 0.0]
duration_s: 90

# The test suite's shortened narrow passage (tests/integration/paper_experiments_test.cpp):
# the same start, through the zone (x 8-10 m) to a goal 3 m past it. The time allowed is
# about the full run's 90th percentile to its goal, 3 m farther (120.6 s over 1000 seeds):
# how long the followers take to sort out at the funnel varies from seed to seed.
base: narrow_passage.scenario.yaml
name: narrow-passage-short
goal: [13.0, 0.0]
duration_s: 120

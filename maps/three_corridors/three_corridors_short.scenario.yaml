# The test suite's shortened three corridors (tests/integration/paper_experiments_test.cpp):
# the same start, through the right-angle turn and corridor 2's narrowing, to a goal 7 m past
# it in corridor 2 (y 18.7 m is the narrowing's end).
base: three_corridors.scenario.yaml
name: three-corridors-short
goal: [10.5, 26.0]
duration_s: 120

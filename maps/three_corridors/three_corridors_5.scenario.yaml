# The five-robot variant of three_corridors.scenario.yaml: the same map, start, goal, models and
# observations, with five robots (plugin/config/five_wedge.yaml) in place of the triangle.
base: three_corridors.scenario.yaml
name: three-corridors-5
formation: ../../plugin/config/five_wedge.yaml

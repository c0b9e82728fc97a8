# The five-robot variant of campus.scenario.yaml: the same map, start, goal, models and
# observations, with five robots (plugin/config/five_wedge.yaml) in place of the triangle.
base: campus.scenario.yaml
name: campus-5
formation: ../../plugin/config/five_wedge.yaml

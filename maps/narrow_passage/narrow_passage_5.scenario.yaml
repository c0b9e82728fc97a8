# The five-robot variant of narrow_passage.scenario.yaml: the same map, start, goal, models and
# observations, with five robots (plugin/config/five_wedge.yaml) in place of the triangle.
base: narrow_passage.scenario.yaml
name: narrow-passage-5
formation: ../../plugin/config/five_wedge.yaml

# The paper's campus evacuation (scripts/mapgen/campus.py draws it and gives every dimension
# with its reason): 100 m x 100 m of buildings, 8 m streets and 6 m passages, from the square
# (x 5-25, y 40-60) to the safe area (x 62-82, y 40-60). The main street is blocked at x 50-52
# in this, the world map.
image: campus.png
resolution: 0.1
origin: [0, 0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

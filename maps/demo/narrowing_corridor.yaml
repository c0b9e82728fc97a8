# The controller demo's corridor (scripts/mapgen/demo.py draws the image): 4 m wide,
# narrowing to 1.6 m for 6 m, narrower than the triangle's 1.8 m rest width.
image: narrowing_corridor.pgm
resolution: 0.05
origin: [-4, -3, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

# The paper's first simulation (scripts/mapgen/three_corridors.py draws the image and gives
# every dimension with its reason): a 4 m corridor, a right-angle turn into a 3 m corridor
# that narrows to 1.6 m, narrower than the triangle, a 135-degree turn into a third corridor,
# then a 10 m room.
image: three_corridors.pgm
resolution: 0.05
origin: [-2, -3, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

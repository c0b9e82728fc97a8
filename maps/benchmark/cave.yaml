# A 16 m x 16 m cave for the simulator benchmark (scripts/mapgen/cave.py draws the image and
# says how), the size of Stage's cave bitmap that the speed goals are measured on.
image: cave.pgm
resolution: 0.05
origin: [-8, -8, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

# The paper's experiment with three Pioneer 3-AT (scripts/mapgen/narrow_passage.py draws the
# image and gives every dimension with its reason): a 4 m corridor with a 2 m long zone in
# its middle, 1.0 m wide, where only one robot fits.
image: narrow_passage.pgm
resolution: 0.05
origin: [-3, -3, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

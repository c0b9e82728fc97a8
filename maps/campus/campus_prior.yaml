# The campus as the leader knows it beforehand: campus.yaml without the blocked main street
# (scripts/mapgen/campus.py).
image: campus_prior.png
resolution: 0.1
origin: [0, 0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

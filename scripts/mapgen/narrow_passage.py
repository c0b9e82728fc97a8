"""maps/narrow_passage: the paper's experiment with the real robots, a wide corridor with a
narrow zone in the middle where only one robot fits.

0.05 m a pixel, origin (-3, -3) m, 24 m x 6 m. The corridor is 4 m wide (y from -2 to 2)
from x = -2 to 20 m: the triangle (2.3 m over its footprints) drives in it in its rest
shape. Between x = 8 and 10 m it narrows to 1.0 m (y from -0.5 to 0.5), entered and left
through 45-degree funnels 1.5 m long (square walls left the followers facing a flat wall
that pushes straight back, and the formation stopped in front of it): a Pioneer 3-AT's footprint is 0.50 m wide, so one robot passes with 0.25 m
to spare each side, and two side by side (1.0 m) do not fit. (Narrower, the leader's E*
planner, which keeps its path 0.45 m from walls, would find no way through.) The zone is 2 m long, a little
under the formation's 1.5 m leader-follower spacing plus a footprint, so the robots are in
it one at a time. The start is at (2, 0), heading 0; the goal, (16, 0), leaves 6 m after
the zone for the formation to take its shape back.
"""
from mapgen.drawing import MapImage

ZONE = (8.0, -0.5, 10.0, 0.5)


def draw(maps_folder):
    image = MapImage(-3.0, -3.0, 24.0, 6.0, 0.05)
    image.fill(True)
    image.rectangle(-2.0, -2.0, 20.0, 2.0, occupied=False)
    # The zone's walls, with 45-degree funnels from the corridor's 4 m into its 1.0 m.
    x0, y0, x1, y1 = ZONE
    taper = 2.0 - y1
    image.polygon([(x0 - taper, 2.0), (x0, y1), (x1, y1), (x1 + taper, 2.0)])
    image.polygon([(x0 - taper, -2.0), (x0, y0), (x1, y0), (x1 + taper, -2.0)])
    image.write(maps_folder + "/narrow_passage", "narrow_passage", """
The paper's experiment with three Pioneer 3-AT (scripts/mapgen/narrow_passage.py draws the
image and gives every dimension with its reason): a 4 m corridor with a 2 m long zone in
its middle, 1.0 m wide, where only one robot fits.""")

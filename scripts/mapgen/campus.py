"""maps/campus: the paper's second simulation, the evacuation of a campus.

0.1 m a pixel, origin (0, 0), 100 m x 100 m, closed by a 0.5 m wall. Free ground with
buildings drawn in; every street is 8 m wide (three formation widths: the triangle is 2.3 m
over its footprints), every passage between buildings 6 m, 1.85 m each side of the formation.
(Before the stack's segment-end repulsion, the followers on the inside of the right-angle
turns into and out of the passages touched the buildings' corners in 8 of 12 seeds, with 4 m
passages as with 6 m; with it, in none of 100.)

- The square where the fire starts: x 5-25, y 40-60, with a fountain (a 1.5 m disc) in
  its south-west quarter. The start is at (12, 50), heading 0: the leader faces the main
  street, with 2.7 m behind the followers.
- The main street, y 46-54, runs east from the square to the safe area, x 25-62. Benches
  and bins (0.4 m discs) stand along both kerbs, 1 m in, every 10 m: 6 m stay clear between
  them.
- The safe area: an open field, x 62-82, y 40-60. The goal, (72, 50), is its centre, 47 m
  from the start along the main street: the route lies in a zone of about 50 m x 50 m,
  as in the paper.
- The blocks either side of the main street: north, buildings x 25-40 and 46-62, y 54-80,
  with a passage x 40-46 between them to the north street (y 80-88, x 5-95); south,
  buildings x 25-43 and 49-62, y 20-46, with a passage x 43-49 to the south street (y 12-20,
  x 5-95). East streets x 62-70 join the north and south streets to the safe area
  (y 60-80 and 20-40); buildings fill the rest of the campus up to the wall.
- The blocked street: a collapsed stand across the main street, x 50-52, all of its 8 m. It
  is in the world map (campus.png) but not in the leader's prior map (campus_prior.png): the
  leader's planner first routes along the main street, meets the block in its laser 8 m
  ahead and must replan through a passage (the detours are 40 m longer either way).
"""
from mapgen.drawing import MapImage

STREET_C = (25.0, 46.0, 62.0, 54.0)   # the main street
BLOCK = (50.0, 46.0, 52.0, 54.0)      # the collapsed stand, world map only


def campus(with_block):
    image = MapImage(0.0, 0.0, 100.0, 100.0, 0.1)
    image.border(0.5)
    # Buildings: everything between the wall and the streets, squares and fields below
    # is built over; the open ground is then cut out of it.
    image.rectangle(0.5, 0.5, 99.5, 99.5)
    for x0, y0, x1, y1 in [
        (5.0, 40.0, 25.0, 60.0),     # the square
        STREET_C,                    # the main street
        (62.0, 40.0, 82.0, 60.0),    # the safe area
        (40.0, 54.0, 46.0, 80.0),    # the north passage
        (43.0, 20.0, 49.0, 46.0),    # the south passage
        (5.0, 80.0, 95.0, 88.0),     # the north street
        (5.0, 12.0, 95.0, 20.0),     # the south street
        (62.0, 60.0, 70.0, 80.0),    # east street, north
        (62.0, 20.0, 70.0, 40.0),    # east street, south
        (5.0, 60.0, 13.0, 80.0),     # west street, north: the square to the north street
        (5.0, 20.0, 13.0, 40.0),     # west street, south
    ]:
        image.rectangle(x0, y0, x1, y1, occupied=False)
    image.disc(10.0, 44.5, 1.5)      # the fountain
    for x in (30.0, 40.0, 60.0):     # benches and bins along the kerbs of the main street
        image.disc(x, 47.0, 0.4)
        image.disc(x, 53.0, 0.4)
    if with_block:
        image.rectangle(*BLOCK)
    return image


def draw(maps_folder):
    campus(True).write(maps_folder + "/campus", "campus", """
The paper's campus evacuation (scripts/mapgen/campus.py draws it and gives every dimension
with its reason): 100 m x 100 m of buildings, 8 m streets and 6 m passages, from the square
(x 5-25, y 40-60) to the safe area (x 62-82, y 40-60). The main street is blocked at x 50-52
in this, the world map.""", image_format="png")
    campus(False).write(maps_folder + "/campus", "campus_prior", """
The campus as the leader knows it beforehand: campus.yaml without the blocked main street
(scripts/mapgen/campus.py).""", image_format="png")

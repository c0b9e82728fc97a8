"""maps/demo/narrowing_corridor: the controller demo's corridor.

A corridor 4 m wide along +x from x = -3 m, narrowing at 45 degrees to 1.6 m between
x = 9.2 m and 15.2 m (narrower than the triangle formation's 1.8 m rest width), then
widening again; walls 0.2 m thick; closed behind the start and at x = 30 m. 0.05 m per
pixel, origin (-4, -3) m, so the image covers x in [-4, 31) and y in [-3, 3).
"""
from mapgen.drawing import MapImage

WALL = 0.2


def half_width(x):
    if x < 8.0:
        return 2.0
    if x < 9.2:
        return 2.0 - (x - 8.0)
    if x < 15.2:
        return 0.8
    if x < 16.4:
        return 0.8 + (x - 15.2)
    return 2.0


def occupied(x, y):
    if x < -3.0 - WALL or x > 30.0 + WALL or abs(y) > 2.0 + WALL:
        return False
    if x < -3.0 or x > 30.0:
        return True
    return abs(y) >= half_width(x)


def draw(maps_folder):
    image = MapImage(-4.0, -3.0, 35.0, 6.0, 0.05)
    image.paint(occupied)
    image.write(maps_folder + "/demo", "narrowing_corridor", """
The controller demo's corridor (scripts/mapgen/demo.py draws the image): 4 m wide,
narrowing to 1.6 m for 6 m, narrower than the triangle's 1.8 m rest width.""")

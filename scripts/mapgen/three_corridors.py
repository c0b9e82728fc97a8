"""maps/three_corridors: the paper's first simulation, three corridors joined by sudden turns.

Solid rock with free space carved out, 0.05 m a pixel, origin (-2, -3) m, 30 m x 31 m. The
triangle formation is 1.8 m wide between its followers' centres, 2.3 m over the footprints.

- Corridor 1: x from -1 to 12 m, 4 m wide (y from -2 to 2): the formation fits as it is.
  The start is at (2, 0), heading 0, with room behind the followers.
- A right-angle turn to the left into corridor 2, 3 m wide (x from 9 to 12 m), up to
  y = 27 m: a little wider than the formation. Between y = 12 and 18 m it is 1.6 m wide,
  narrower than the formation, with 45-degree funnels from 3 m at both ends (as in the demo
  corridor). The first funnel begins 8.6 m after the turn, so the formation has its shape
  back when it meets it; it has to stretch into a file to pass and open up again after.
- A sharper turn, 135 degrees to the right at the top of corridor 2, into corridor 3, 4 m
  wide and 10 m long, heading -45 degrees from (10.5, 25) m.
- The way out: a 10 m x 10 m room, x from 16 to 26 m and y from 8 to 18 m, that corridor
  3 enters at its top-left corner. Here the formation takes its shape back; the goal,
  (22, 12) m, is 7 m from the mouth, so the shape has room to settle before it.
"""
import math

from mapgen.drawing import MapImage

C2_LEFT, C2_RIGHT, C2_TOP = 9.0, 12.0, 27.0
NARROW_HALF_WIDTH = 0.8
NARROW_FROM_Y, NARROW_TO_Y = 12.0, 18.0
C3_START = (10.5, 25.0)
CHAMFER_Y = 19.5
C3_HEADING = math.radians(-45.0)
C3_LENGTH = 10.0


def c3_end():
    return (C3_START[0] + C3_LENGTH * math.cos(C3_HEADING), C3_START[1] + C3_LENGTH * math.sin(C3_HEADING))


def wedge_tip_y():
    """Where corridor 3's right-hand edge meets corridor 2's right wall [m]."""
    dx, dy = math.cos(C3_HEADING), math.sin(C3_HEADING)
    x0, y0 = C3_START[0] + 2.0 * dy, C3_START[1] - 2.0 * dx  # the edge's start, 2 m to the right
    return y0 + (C2_RIGHT - x0) * dy / dx


def room():
    """The room's corners [m]: corridor 3's end lies 1.5 m inside its left and top walls."""
    ex, ey = c3_end()
    return (ex - 1.5, ey - 8.5, ex + 8.5, ey + 1.5)


def goal():
    x0, y0, x1, y1 = room()
    return (0.5 * (x0 + x1), 0.5 * (y0 + y1))


def corridor_corners(start, heading, length, width):
    dx, dy = math.cos(heading), math.sin(heading)
    nx, ny = -dy, dx
    h = width / 2
    (x0, y0), (x1, y1) = start, (start[0] + length * dx, start[1] + length * dy)
    return [(x0 + h * nx, y0 + h * ny), (x1 + h * nx, y1 + h * ny), (x1 - h * nx, y1 - h * ny), (x0 - h * nx, y0 - h * ny)]


def draw(maps_folder):
    image = MapImage(-2.0, -3.0, 30.0, 31.0, 0.05)
    image.fill(True)
    image.rectangle(-1.0, -2.0, 12.0, 2.0, occupied=False)               # corridor 1
    image.rectangle(C2_LEFT, -2.0, C2_RIGHT, C2_TOP, occupied=False)     # corridor 2
    # The narrowing of corridor 2: rock on both sides, with 45-degree funnels.
    centre = 0.5 * (C2_LEFT + C2_RIGHT)
    half = 0.5 * (C2_RIGHT - C2_LEFT)
    taper = half - NARROW_HALF_WIDTH
    for side in (-1.0, 1.0):
        wall, inner = centre + side * half, centre + side * NARROW_HALF_WIDTH
        image.polygon([(wall, NARROW_FROM_Y - taper), (inner, NARROW_FROM_Y), (inner, NARROW_TO_Y),
                       (wall, NARROW_TO_Y + taper)])
    image.polygon(corridor_corners(C3_START, C3_HEADING, C3_LENGTH, 4.0), occupied=False)  # corridor 3
    # The rock between corridors 2 and 3 ends in a 45-degree wedge; its tip is cut level at
    # CHAMFER_Y (see the module's note).
    image.polygon([(C2_RIGHT, CHAMFER_Y), (C2_RIGHT, wedge_tip_y() + 0.01),
                   (C2_RIGHT + wedge_tip_y() - CHAMFER_Y, CHAMFER_Y)], occupied=False)
    image.rectangle(*room(), occupied=False)                               # the room
    image.write(maps_folder + "/three_corridors", "three_corridors", """
The paper's first simulation (scripts/mapgen/three_corridors.py draws the image and gives
every dimension with its reason): a 4 m corridor, a right-angle turn into a 3 m corridor
that narrows to 1.6 m, narrower than the triangle, a 135-degree turn into a third corridor,
then a 10 m room.""")

"""maps/benchmark/cave: a 16 m x 16 m cave, for measuring the simulator's speed.

The figures the harness is compared with are Stage 4.3's, measured with Pioneers wandering
Stage's 16 m `cave` bitmap. Stage's image is not ours to ship, so this is a cave of the same
size and kind, grown by a cellular automaton (seeded, so the same every time): 0.25 m
cells, 45 % rock at first, five rounds of "rock where at least five of the nine cells
around are rock", a 0.25 m border, and the pockets that the largest open region does not
reach filled in, so every free cell can be driven to. Drawn at 0.05 m a pixel (320 x 320),
the resolution of a typical map_server map.
"""
import random

from mapgen.drawing import MapImage

SIZE_M = 16.0
CELL_M = 0.25
SEED = 4


def grow_cave():
    n = int(SIZE_M / CELL_M)
    rng = random.Random(SEED)
    rock = [[i in (0, n - 1) or j in (0, n - 1) or rng.random() < 0.45 for j in range(n)] for i in range(n)]
    for _ in range(5):
        rock = [[i in (0, n - 1) or j in (0, n - 1) or
                 sum(rock[a][b] for a in range(i - 1, i + 2) for b in range(j - 1, j + 2)) >= 5
                 for j in range(n)] for i in range(n)]
    # Keep the largest open region.
    region = [[-1] * n for _ in range(n)]
    sizes = []
    for i in range(n):
        for j in range(n):
            if rock[i][j] or region[i][j] >= 0:
                continue
            label, stack, size = len(sizes), [(i, j)], 0
            region[i][j] = label
            while stack:
                a, b = stack.pop()
                size += 1
                for da, db in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                    c, d = a + da, b + db
                    if not rock[c][d] and region[c][d] < 0:
                        region[c][d] = label
                        stack.append((c, d))
            sizes.append(size)
    largest = sizes.index(max(sizes))
    return [[rock[i][j] or region[i][j] != largest for j in range(n)] for i in range(n)]


def draw(maps_folder):
    rock = grow_cave()
    image = MapImage(-SIZE_M / 2, -SIZE_M / 2, SIZE_M, SIZE_M, 0.05)
    image.paint(lambda x, y: rock[int((x + SIZE_M / 2) / CELL_M)][int((y + SIZE_M / 2) / CELL_M)])
    image.write(maps_folder + "/benchmark", "cave", """
A 16 m x 16 m cave for the simulator benchmark (scripts/mapgen/cave.py draws the image and
says how), the size of Stage's cave bitmap that the speed goals are measured on.""")

"""A map image in the map_server convention, drawn in world metres.

Pixels are free (254) or occupied (0); row 0 is the image's top, the map's largest y. The
image is written as binary PGM (or, for large maps, as an 8-bit greyscale PNG, which
compresses them a hundredfold) beside a map_server YAML file that places it in the world.
"""
import os
import struct
import zlib


class MapImage:
    """A width_m x height_m area from (origin_x, origin_y) [m], at `resolution` m a pixel."""

    def __init__(self, origin_x, origin_y, width_m, height_m, resolution):
        self.origin_x, self.origin_y = origin_x, origin_y
        self.resolution = resolution
        self.width = int(round(width_m / resolution))
        self.height = int(round(height_m / resolution))
        self.occupied = bytearray(self.width * self.height)  # 1 = occupied, by (row, column)

    def centre(self, row, column):
        """World coordinates [m] of a pixel's centre."""
        return (self.origin_x + (column + 0.5) * self.resolution,
                self.origin_y + (self.height - 1 - row + 0.5) * self.resolution)

    def paint(self, predicate, occupied=True):
        """Sets every pixel whose centre satisfies predicate(x, y) to `occupied`."""
        value = 1 if occupied else 0
        for row in range(self.height):
            for column in range(self.width):
                if predicate(*self.centre(row, column)):
                    self.occupied[row * self.width + column] = value

    def _pixel_range(self, x0, y0, x1, y1):
        r = self.resolution
        c0 = max(0, int(round((min(x0, x1) - self.origin_x) / r)))
        c1 = min(self.width, int(round((max(x0, x1) - self.origin_x) / r)))
        top = self.origin_y + self.height * r
        r0 = max(0, int(round((top - max(y0, y1)) / r)))
        r1 = min(self.height, int(round((top - min(y0, y1)) / r)))
        return r0, r1, c0, c1

    def rectangle(self, x0, y0, x1, y1, occupied=True):
        """Sets the pixels of the axis-aligned rectangle between the two corners [m]."""
        r0, r1, c0, c1 = self._pixel_range(x0, y0, x1, y1)
        value = 1 if occupied else 0
        for row in range(r0, r1):
            self.occupied[row * self.width + c0:row * self.width + c1] = bytes([value]) * max(0, c1 - c0)

    def disc(self, cx, cy, radius, occupied=True):
        """Sets the pixels whose centres lie within `radius` of (cx, cy) [m]."""
        r0, r1, c0, c1 = self._pixel_range(cx - radius, cy - radius, cx + radius, cy + radius)
        value = 1 if occupied else 0
        for row in range(r0, r1):
            for column in range(c0, c1):
                x, y = self.centre(row, column)
                if (x - cx) ** 2 + (y - cy) ** 2 <= radius * radius:
                    self.occupied[row * self.width + column] = value

    def polygon(self, points, occupied=True):
        """Sets the pixels whose centres lie inside the polygon of (x, y) corners [m]."""
        xs, ys = [p[0] for p in points], [p[1] for p in points]
        r0, r1, c0, c1 = self._pixel_range(min(xs), min(ys), max(xs), max(ys))
        value = 1 if occupied else 0
        n = len(points)
        for row in range(r0, r1):
            for column in range(c0, c1):
                x, y = self.centre(row, column)
                inside = False
                for k in range(n):
                    (xa, ya), (xb, yb) = points[k], points[(k + 1) % n]
                    if (ya > y) != (yb > y) and x < xa + (y - ya) * (xb - xa) / (yb - ya):
                        inside = not inside
                if inside:
                    self.occupied[row * self.width + column] = value

    def fill(self, occupied=True):
        """Sets every pixel."""
        self.occupied = bytearray([1 if occupied else 0]) * (self.width * self.height)

    def border(self, thickness):
        """Walls `thickness` [m] thick along the image's four edges."""
        x1 = self.origin_x + self.width * self.resolution
        y1 = self.origin_y + self.height * self.resolution
        x0, y0, t = self.origin_x, self.origin_y, thickness
        self.rectangle(x0, y0, x1, y0 + t)
        self.rectangle(x0, y1 - t, x1, y1)
        self.rectangle(x0, y0, x0 + t, y1)
        self.rectangle(x1 - t, y0, x1, y1)

    def _png(self, pixels):
        def chunk(kind, data):
            return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
        rows = b"".join(b"\x00" + pixels[r * self.width:(r + 1) * self.width] for r in range(self.height))
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.width, self.height, 8, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))

    def write(self, folder, name, description, image_format="pgm"):
        """Writes folder/name.pgm (or .png) and folder/name.yaml, the YAML headed by
        `description`."""
        os.makedirs(folder, exist_ok=True)
        pixels = bytes(0 if v else 254 for v in self.occupied)
        with open(os.path.join(folder, name + "." + image_format), "wb") as out:
            if image_format == "png":
                out.write(self._png(pixels))
            else:
                out.write(b"P5\n%d %d\n255\n" % (self.width, self.height))
                out.write(pixels)
        with open(os.path.join(folder, name + ".yaml"), "w") as out:
            for line in description.strip().splitlines():
                out.write(("# " + line).rstrip() + "\n")
            out.write("image: %s.%s\n" % (name, image_format))
            out.write("resolution: %g\n" % self.resolution)
            out.write("origin: [%g, %g, 0.0]\n" % (self.origin_x, self.origin_y))
            out.write("negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
        print("wrote", os.path.join(folder, name + "." + image_format))

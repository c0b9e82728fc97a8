"""What the report pages share: the assets inlined into them, images as data URIs, and the
world map's image with where it lies in the world (metrics.json's "map")."""
import base64
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def asset(name):
    """The text of one of the pages' assets beside this file (report.css, replay.js)."""
    with open(os.path.join(HERE, name)) as f:
        return f.read()


def png_data_uri(path):
    """A PNG file as a data URI, so a page holds its figures."""
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


def map_image(metrics):
    """The world map's picture as read (rows from the top) and its placement: the world
    position of its lower left corner and its size [m]; None when the image is not found."""
    m = metrics.get("map", {})
    image = m.get("image")
    if not image or not os.path.exists(image):
        return None
    import matplotlib.image as mpimg
    picture = mpimg.imread(image)
    r = m["resolution_m"]
    return {"picture": picture, "origin_m": list(m["origin_m"]),
            "size_m": [picture.shape[1] * r, picture.shape[0] * r]}

"""Makes the texture lab's images (labs.md §8): face-a.png … face-f.png, 256 × 256, a large
white letter A…F on its own colour, and background.png, lab 25's full-screen background; and
the solar scene's bodies other than the earth: sun.png, planet-2.png, planet-3.png and
moon.png, 512 × 256 equirectangular maps (north at the top), from seeded noise; and lab 24's
winter scene (§9): snow.png, 128 × 128 snow that tiles both ways, and ice.png, 128 × 128 ice
whose alpha lies between 0.3 and 0.8 (its background is background.png).

The letters are drawn with Ubuntu Light, the Latin font egui ships and the app's window shows
(epaint_default_fonts, found in the cargo registry). Needs Pillow: pip install pillow.

    python3 assets/textures/make_textures.py
"""

import glob
import os

from PIL import Image, ImageDraw, ImageFont

HERE = os.path.dirname(os.path.abspath(__file__))
FACES = {
    "a": (220, 40, 40),  # red
    "b": (40, 170, 60),  # green
    "c": (40, 80, 220),  # blue
    "d": (230, 200, 30),  # yellow
    "e": (30, 200, 210),  # cyan
    "f": (210, 50, 200),  # magenta
}


def font(size):
    pattern = os.path.expanduser(
        "~/.cargo/registry/src/*/epaint_default_fonts-*/fonts/Ubuntu-Light.ttf"
    )
    paths = sorted(glob.glob(pattern))
    if not paths:
        raise SystemExit("Ubuntu-Light.ttf not found: build the project once (cargo build)")
    return ImageFont.truetype(paths[-1], size)


def face(letter, colour):
    image = Image.new("RGBA", (256, 256), colour + (255,))
    draw = ImageDraw.Draw(image)
    # A border, so a face's edges show on the cube.
    draw.rectangle([0, 0, 255, 255], outline=(255, 255, 255, 255), width=6)
    draw.text((128, 128), letter.upper(), font=font(200), fill=(255, 255, 255, 255), anchor="mm")
    image.save(os.path.join(HERE, f"face-{letter}.png"), optimize=True)


def background():
    # A winter night: a sky from deep blue to pale at the horizon, a snowy ground below.
    width, height = 512, 256
    image = Image.new("RGBA", (width, height))
    pixels = image.load()
    horizon = int(height * 0.7)
    for y in range(height):
        for x in range(width):
            if y < horizon:
                t = y / horizon
                colour = (int(10 + 90 * t), int(20 + 110 * t), int(60 + 140 * t))
            else:
                t = (y - horizon) / (height - horizon)
                colour = (int(200 + 40 * t), int(210 + 35 * t), int(225 + 25 * t))
            pixels[x, y] = colour + (255,)
    draw = ImageDraw.Draw(image)
    # Stars at fixed places (a simple linear congruential sequence, so the file is the same
    # every time).
    seed = 12345
    for _ in range(80):
        seed = (seed * 1103515245 + 12345) % 2**31
        x = seed % width
        seed = (seed * 1103515245 + 12345) % 2**31
        y = seed % (horizon - 10)
        draw.point((x, y), fill=(255, 255, 230, 255))
    image.save(os.path.join(HERE, "background.png"), optimize=True)


class Noise:
    """Value noise on a grid that wraps east–west, from a fixed seed: the same file every time."""

    def __init__(self, seed, cells_x, cells_y, tiles=False):
        self.cells_x, self.cells_y, self.tiles = cells_x, cells_y, tiles
        state = seed
        self.values = []
        for _ in range(cells_x * (cells_y + 1)):
            state = (state * 1103515245 + 12345) % 2**31
            self.values.append(state / 2**31)

    def at(self, u, v):
        x, y = u * self.cells_x, v * self.cells_y
        x0, y0 = int(x), min(int(y), self.cells_y - 1)
        tx, ty = x - x0, y - y0
        tx, ty = tx * tx * (3 - 2 * tx), ty * ty * (3 - 2 * ty)

        def value(i, j):
            if self.tiles:
                j %= self.cells_y
            return self.values[(j * self.cells_x) + (i % self.cells_x)]

        top = value(x0, y0) * (1 - tx) + value(x0 + 1, y0) * tx
        bottom = value(x0, y0 + 1) * (1 - tx) + value(x0 + 1, y0 + 1) * tx
        return top * (1 - ty) + bottom * ty

    def fractal(self, u, v, octaves, layers):
        return sum(layer.at(u, v) * 0.5**i for i, layer in enumerate(layers[:octaves])) / sum(
            0.5**i for i in range(octaves)
        )


def body(name, colour_of, seed):
    width, height = 512, 256
    layers = [Noise(seed + i, 8 * 2**i, 4 * 2**i) for i in range(4)]
    image = Image.new("RGBA", (width, height))
    pixels = image.load()
    for y in range(height):
        for x in range(width):
            u, v = x / width, y / height
            n = layers[0].fractal(u, v, 4, layers)
            pixels[x, y] = tuple(max(0, min(255, int(c))) for c in colour_of(n, v)) + (255,)
    image.save(os.path.join(HERE, f"{name}.png"), optimize=True)


def sun(n, v):
    return (255, 150 + 100 * n, 30 + 60 * n)


def banded_green(n, v):
    # Bands along the latitude, wobbled by the noise: a gas giant's look.
    import math

    band = 0.5 + 0.5 * math.sin(v * 28 + n * 4)
    return (40 + 60 * band, 120 + 100 * band, 60 + 40 * n)


def red(n, v):
    dark = 1.0 if n < 0.45 else 0.0
    return (200 - 70 * dark + 40 * n, 80 - 30 * dark + 30 * n, 50 + 20 * n)


def moon(n, v):
    grey = 110 + 120 * n
    return (grey, grey, grey * 1.03)


def tiling(name, size, seed, pixel_of):
    layers = [Noise(seed + i, 4 * 2**i, 4 * 2**i, tiles=True) for i in range(4)]
    image = Image.new("RGBA", (size, size))
    pixels = image.load()
    for y in range(size):
        for x in range(size):
            n = layers[0].fractal(x / size, y / size, 4, layers)
            pixels[x, y] = tuple(max(0, min(255, int(round(c)))) for c in pixel_of(n))
    image.save(os.path.join(HERE, f"{name}.png"), optimize=True)


def snow(n):
    # Bright snow with faint blue-grey drifts.
    grey = 215 + 40 * n
    return (grey - 12 * (1 - n), grey - 6 * (1 - n), grey + 4, 255)


def ice(n):
    # Pale cyan ice, clearer (alpha 0.3) where the noise is low, cloudier (0.8) where high.
    return (150 + 80 * n, 210 + 40 * n, 240 + 15 * n, 255 * (0.3 + 0.5 * n))


if __name__ == "__main__":
    for letter, colour in FACES.items():
        face(letter, colour)
    background()
    body("sun", sun, 101)
    body("planet-2", banded_green, 202)
    body("planet-3", red, 303)
    body("moon", moon, 404)
    tiling("snow", 128, 505, snow)
    tiling("ice", 128, 606, ice)

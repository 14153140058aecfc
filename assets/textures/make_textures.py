"""Makes the texture lab's images (labs.md §8): face-a.png … face-f.png, 256 × 256, a large
white letter A…F on its own colour, and background.png, lab 25's full-screen background.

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


if __name__ == "__main__":
    for letter, colour in FACES.items():
        face(letter, colour)
    background()

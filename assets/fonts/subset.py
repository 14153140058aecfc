#!/usr/bin/env python3
"""Makes assets/fonts/PhongLabHangul-Regular.ttf: NanumGothic cut down to the Hangul the app
can need, renamed as the SIL OFL asks of a modified font (its Reserved Font Names include
"Nanum" and "NanumGothic").

The glyphs kept: the 2,350 Hangul syllables of KS X 1001 (the everyday set, so scenes written
by others can show Korean too), the compatibility jamo, and every character of
src/text/ko.rs that egui's own fonts lack.

    sudo apt-get install fonts-nanum && pip install fonttools
    python3 assets/fonts/subset.py            # from the repository root
"""

import pathlib
import re
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "/usr/share/fonts/truetype/nanum/NanumGothic.ttf")
OUT = ROOT / "assets" / "fonts" / "PhongLabHangul-Regular.ttf"
FAMILY = "PhongLab Hangul"


def ks_x_1001_syllables():
    # A syllable in KS X 1001 takes two bytes in EUC-KR; the others take eight (jamo).
    return [chr(c) for c in range(0xAC00, 0xD7A4) if len(chr(c).encode("euc_kr")) == 2]


def korean_strings_text():
    source = (ROOT / "src" / "text" / "ko.rs").read_text(encoding="utf-8")
    return "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', source))


def main():
    chars = set(ks_x_1001_syllables())
    chars |= {chr(c) for c in range(0x3131, 0x318F)}
    chars |= {c for c in korean_strings_text() if ord(c) >= 0x1100}
    options = subset.Options()
    options.hinting = False
    options.drop_tables += ["TSI0", "TSI1", "TSI2", "TSI3", "TSI5", "DSIG"]
    options.name_IDs = ["*"]
    font = TTFont(SOURCE)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=sorted(ord(c) for c in chars))
    subsetter.subset(font)
    names = font["name"]
    postscript = FAMILY.replace(" ", "") + "-Regular"
    for record in list(names.names):
        if record.nameID in (1, 16):
            record.string = FAMILY
        elif record.nameID in (4,):
            record.string = FAMILY + " Regular"
        elif record.nameID == 3:
            record.string = postscript + ";phong-lab subset"
        elif record.nameID == 6:
            record.string = postscript
        elif record.nameID in (17,):
            record.string = "Regular"
    font.save(OUT)
    print(f"{OUT.relative_to(ROOT)}: {len(chars)} characters, {OUT.stat().st_size} bytes")


if __name__ == "__main__":
    main()

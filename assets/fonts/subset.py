#!/usr/bin/env python3
"""Makes the three fonts rotlab ships (committed beside this script; CI never runs it).

egui's default fonts are 0.65 MiB of the wasm; rotlab needs Latin, Greek and the mathematical
symbols, so it ships subsets instead (about a fifth of the size), without hinting (egui draws
unhinted outlines):

  ubuntu-light-derivative-rotlab.ttf  Ubuntu Light (egui's proportional font): what it has of
                                      the text and symbol ranges.
                                      Renamed "Ubuntu Light derivative rotlab" as the Ubuntu Font
                                      Licence 1.0 asks of a modified version (UFL.txt).
  hack-subset.ttf                     Hack Regular (egui's monospace font), text + arrows + maths.
                                      MIT + Bitstream Vera licence (Hack-LICENSE.txt).
  dejavu-sans-subset.ttf              DejaVu Sans: every glyph of the text and symbol ranges that
                                      Ubuntu Light lacks (→ ∘ ‖ ᵀ ⚠ ✓ …). Bitstream Vera + public
                                      domain (DejaVu-LICENSE.txt).

Inputs: Ubuntu-Light.ttf and Hack-Regular.ttf from the `epaint_default_fonts` 0.37.0 crate (in
~/.cargo/registry once rotlab has been built), DejaVuSans.ttf from Debian's fonts-dejavu-core.
Needs fontTools (`pip install fonttools`). Run from anywhere: `python3 assets/fonts/subset.py`.
"""
import glob
import io
import os
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

HERE = os.path.dirname(os.path.abspath(__file__))


def ranges(*pairs):
    return {c for a, b in pairs for c in range(a, b + 1)}


# Text: Latin (ASCII, Latin-1, Latin Extended-A), Greek, punctuation, super- and subscripts,
# currency, letterlike symbols, number forms.
TEXT = ranges((0x20, 0x7E), (0xA0, 0x17F), (0x370, 0x3FF), (0x2000, 0x206F), (0x2070, 0x209F),
              (0x20A0, 0x20BF), (0x2100, 0x214F), (0x2150, 0x218F))
# Symbols: modifier letters (ᵀ), arrows, mathematical operators, technical symbols, geometric
# shapes, a few signs (⚠ ☀ ★ ✓ ✗) and angle brackets; U+FFFD for what nothing else draws.
SYMBOLS = ranges((0x1D2C, 0x1D6A), (0x2190, 0x21FF), (0x2200, 0x22FF), (0x2300, 0x23FF),
                 (0x25A0, 0x25FF), (0x2600, 0x2612), (0x2639, 0x263C), (0x2660, 0x2667),
                 (0x26A0, 0x26A1), (0x2713, 0x2718), (0x2726, 0x272A), (0x27E8, 0x27E9),
                 (0xFFFD, 0xFFFD))
MONO_EXTRA = ranges((0x2190, 0x21FF), (0x2200, 0x22FF))


def egui_font(name):
    found = sorted(glob.glob(os.path.expanduser(
        f"~/.cargo/registry/src/*/epaint_default_fonts-0.37.0/fonts/{name}")))
    if not found:
        sys.exit(f"{name} not found: build rotlab once so cargo fetches epaint_default_fonts 0.37.0")
    return found[-1]


def rename(font, family, postscript):
    """Sets the family, full and PostScript names (name IDs 1, 3, 4, 6, 16) on every platform."""
    for record in font["name"].names:
        if record.nameID in (1, 16):
            record.string = family
        elif record.nameID in (3, 4):
            record.string = f"{family} Regular" if record.nameID == 4 else f"{family}; subset"
        elif record.nameID == 6:
            record.string = postscript


def make(source, out, codepoints, family=None, postscript=None):
    options = subset.Options()
    options.hinting = False
    options.desubroutinize = True
    options.name_IDs = ["*"]
    options.notdef_outline = True
    options.drop_tables += ["FFTM", "TTFA"]
    font = TTFont(source)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=codepoints)
    subsetter.subset(font)
    if family:
        rename(font, family, postscript)
    buffer = io.BytesIO()
    font.save(buffer)
    data = buffer.getvalue()
    with open(os.path.join(HERE, out), "wb") as f:
        f.write(data)
    print(f"{out}: {len(font.getGlyphOrder())} glyphs, {len(data)} bytes")


def main():
    ubuntu = egui_font("Ubuntu-Light.ttf")
    hack = egui_font("Hack-Regular.ttf")
    dejavu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    make(ubuntu, "ubuntu-light-derivative-rotlab.ttf", TEXT | SYMBOLS,
         family="Ubuntu Light derivative rotlab", postscript="UbuntuLight-derivative-rotlab")
    make(hack, "hack-subset.ttf", TEXT | MONO_EXTRA)
    in_ubuntu = set(TTFont(ubuntu).getBestCmap())
    make(dejavu, "dejavu-sans-subset.ttf", (TEXT | SYMBOLS) - in_ubuntu)


if __name__ == "__main__":
    main()

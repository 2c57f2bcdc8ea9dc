#!/usr/bin/env python3
"""Checks that no two tick labels on an axis of a gnuplot SVG overlap, and that each lies on
the canvas.

Usage: tick_labels.py FILE.svg...

A tick label is a text of gnuplot's SVG terminal that is a number ("-2000", " 0.5"), drawn
unrotated at translate(x, y) with its font-size and text-anchor. Labels anchored "middle" at
one y form a horizontal axis; labels anchored "end" (or "start") at one x a vertical axis.
Each label's box is bounded as output/plot.hpp bounds it for the layouts (the same numbers:
docs/cli.md, "Figures"): gnuplot's "Sans" is DejaVu Sans, whose widest glyph of a number is a
digit (0.636 em), and pngcairo draws a font of S points S * 4/3 px high on the same canvas, so
a label of n characters is at most n * 0.64 * 4/3 * S px wide, and a line 1.2 em high (0.95 em
above the baseline, 0.25 em below). Two neighbouring labels on an axis must be at least GAP em
apart (0.5 em, the layouts' tick_gap_em); a smaller gap, an overlap, or a box off the canvas
fails.

Exit 0 and one line per file (axes and labels checked) when every file holds; 1 with every
offending pair otherwise. Standard library only.
"""
import re
import sys
import xml.etree.ElementTree as ET

GLYPH_EM = 0.64
PX_PER_POINT = 4.0 / 3.0
ASCENT_EM, DESCENT_EM = 0.95, 0.25
GAP_EM = 0.5
NUMBER = re.compile(r"^\s*[-+\u2212]?(\d+(\.\d*)?|\.\d+)\s*$")
TRANSLATE = re.compile(r"translate\(\s*([-0-9.e]+)\s*,\s*([-0-9.e]+)\s*\)(.*)")


def labels(path):
    """The tick labels of `path`: (text, x, y, font size, anchor), and the canvas size."""
    root = ET.parse(path).getroot()
    # The dynamic SVG has a viewBox and no width/height.
    _, _, width, height = (float(v) for v in root.get("viewBox").split())
    out = []
    for g in root.iter("{http://www.w3.org/2000/svg}g"):
        m = TRANSLATE.match(g.get("transform", ""))
        if not m or "rotate" in m.group(3):
            continue
        texts = [t for t in g if t.tag.endswith("text")]
        if len(texts) != 1:
            continue
        text = "".join(texts[0].itertext())
        if not NUMBER.match(text):
            continue
        out.append((text, float(m.group(1)), float(m.group(2)), float(g.get("font-size", "12")),
                    g.get("text-anchor", "start")))
    return out, width, height


def box(label):
    """The bounding box (left, right, top, bottom) [px] of a label."""
    text, x, y, size, anchor = label
    em = size * PX_PER_POINT
    w = len(text) * GLYPH_EM * em
    left = {"start": x, "middle": x - w / 2, "end": x - w}[anchor]
    return left, left + w, y - ASCENT_EM * em, y + DESCENT_EM * em


def check(path):
    found, width, height = labels(path)
    axes = {}
    for label in found:
        text, x, y, size, anchor = label
        key = ("horizontal", round(y, 1)) if anchor == "middle" else ("vertical", anchor, round(x, 1))
        axes.setdefault(key, []).append(label)
    problems = []
    for key, members in axes.items():
        horizontal = key[0] == "horizontal"
        members.sort(key=lambda l: l[1] if horizontal else l[2])
        for a, b in zip(members, members[1:]):
            ba, bb = box(a), box(b)
            gap = bb[0] - ba[1] if horizontal else bb[2] - ba[3]
            least = GAP_EM * a[3] * PX_PER_POINT
            if gap < least:
                problems.append(f"{path}: tick labels {a[0].strip()!r} and {b[0].strip()!r} on the "
                                f"{key[0]} axis at {key[-1]} are {gap:.1f} px apart (< {least:.1f} px)")
        for label in members:
            left, right, top, bottom = box(label)
            if left < 0 or right > width or top < 0 or bottom > height:
                problems.append(f"{path}: tick label {label[0].strip()!r} at ({label[1]}, {label[2]}) "
                                f"is off the {width:g} x {height:g} canvas")
    if not axes:
        problems.append(f"{path}: no tick labels found")
    return problems, len(axes), len(found)


def main(paths):
    if not paths:
        print(__doc__, file=sys.stderr)
        return 2
    failed = False
    for path in paths:
        problems, axes, count = check(path)
        for p in problems:
            print(p)
        failed = failed or bool(problems)
        if not problems:
            print(f"{path}: {axes} axes, {count} tick labels, none closer than {GAP_EM} em")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

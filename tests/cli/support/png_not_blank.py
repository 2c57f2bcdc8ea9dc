#!/usr/bin/env python3
"""Checks that a PNG (8-bit RGB or RGBA, as Chromium's screenshots are) has the expected size
and is not blank: at least MIN_FRACTION of its pixels differ from its most common pixel.

Usage: png_not_blank.py FILE WIDTH HEIGHT MIN_FRACTION
Exit 0 and one line of numbers when it holds; 1 with the reason otherwise. Standard library
only (zlib and struct), so the test needs nothing beyond Python 3.
"""
import collections
import struct
import sys
import zlib


def pixels(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    at, idat, width, height, colour = 8, b"", 0, 0, 0
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise ValueError(f"bit depth {depth}, colour type {colour}: only 8-bit RGB/RGBA is read")
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + b) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xFF
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def main():
    path, want_width, want_height, min_fraction = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
    width, height, channels, rows = pixels(path)
    if (width, height) != (want_width, want_height):
        print(f"{path}: {width}x{height}, expected {want_width}x{want_height}")
        return 1
    counts = collections.Counter()
    for row in rows[::4]:  # every 4th row and column: plenty for a fraction, 16x faster
        for x in range(0, width, 4):
            counts[row[x * channels:x * channels + 3]] += 1
    total = sum(counts.values())
    common, n = counts.most_common(1)[0]
    fraction = 1.0 - n / total
    print(f"{path}: {width}x{height}, {len(counts)} colours, {fraction:.3f} of the pixels differ from the "
          f"most common #{common.hex()}")
    if fraction < min_fraction:
        print(f"{path}: blank: fewer than {min_fraction} of the pixels differ from the background")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

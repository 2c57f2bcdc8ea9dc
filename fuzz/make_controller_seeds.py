#!/usr/bin/env python3
"""Writes the hand-made seeds of fuzz/corpus/controller_step (input layout: the header of
fuzz/controller_step.cpp). Run from the repository root: python3 fuzz/make_controller_seeds.py"""
import math
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "controller_step")
DOMAIN = {"y": 1e7, "psi": 1e3, "r": 1.0}
SPECIAL = {"nan": 0, "inf": 1, "-inf": 2, "0": 3, "denorm": 5, "max": 8, "1e200": 10, "-1e200": 11}


def scaled(value, bound):
    return struct.pack("<H", max(0, min(65535, round((value / bound + 1.0) * 32767.5))))


def dt_scaled(dt):
    return struct.pack("<H", round(math.log(dt / 1e-6) / math.log(1e6) * 65535))


def field(spec, bound, is_dt=False):
    """(encoding, bytes) of one field: a float (domain-scaled), ("raw", x), ("special", name) or None (repeat)."""
    if spec is None:
        return 3, b""
    if isinstance(spec, tuple) and spec[0] == "raw":
        return 1, struct.pack("<d", spec[1])
    if isinstance(spec, tuple) and spec[0] == "special":
        return 2, bytes([SPECIAL[spec[1]]])
    return 0, dt_scaled(spec) if is_dt else scaled(spec, bound)


def call(y, psi, r, dt):
    parts = [field(y, DOMAIN["y"]), field(psi, DOMAIN["psi"]), field(r, DOMAIN["r"]), field(dt, 0, True)]
    shape = sum(enc << (2 * i) for i, (enc, _) in enumerate(parts))
    return bytes([shape]) + b"".join(data for _, data in parts)


def header(controller, params=None):
    if params is None:
        return bytes([controller, 0])
    return bytes([controller, 1]) + bytes(params)


def approach(n, y0=300.0, dt=0.05):
    """A vessel closing on the line: y decays, psi and r small, fixed dt."""
    calls = []
    for i in range(n):
        t = i * dt
        y = y0 * math.exp(-t / 20.0)
        calls.append(call(y, -0.5 * math.exp(-t / 10.0), 0.05 * math.exp(-t / 10.0), dt))
    return b"".join(calls)


def write(name, data):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)


def main():
    os.makedirs(OUT, exist_ok=True)
    names = ["tlc", "ndo-tlc", "fdo-tlc"]
    for c, name in enumerate(names):
        write(f"seed-{name}-approach", header(c) + approach(60))
        # One NaN sample, then a burst of inf, then valid data again (issue 4 item 2).
        faults = (approach(10) + call(("special", "nan"), None, None, None) + approach(3) +
                  b"".join(call(None, None, ("special", "inf"), None) for _ in range(5)) + approach(10))
        write(f"seed-{name}-nan-burst", header(c) + faults)
        # Bad dt: 0, negative, infinite, NaN; then a good one.
        bad_dt = approach(5) + call(None, None, None, ("special", "0")) + call(None, None, None, ("raw", -1.0)) + \
            call(None, None, None, ("special", "inf")) + call(None, None, None, ("special", "nan")) + approach(5)
        write(f"seed-{name}-bad-dt", header(c) + bad_dt)
        # Finite but absurd: |r| = 1e200 overflows r^3 (numerical_fault), then valid data.
        absurd = approach(5) + call(None, None, ("special", "1e200"), None) + \
            call(("special", "max"), ("raw", 1e300), ("raw", -1e150), ("raw", 1e-300)) + approach(5)
        write(f"seed-{name}-absurd-finite", header(c) + absurd)
        # Tuned parameters (bytes mapped onto the valid ranges) and a huge dt.
        write(f"seed-{name}-params", header(c, [40, 200, 255, 255, 255, 255, 0]) + approach(20) +
              call(None, None, None, ("raw", 1e6)) + approach(5))


if __name__ == "__main__":
    main()

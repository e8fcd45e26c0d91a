#!/usr/bin/env python3
"""Writes profiles/trajectories/normal-gait.csv: one stride of a normal walking knee curve.

The shape is the textbook description of the sagittal knee angle in level walking at a
comfortable speed (as gait-analysis texts draw it, e.g. Perry and Burnfield's "Gait Analysis" and
Winter's "Biomechanics and Motor Control of Human Movement"): about 5 deg at heel strike, a
loading-response flexion of about 18 deg at 15 % of the stride, back to about 5 deg in terminal
stance (40 %), then pre-swing flexion through toe-off (about 38 deg at 62 %) to the swing peak of
about 63 deg at 72 %, and extension again before the next heel strike. The key points below are
read off that description, not measured data; a smooth periodic curve (six harmonics, fitted by
least squares) goes through them, sampled at 100 Hz over a 1.1 s stride slowed to 40 % of its
pace (2.75 s). The file starts at the
terminal-stance minimum (where the knee is nearly still), not at heel strike, so the exercise
starts and ends at rest on the curve; 0.05 s held at each end (the knee nearly still there) bring
the spline's curvature at its ends to almost nothing, so the moves that join two repetitions
start and end at rest.

Usage: tools/gait-knee-curve.py [OUT.csv]   (default: profiles/trajectories/normal-gait.csv)
"""
import math
import os
import sys

STRIDE_S = 1.1
# Written at 40 % of walking pace (a 2.75 s stride): at full pace the curve asks for about
# 330 deg/s and 4400 deg/s^2, beyond the usual motion limits (180 deg/s, 1000 deg/s^2), which
# every bundled exercise keeps; a protocol's speed_*_percent plays it faster where a profile allows.
PACE = 0.4
HOLD_S = 0.05  # held at each end
RATE_HZ = 100
HARMONICS = 6
# (percent of the stride, knee flexion in deg)
KEY_POINTS = [
    (0, 5), (3, 8), (7, 14), (15, 18), (22, 15), (30, 9), (40, 5), (48, 8), (55, 17),
    (62, 38), (67, 55), (72, 63), (77, 60), (83, 48), (90, 25), (95, 10), (98, 6),
]


def solve(a, b):
    """Gaussian elimination with partial pivoting: a x = b."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(n):
            if r != c:
                f = m[r][c] / m[c][c]
                for k in range(c, n + 1):
                    m[r][k] -= f * m[c][k]
    return [m[i][n] / m[i][i] for i in range(n)]


def basis(x):
    row = [1.0]
    for h in range(1, HARMONICS + 1):
        row += [math.cos(2 * math.pi * h * x), math.sin(2 * math.pi * h * x)]
    return row


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        root, "profiles", "trajectories", "normal-gait.csv")
    rows = [basis(p / 100.0) for p, _ in KEY_POINTS]
    ys = [y for _, y in KEY_POINTS]
    n = len(rows[0])
    ata = [[sum(r[i] * r[j] for r in rows) for j in range(n)] for i in range(n)]
    aty = [sum(r[i] * y for r, y in zip(rows, ys)) for i in range(n)]
    coef = solve(ata, aty)
    samples = round(STRIDE_S / PACE * RATE_HZ)
    curve = lambda x: sum(c * b for c, b in zip(coef, basis(x)))
    # The stance minimum between 30 % and 50 % of the stride, to a thousandth of the stride.
    start = min((k / 1000.0 for k in range(300, 501)), key=curve)
    with open(out, "w") as f:
        f.write("# One stride of a normal walking knee curve from the terminal-stance minimum "
                "(tools/gait-knee-curve.py)\n")
        f.write("t_s,theta_deg\n")
        hold = round(HOLD_S * RATE_HZ)
        for k in range(samples + 1 + 2 * hold):
            x = min(max(k - hold, 0), samples) / samples
            y = curve(start + x)
            f.write("%.2f,%.3f\n" % (k / RATE_HZ, max(0.0, y)))


if __name__ == "__main__":
    main()

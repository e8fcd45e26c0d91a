#!/usr/bin/env python3
"""Writes profiles/trajectories/identification-multisine.csv: the bundled identification exercise
(docs/identification.md, "The exercise").

A multisine of five tones about 60 deg, every tone a whole number of cycles of the 40 s period,
faded in and out over 2.5 s (sin^2) so the exercise starts and ends at rest at 60 deg. The tones
span 0.05 to 1.575 Hz: the slow ones carry the knee through 16..104 deg (gravity over a wide
angle, slow motion both ways), the fast ones give speeds up to about 100 deg/s and accelerations
up to about 650 deg/s^2 (inertia and viscous friction), inside the default limits of 180 deg/s and
1000 deg/s^2. Fixed phases (Schroeder's rule) keep the peaks low. Sampled at 100 Hz; the project
reads it through a clamped cubic spline.
"""
import math
import sys

PERIOD_S = 40.0
CENTRE_DEG = 60.0
TONES = [(2, 21.0), (7, 9.0), (17, 7.0), (33, 4.0), (63, 3.0)]  # (cycles per period, amplitude deg)
FADE_S = 2.5
RATE_HZ = 100


def angle_deg(t):
    n = len(TONES)
    total = 0.0
    for k, (cycles, amp) in enumerate(TONES, start=1):
        phase = -math.pi * k * (k - 1) / n  # Schroeder phases
        total += amp * math.sin(2 * math.pi * cycles / PERIOD_S * t + phase)
    # The tones' sum at t = 0 is not 0: fade the deviation from the centre in and out.
    w = 1.0
    if t < FADE_S:
        w = math.sin(0.5 * math.pi * t / FADE_S) ** 2
    elif t > PERIOD_S - FADE_S:
        w = math.sin(0.5 * math.pi * (PERIOD_S - t) / FADE_S) ** 2
    return CENTRE_DEG + w * total


def main():
    out = sys.stdout
    out.write("# KJO Sim identification exercise: a 40 s multisine about 60 deg, 100 Hz "
              "(tools/identification-exercise.py)\n")
    out.write("t_s,theta_deg\n")
    for i in range(int(PERIOD_S * RATE_HZ) + 1):
        t = i / RATE_HZ
        out.write(f"{t:.2f},{angle_deg(t):.4f}\n")


if __name__ == "__main__":
    main()

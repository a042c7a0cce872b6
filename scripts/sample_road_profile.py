#!/usr/bin/env python3
"""The sample recorded road profile in examples/roads/ (standard library only; SYNTHETIC, not a
measurement): 1 km of an ISO 8608 class C road (G_d(n0) = 256e-6 m3, waviness 2, harmonics from
0.011 to 2.83 cycles/m with random phases, seed 8608) at 0.1 m spacing, with a 60 mm, 0.6 m long
half-sine speed bump at 500 m; as a track logger writes it (`distance_m,elevation_m`).

Run:  python3 scripts/sample_road_profile.py
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "examples", "roads", "class_c_with_bump.csv")


def main():
    rng = random.Random(8608)
    length, dx = 1000.0, 0.1
    n0, gd, w = 0.1, 256e-6, 2.0
    dn = 1.0 / length
    harmonics = []
    k = 11
    while k * dn <= 2.83:
        n = k * dn
        amp = math.sqrt(2.0 * gd * (n / n0) ** (-w) * dn)
        harmonics.append((n, amp, rng.uniform(0.0, 2.0 * math.pi)))
        k += 1
    with open(OUT, "w") as f:
        f.write("# SYNTHETIC road profile (not measured): ISO 8608 class C, 1 km, 0.1 m spacing, seed 8608,\n")
        f.write("# with a 60 mm x 0.6 m half-sine bump at 500 m. Made by scripts/sample_road_profile.py.\n")
        f.write("distance_m,elevation_m\n")
        for i in range(int(length / dx) + 1):
            s = i * dx
            z = sum(a * math.cos(2.0 * math.pi * n * s + p) for n, a, p in harmonics)
            if 500.0 <= s <= 500.6:
                z += 0.06 * math.sin(math.pi * (s - 500.0) / 0.6)
            f.write(f"{s:.1f},{z:.6f}\n")
    print("wrote", os.path.normpath(OUT))


if __name__ == "__main__":
    main()

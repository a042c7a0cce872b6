#!/usr/bin/env python3
"""Reference values from SciPy for hydrostrut's Savitzky-Golay velocity filter (pip install scipy).

Writes crates/hydrostrut/tests/data/savgol_scipy.csv: a noisy 1.5 Hz, 40 mm displacement at
1 kHz (fixed seed) and scipy.signal.savgol_filter(x, window, order, deriv=1, delta=dt,
mode="interp") for (window, order) = (21, 3) and (51, 2).

Run:  .venv/bin/python scripts/reference/savgol.py
"""
import os
import numpy as np
import scipy
from scipy.signal import savgol_filter

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "..", "crates", "hydrostrut", "tests", "data", "savgol_scipy.csv")

dt = 1e-3
t = np.arange(400) * dt
rng = np.random.default_rng(20261214)
x = -0.04 * np.sin(2 * np.pi * 1.5 * t) + rng.normal(0.0, 10e-6, t.size)
v21 = savgol_filter(x, 21, 3, deriv=1, delta=dt, mode="interp")
v51 = savgol_filter(x, 51, 2, deriv=1, delta=dt, mode="interp")
with open(OUT, "w") as f:
    f.write(f"# scipy {scipy.__version__} signal.savgol_filter(x, window, order, deriv=1, delta=0.001, mode='interp')\n")
    f.write("# made by scripts/reference/savgol.py\n")
    f.write("time_s,displacement_m,v_w21_p3_m_s,v_w51_p2_m_s\n")
    for row in zip(t, x, v21, v51):
        f.write(",".join(repr(float(c)) for c in row) + "\n")
print("wrote", OUT)

"""Simulate the full 4S4CVD strut on a 1.5 Hz sine and plot force against displacement.

    pip install matplotlib
    python3 crates/hydrostrut-py/examples/plot_run.py
"""

import numpy as np
import matplotlib.pyplot as plt

import hydrostrut

strut = hydrostrut.Strut(layout="full")
t = np.arange(0.0, 2.0, 1e-3)
w = 2 * np.pi * 1.5
x = -0.05 * np.sin(w * t)
run = strut.simulate(
    t, x,
    current_1_a=np.full_like(t, 0.6),   # valve 1 (normally open): damping current 0.6 A
    velocity_m_s=-0.05 * w * np.cos(w * t),
    current_2_a=np.full_like(t, 0.9),   # valve 2 (normally closed): damping current 0.6 A
)
plt.plot(run["displacement_m"], run["force_n"])
plt.xlabel("displacement (m)")
plt.ylabel("force (N)")
plt.title("4S4CVD, 1.5 Hz sine, 0.6 A")
plt.savefig("force_vs_displacement.png", dpi=120)
print("largest equilibrium error", run["equilibrium_error_pa"].max(), "Pa")

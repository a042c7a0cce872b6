"""Build the FMU and simulate it with FMPy on a sine input.

    cargo build --release -p hydrostrut-cli -p hydrostrut-fmu
    target/release/hydrostrut fmu --output strut.fmu
    pip install fmpy
    python3 crates/hydrostrut-fmu/examples/fmpy_run.py strut.fmu
"""

import sys

import numpy as np
from fmpy import simulate_fmu

fmu = sys.argv[1] if len(sys.argv) > 1 else "strut.fmu"
t = np.arange(0.0, 1.0, 1e-3)
w = 2 * np.pi * 1.5
signals = np.array(
    list(zip(t, -0.05 * np.sin(w * t), -0.05 * w * np.cos(w * t), np.full_like(t, 0.6), np.full_like(t, 0.9))),
    dtype=[("time", float), ("displacement_m", float), ("velocity_m_s", float), ("current_1_a", float), ("current_2_a", float)],
)
result = simulate_fmu(fmu, stop_time=1.0, step_size=1e-3, input=signals, output=["force_n", "p_gas_1_pa", "p_gas_2_pa"])
print(result[::100])

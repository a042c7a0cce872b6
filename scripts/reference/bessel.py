#!/usr/bin/env python3
"""Reference values of SciPy's modified Bessel function of the second kind K1 for hydrostrut's
isotropic two-track road coherence, gamma(n) = x K1(x) with x = 2 pi n B
(crates/hydrostrut-vehicle/src/road/coherence.rs). Writes
crates/hydrostrut-vehicle/tests/data/bessel_k1_scipy.csv.

Run:  .venv/bin/python scripts/reference/bessel.py   (scipy from requirements.txt)
"""
import os
import numpy as np
import scipy
from scipy.special import k1

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "crates", "hydrostrut-vehicle", "tests", "data")
os.makedirs(OUT, exist_ok=True)
xs = np.concatenate([np.geomspace(1e-6, 0.1, 12), np.linspace(0.15, 1.95, 19), [2.0], np.linspace(2.05, 10.0, 20), np.geomspace(12.0, 600.0, 10)])
with open(os.path.join(OUT, "bessel_k1_scipy.csv"), "w") as f:
    f.write(f"# scipy.special.k1, SciPy {scipy.__version__}, NumPy {np.__version__}; written by scripts/reference/bessel.py\n")
    f.write("x,k1,x_k1\n")
    for x in xs:
        v = k1(x)
        f.write(f"{float(x)!r},{float(v)!r},{float(x * v)!r}\n")
print("wrote", os.path.join(OUT, "bessel_k1_scipy.csv"))

#!/usr/bin/env python3
"""Generate hydrostrut's embedded default data: a valve pressure-drop map and a friction table.

The paper (Vosloo & Els) does not publish its measurements, so these data sets are SYNTHETIC.
They are shaped after the paper's description of the 4S4CVD test unit (32 mm piston, Hydraforce
pressure-compensated proportional flow-control valve, rolling-diaphragm accumulator):

Valve (Section 3.3, 5.3, Figures 7 and 22):
  * 0 A gives the lowest damping: a few hundred newtons at 0.5 m/s (orifice law K0 v^2).
  * Damping rises steeply with current: roughly 2-3 kN at 0.4 m/s with 0.9 A.
  * At 1.2 A almost no damping below 0.15 m/s and effective lock-up above 0.2 m/s: the
    pressure-compensated valve limits the flow, so the pressure drop grows exponentially once the
    piston flow exceeds the controlled flow (the paper's "exponential increase in damping").
  * Points at 0, 0.3, 0.6, 0.9 and 1.2 A, in both directions, at the constant velocities of
    triangular characterisation tests; points whose pressure drop exceeds what the bench could
    measure are left out, as they would be on a real bench: compression is limited by the 25 kN
    actuator (31 MPa over the 32 mm piston, less a margin), rebound by cavitation (the strut
    pressure cannot fall below zero, so the rebound pressure drop stays under the gas pressure).

  Pressure drop, with v the strut velocity (negative in compression) and s = -sign(v):
      dp(v, I) = s * f_dir * [K0 v^2 + P_c(I) (exp(|v| / w(I)) - 1)],   P_c(0 A) = 0
  with P_c(I) rising with the current (12, 12.5, 13, 14 kPa at 0.3, 0.6, 0.9, 1.2 A) and the
  width w(I) of the exponential rise set so that the force A*dp meets a target per current:
  1 kN at 0.6 m/s (0.3 A), 3 kN at 0.6 m/s (0.6 A), 2.5 kN at 0.4 m/s (0.9 A), 3 kN at 0.2 m/s
  (1.2 A); f_dir is 1 in compression, REBOUND_FACTOR in rebound.
  Damping rises strictly with the current at every velocity: P_c rises and w falls with the
  current, so P_c(I) (exp(|v| / w(I)) - 1) rises with I at every |v| > 0 (both factors do); the
  script checks it on the data and on a dense velocity grid.
  so dp = p_strut - p_accumulator is positive in compression (oil flows into the accumulator).

Friction (Section 3.4, Figure 12): force against velocity, rising steeply through zero velocity
and constant at higher speeds, of the order of 100-200 N:
      F_f(v) = F_c tanh(v / v_s) + c_visc v     (positive in extension)

Run:  python3 scripts/generate_default_data.py   (writes crates/hydrostrut/data/*.csv)
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "crates", "hydrostrut", "data")

PISTON_AREA_M2 = math.pi * 0.032**2 / 4.0
K0 = 1.6e6  # Pa/(m/s)^2, orifice law of the open valve: 0.4 MPa (320 N) at 0.5 m/s
# Flow-control term per current: P_c (Pa), rising with the current, and the target force (N) at
# a velocity (m/s) that sets the width w (m/s) of the exponential rise. Smaller w = steeper rise,
# earlier lock-up.
FLOW_CONTROL_TARGETS = {
    0.3: (12.0e3, 1000.0, 0.6),
    0.6: (12.5e3, 3000.0, 0.6),
    0.9: (13.0e3, 2500.0, 0.4),
    1.2: (14.0e3, 3000.0, 0.2),
}
REBOUND_FACTOR = 0.8  # rebound pressure drops are 80 % of compression ones
VELOCITIES = [0.05 * k for k in range(1, 13)]  # 0.05 .. 0.6 m/s
MAX_COMPRESSION_DP = 25e6  # Pa: 25 kN actuator, margin for the gas force
MAX_REBOUND_DP = 5e6  # Pa: below the gas pressure of the 7 MPa test unit (no cavitation)

F_COULOMB = 150.0  # N
V_STRIBECK = 0.0005  # m/s: friction is nearly fully developed at 1 mm/s, as in a slow spring test
C_VISC = 10.0  # N s/m: a slight viscous rise, nearly constant at higher speeds
FRICTION_VELOCITIES = [0.0, 0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01, 0.05, 0.1, 0.2, 0.4, 0.6, 1.0]


def flow_control_coefficients():
    """P_c (Pa) and w (m/s) per current, from the force targets; checks that P_c rises and w
    falls with the current (damping rising with the current at every velocity)."""
    out = {0.0: (0.0, 1.0)}
    for current, (p_c, force, v) in FLOW_CONTROL_TARGETS.items():
        out[current] = (p_c, v / math.log1p((force / PISTON_AREA_M2 - K0 * v * v) / p_c))
    currents = sorted(out)
    for a, b in zip(currents[1:], currents[2:]):
        assert out[b][0] > out[a][0] and out[b][1] < out[a][1], (a, b, out[a], out[b])
    return out


FLOW_CONTROL = flow_control_coefficients()


def pressure_drop(v, current):
    p_c, w = FLOW_CONTROL[current]
    mag = K0 * v * v + p_c * math.expm1(abs(v) / w)
    if v < 0:
        return mag
    return -REBOUND_FACTOR * mag


def friction(v):
    return F_COULOMB * math.tanh(v / V_STRIBECK) + C_VISC * v


def main():
    os.makedirs(OUT, exist_ok=True)
    rows = []
    for current in sorted(FLOW_CONTROL):
        rows.append((0.0, current, 0.0))
        for speed in VELOCITIES:
            for v in (-speed, speed):
                dp = pressure_drop(v, current)
                limit = MAX_COMPRESSION_DP if v < 0 else MAX_REBOUND_DP
                if abs(dp) <= limit:
                    rows.append((v, current, dp))
    rows.sort(key=lambda r: (r[1], r[0]))
    # damping rises strictly with the current at every velocity of a dense grid
    currents = sorted(FLOW_CONTROL)
    for k in range(1, 1201):
        v = -0.6 + 0.001 * k
        if abs(v) < 1e-12:
            continue
        mags = [abs(pressure_drop(v, c)) for c in currents]
        assert all(b > a for a, b in zip(mags, mags[1:])), (v, mags)
    with open(os.path.join(OUT, "valve_map_synthetic.csv"), "w") as f:
        f.write("# SYNTHETIC valve pressure-drop map for the 4S4CVD test unit (not measured data).\n")
        f.write("# Generated by scripts/generate_default_data.py; shaped after Vosloo & Els, Sections 3.3 and 5.3.\n")
        f.write("# pressure_drop_pa = p_strut - p_accumulator: positive in compression (velocity < 0).\n")
        f.write("velocity_m_s,current_a,pressure_drop_pa\n")
        for v, i, dp in rows:
            f.write(f"{v:.3f},{i:.1f},{dp:.1f}\n")
    with open(os.path.join(OUT, "friction_synthetic.csv"), "w") as f:
        f.write("# SYNTHETIC friction table for the 4S4CVD test unit (not measured data).\n")
        f.write("# Generated by scripts/generate_default_data.py; shaped after Vosloo & Els, Section 3.4, Figure 12.\n")
        f.write("# friction_n is positive in extension (velocity > 0), negative in compression.\n")
        f.write("velocity_m_s,friction_n\n")
        vs = sorted({-v for v in FRICTION_VELOCITIES} | set(FRICTION_VELOCITIES))
        for v in vs:
            f.write(f"{v + 0.0:.4f},{friction(v) + 0.0:.2f}\n")
    print(f"wrote {len(rows)} valve points, {len(vs)} friction points to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()

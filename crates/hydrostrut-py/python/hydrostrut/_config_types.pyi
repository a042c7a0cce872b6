"""Types of the configuration dict, generated from hydrostrut's parameter table.

Regenerate: HYDROSTRUT_BLESS=1 cargo test -p hydrostrut --test structure
"""

from typing import Literal, TypedDict, Union

class StrutSection(TypedDict):
    """[strut]"""

    piston_diameter_m: float
    """piston diameter; its area serves both rod force and displaced volume [m]; default: paper, Section 1: 32 mm"""
    atmospheric_pressure_pa: float
    """pressure outside the rod and at oil filling; 0 gives the paper's Eq. (1) literally [Pa]; default: standard atmosphere"""

class OilSection(TypedDict):
    """[oil]"""

    volume_m3: float
    """oil volume the unit was filled with (V_oil of Eq. 8), lumped with the accumulators [m3]; default: paper, Section 2: 190 ml"""
    bulk_modulus_pa: float
    """effective bulk modulus of the oil (beta of Eq. 8); air in the oil lowers it [Pa]; default: assumed: 1.5 GPa, mineral oil ISO VG 46 (Shell Tellus S2 V46) 1.4-1.8 GPa"""
    strut_side_volume_m3: float
    """oil between piston and valves: the only spring when every valve blocks [m3]; default: assumed: 0.12 l"""
    cavitation_pressure_pa: float
    """absolute pressure at which the oil column separates and a cavity opens (p_c): the strut pressure never falls below it [Pa]; default: assumed: 2 kPa absolute, an effective gas-release pressure of mineral oil (its vapour pressure proper is below 100 Pa at 40 C)"""

class Accumulator1Section(TypedDict):
    """[accumulator_1]"""

    charge_pressure_pa: float
    """nitrogen charge pressure, absolute [Pa]; default: paper: 7 MPa (test layout, Section 2); 3.65 MPa in both accumulators of the full layout (Section 5.3)"""
    charge_volume_m3: float
    """gas volume at charge (V_0 of Eq. 7) [m3]; default: assumed 0.16 l for the test unit (not given); full layout: 0.11 l (accumulator 1) and 0.16 l (accumulator 2), paper Section 5.3"""
    thermal_time_constant_s: float
    """thermal time constant of Eq. (3): inf adiabatic, 0 isothermal [s]; default: assumed: 3 s, within the 1-10 s that Pourmovahed & Otis report for accumulators"""
    ambient_temperature_k: float
    """ambient (wall) temperature T_s, also the charge temperature; 200-450 K: nitrogen well above its critical 126 K, where the BWR constants hold (c_v within 3 %) [K]; default: assumed: 293.15 K"""
    gas_mass_model: Literal["real_gas", "ideal_gas"]
    """gas mass from the charge state: 'real_gas' (BWR) or 'ideal_gas' (the paper's Eq. 6) [-]; default: real gas, consistent with the BWR spring"""

class Valve1Section(TypedDict):
    """[valve_1]"""

    map_file: str
    """valve map CSV (velocity_m_s,current_a,pressure_drop_pa; current as damping current), or 'embedded' (synthetic) [-]; default: scripts/generate_default_data.py"""
    map_method: Literal["pchip", "thin_plate"]
    """'pchip': tensor PCHIP, keeps the drop falling with velocity and rising with current between the data; 'thin_plate': the paper's thin-plate spline [-]; default: pchip: shape-preserving (Fritsch-Carlson); the paper, Section 3.3: thin-plate spline"""
    map_transform: Literal["none", "asinh"]
    """interpolate 'asinh'(dp / scale) or 'none' (the drop itself, as the paper does) [-]; default: asinh: follows the exponential lock-up rise"""
    map_transform_scale_pa: float
    """scale of the asinh transform: linear below, logarithmic above [Pa]; default: 0.1 MPa"""
    normally: Literal["open", "closed"]
    """'open': no current gives the lowest damping; 'closed': no current blocks (damping current = max_current_a - current) [-]; default: open for valve 1 (the paper's V1, the tested valve); closed for valve 2 (the paper's V2: the fail-safe)"""
    closing_time_constant_s: float
    """first-order time constant when the damping current rises [s]; default: paper, Section 3.3: 40 ms"""
    opening_time_constant_s: float
    """first-order time constant when the damping current falls [s]; default: paper, Section 3.3: 40 ms (measured 8-12 ms)"""
    max_current_a: float
    """largest current; commands outside 0..max are errors; the damping current that blocks [A]; default: paper, Section 1: 1.5 A"""
    blocking_threshold_a: float
    """effective damping current from which the valve passes no flow [A]; default: 1.35 A, between the highest characterised 1.2 A and 1.5 A"""
    blow_off_pressure_pa: float
    """cracking pressure of a blow-off (relief) valve in parallel with this one, which caps the drop; 0: none [Pa]; default: none, as in the paper; later Pretoria work adds one against lock-up shocks"""
    blow_off_gain_m3_s_pa: float
    """flow of the blow-off valve per pascal above its cracking pressure [m3/(s Pa)]; default: assumption: 1e-9, the 0.4 l/s of a 0.5 m/s stroke of the 32 mm piston at 0.4 MPa over cracking"""

class Accumulator2Section(TypedDict):
    """[accumulator_2]"""

    charge_pressure_pa: float
    """nitrogen charge pressure, absolute [Pa]; default: paper: 7 MPa (test layout, Section 2); 3.65 MPa in both accumulators of the full layout (Section 5.3)"""
    charge_volume_m3: float
    """gas volume at charge (V_0 of Eq. 7) [m3]; default: assumed 0.16 l for the test unit (not given); full layout: 0.11 l (accumulator 1) and 0.16 l (accumulator 2), paper Section 5.3"""
    thermal_time_constant_s: float
    """thermal time constant of Eq. (3): inf adiabatic, 0 isothermal [s]; default: assumed: 3 s, within the 1-10 s that Pourmovahed & Otis report for accumulators"""
    ambient_temperature_k: float
    """ambient (wall) temperature T_s, also the charge temperature; 200-450 K: nitrogen well above its critical 126 K, where the BWR constants hold (c_v within 3 %) [K]; default: assumed: 293.15 K"""
    gas_mass_model: Literal["real_gas", "ideal_gas"]
    """gas mass from the charge state: 'real_gas' (BWR) or 'ideal_gas' (the paper's Eq. 6) [-]; default: real gas, consistent with the BWR spring"""

class Valve2Section(TypedDict):
    """[valve_2]"""

    map_file: str
    """valve map CSV (velocity_m_s,current_a,pressure_drop_pa; current as damping current), or 'embedded' (synthetic) [-]; default: scripts/generate_default_data.py"""
    map_method: Literal["pchip", "thin_plate"]
    """'pchip': tensor PCHIP, keeps the drop falling with velocity and rising with current between the data; 'thin_plate': the paper's thin-plate spline [-]; default: pchip: shape-preserving (Fritsch-Carlson); the paper, Section 3.3: thin-plate spline"""
    map_transform: Literal["none", "asinh"]
    """interpolate 'asinh'(dp / scale) or 'none' (the drop itself, as the paper does) [-]; default: asinh: follows the exponential lock-up rise"""
    map_transform_scale_pa: float
    """scale of the asinh transform: linear below, logarithmic above [Pa]; default: 0.1 MPa"""
    normally: Literal["open", "closed"]
    """'open': no current gives the lowest damping; 'closed': no current blocks (damping current = max_current_a - current) [-]; default: open for valve 1 (the paper's V1, the tested valve); closed for valve 2 (the paper's V2: the fail-safe)"""
    closing_time_constant_s: float
    """first-order time constant when the damping current rises [s]; default: paper, Section 3.3: 40 ms"""
    opening_time_constant_s: float
    """first-order time constant when the damping current falls [s]; default: paper, Section 3.3: 40 ms (measured 8-12 ms)"""
    max_current_a: float
    """largest current; commands outside 0..max are errors; the damping current that blocks [A]; default: paper, Section 1: 1.5 A"""
    blocking_threshold_a: float
    """effective damping current from which the valve passes no flow [A]; default: 1.35 A, between the highest characterised 1.2 A and 1.5 A"""
    blow_off_pressure_pa: float
    """cracking pressure of a blow-off (relief) valve in parallel with this one, which caps the drop; 0: none [Pa]; default: none, as in the paper; later Pretoria work adds one against lock-up shocks"""
    blow_off_gain_m3_s_pa: float
    """flow of the blow-off valve per pascal above its cracking pressure [m3/(s Pa)]; default: assumption: 1e-9, the 0.4 l/s of a 0.5 m/s stroke of the 32 mm piston at 0.4 MPa over cracking"""

class Accumulator3Section(TypedDict):
    """[accumulator_3]"""

    charge_pressure_pa: float
    """nitrogen charge pressure, absolute [Pa]; default: paper: 7 MPa (test layout, Section 2); 3.65 MPa in both accumulators of the full layout (Section 5.3)"""
    charge_volume_m3: float
    """gas volume at charge (V_0 of Eq. 7) [m3]; default: assumed 0.16 l for the test unit (not given); full layout: 0.11 l (accumulator 1) and 0.16 l (accumulator 2), paper Section 5.3"""
    thermal_time_constant_s: float
    """thermal time constant of Eq. (3): inf adiabatic, 0 isothermal [s]; default: assumed: 3 s, within the 1-10 s that Pourmovahed & Otis report for accumulators"""
    ambient_temperature_k: float
    """ambient (wall) temperature T_s, also the charge temperature; 200-450 K: nitrogen well above its critical 126 K, where the BWR constants hold (c_v within 3 %) [K]; default: assumed: 293.15 K"""
    gas_mass_model: Literal["real_gas", "ideal_gas"]
    """gas mass from the charge state: 'real_gas' (BWR) or 'ideal_gas' (the paper's Eq. 6) [-]; default: real gas, consistent with the BWR spring"""

class Accumulator4Section(TypedDict):
    """[accumulator_4]"""

    charge_pressure_pa: float
    """nitrogen charge pressure, absolute [Pa]; default: paper: 7 MPa (test layout, Section 2); 3.65 MPa in both accumulators of the full layout (Section 5.3)"""
    charge_volume_m3: float
    """gas volume at charge (V_0 of Eq. 7) [m3]; default: assumed 0.16 l for the test unit (not given); full layout: 0.11 l (accumulator 1) and 0.16 l (accumulator 2), paper Section 5.3"""
    thermal_time_constant_s: float
    """thermal time constant of Eq. (3): inf adiabatic, 0 isothermal [s]; default: assumed: 3 s, within the 1-10 s that Pourmovahed & Otis report for accumulators"""
    ambient_temperature_k: float
    """ambient (wall) temperature T_s, also the charge temperature; 200-450 K: nitrogen well above its critical 126 K, where the BWR constants hold (c_v within 3 %) [K]; default: assumed: 293.15 K"""
    gas_mass_model: Literal["real_gas", "ideal_gas"]
    """gas mass from the charge state: 'real_gas' (BWR) or 'ideal_gas' (the paper's Eq. 6) [-]; default: real gas, consistent with the BWR spring"""

class FlowSplitSection(TypedDict):
    """[flow_split]"""

    method: Literal["brent", "paper"]
    """'brent': root of the signed equilibrium residual; 'paper': fminbnd on |residual| over the flow fraction, then inter-accumulator flow (Eq. 14) [-]; default: brent"""
    tolerance_pa: float
    """equilibrium residual at which the solver stops (below 1 kPa: a looser split is no equilibrium) [Pa]; default: 0.01 Pa"""
    paper_threshold_pa: float
    """paper method: residual above which the inter-accumulator stage runs [Pa]; default: paper, Section 5.2: 10 Pa"""
    paper_max_evaluations: int
    """paper method: evaluations of each minimisation at most [-]; default: paper, Section 5.1: 500"""

class FrictionSection(TypedDict):
    """[friction]"""

    table_file: str
    """friction CSV (velocity_m_s,friction_n), or 'embedded' (synthetic) [-]; default: scripts/generate_default_data.py"""

class CircuitSection(TypedDict):
    """[circuit]"""

    pack_knee_force_n: float
    """4s4: damper packs' force at the knee velocity (linear below, half as steep above); the packs act with the bypasses closed [N]; default: assumed: the 4S4CVD's 1.2 A rebound damping force on its stiff spring at 0.2 m/s (the seed, Figure 22: the 4S4's handling damping is comparable, more linear, far higher below 0.15 m/s)"""
    pack_knee_velocity_m_s: float
    """4s4: strut velocity at the damper packs' knee [m/s]; default: assumed"""
    bypass_area_m2: float
    """4s4: flow area of each bypass solenoid valve fully open (an orifice in series with the valve's port, 4 times the area) [m2]; default: assumed: large, so that the laminar part rules the bypass (see bypass_laminar_pa_s_m3)"""
    bypass_laminar_pa_s_m3: float
    """4s4: laminar resistance of the bypass path [Pa s/m3]; default: assumed: the stiff spring's low damping twice the 4S4CVD test unit's 0 A damping (the seed: its lower limit up to 50 % below the 4S4's) and, being linear, the soft spring's half of it: four times the 4S4CVD's soft 0 A damping (the seed: around four times less)"""
    bypass_drop_scale: float
    """4s4: factor on the bypass path's drop at every flow (orifice area / sqrt(factor), laminar part x factor) [-]; default: 1: the assumed bypass"""
    switching_time_s: float
    """4s4: time a solenoid valve takes from open to closed (the opening moves linearly) [s]; default: assumed: a fast spool solenoid"""
    pull_in_a: float
    """4s4: command at and above which a solenoid valve is energised (commands run to twice this) [A]; default: assumed: half the 4S4CVD's blocking current, so its handling currents select the 4S4's handling state"""
    floating_piston_friction_n: float
    """4s4: seal friction of each accumulator's floating piston (a 50 mm piston), as a pressure drop [N]; default: assumed"""
    friction_scale: float
    """the cylinder's friction as a multiple of the measured 4S4CVD curve ([friction] table) [-]; default: assumed: 4s4 50/32 (seal circumference), passive 0.5"""
    coil_rate_n_m: float
    """passive: coil spring rate at the strut [N/m]; default: assumed: about the 4S4CVD's soft gas spring rate at the Defender corner's static load (n F^2 / (P_0 V_0) = 1.3 x 5.6 kN^2 / 986 J)"""
    coil_preload_n: float
    """passive: coil preload at zero strut displacement (levelling by charge pressure sets it to carry the load) [N]; default: assumed"""
    damper_force_n: float
    """passive: stock damper's force at the knee velocity (linear below, a third as steep above) [N]; default: assumed: twice the 4S4's ride damping, 0.1-0.5 m/s (Els 2006 as cited: the 4S4's damping 50 % less than the baseline for a comfort gain)"""
    damper_knee_m_s: float
    """passive: strut velocity at the stock damper's knee [m/s]; default: assumed"""

class HydraulicsSection(TypedDict):
    """[hydraulics]"""

    oil_density_kg_m3: float
    """oil density in the orifice laws [kg/m3]; default: Shell Tellus S2 V46 data sheet, 15 C"""
    friction_scale: float
    """the cylinder's friction as a multiple of the [friction] table [-]; default: 1: the table as measured"""
    coil_rate_n_m: float
    """rate of a coil spring beside the cylinder (0 and a zero preload: no coil) [N/m]; default: none"""
    coil_preload_n: float
    """coil preload at zero strut displacement, positive compressed (levelling scales it) [N]; default: none"""

class OrificeElement(TypedDict):
    """kind = 'orifice': a fixed orifice: dp = rho Q|Q| / (2 C_d^2 a^2) + R_l Q"""

    kind: Literal["orifice"]
    area_m2: float
    """flow area [m2]"""
    discharge_coefficient: float
    """discharge coefficient [-]"""
    laminar_pa_s_m3: float
    """laminar resistance (0: none) [Pa s/m3]"""

class PackElement(TypedDict):
    """kind = 'pack': a damper pack's characteristic, piecewise linear through (0, 0)"""

    kind: Literal["pack"]
    flow_m3_s: list[float]
    """flows, rising from negative through 0 (positive: into the accumulator) [m3/s]"""
    drop_pa: list[float]
    """pressure drops at those flows, rising, 0 at zero flow [Pa]"""

class DamperElement(TypedDict):
    """kind = 'damper': a damper pack from its force-velocity curve at the piston area (compression negative): Q = -A v, dp = -F / A"""

    kind: Literal["damper"]
    velocity_m_s: list[float]
    """strut velocities, rising from negative through 0 [m/s]"""
    force_n: list[float]
    """damping forces at those velocities (negative in compression) [N]"""

class ShimPackElement(TypedDict):
    """kind = 'shim_pack': a bleed orifice (C_d 0.7) in parallel with a shim stack that lifts at the cracking drop both ways"""

    kind: Literal["shim_pack"]
    bleed_m2: float
    """bleed orifice area [m2]"""
    crack_pa: float
    """drop at which the shims lift [Pa]"""
    resistance_pa_s_m3: float
    """resistance of the lifted shims [Pa s/m3]"""

class ReliefElement(TypedDict):
    """kind = 'relief': a relief valve, closed below its cracking drop (only in parallel): Q = sign(dp) max(|dp| - p_crack, 0) / R"""

    kind: Literal["relief"]
    crack_in_pa: float
    """cracking drop towards the accumulator (inf: never opens that way) [Pa]"""
    crack_out_pa: float
    """cracking drop out of the accumulator (inf: never opens that way) [Pa]"""
    resistance_pa_s_m3: float
    """resistance once open [Pa s/m3]"""

class SealElement(TypedDict):
    """kind = 'seal': a floating piston's seal friction as a drop: dp = p_s tanh(Q / Q_s) (not in parallel)"""

    kind: Literal["seal"]
    breakaway_pa: float
    """seal friction over the floating piston's area [Pa]"""
    smoothing_m3_s: float
    """flow over which the friction builds up [m3/s]"""

class ShutOffElement(TypedDict):
    """kind = 'shut_off': an ideal shut-off valve, closed while its command is at or above pull-in (not in parallel)"""

    kind: Literal["shut_off"]
    control: int
    """the command it follows (1: current_1_a, 2: current_2_a) [-]"""
    pull_in_a: float
    """command at and above which it is closed [A]"""

class SolenoidElement(TypedDict):
    """kind = 'solenoid': a two-state solenoid valve: an orifice of area y a, its opening y moving at 1 / t_s"""

    kind: Literal["solenoid"]
    control: int
    """the command it follows (1: current_1_a, 2: current_2_a) [-]"""
    pull_in_a: float
    """command at and above which it is energised [A]"""
    switching_time_s: float
    """time from fully open to fully closed (0: instant) [s]"""
    normally: Literal["open", "closed"]
    """'open' or 'closed' when not energised [-]"""
    area_m2: float
    """flow area fully open [m2]"""
    discharge_coefficient: float
    """discharge coefficient fully open [-]"""

class ProportionalElement(TypedDict):
    """kind = 'proportional': the proportional valve: map, response and blow-off of the [valve_N] section of its command N"""

    kind: Literal["proportional"]
    control: int
    """the command it follows and its [valve_N] section (1 or 2) [-]"""

class SeriesElement(TypedDict):
    """kind = 'series': elements one after the other: dp = sum dp_k(Q)"""

    kind: Literal["series"]
    elements: list["Element"]
    """the group's elements, 1 to 16, each an inline table with its kind [-]"""

class ParallelElement(TypedDict):
    """kind = 'parallel': elements side by side: Q = sum Q_k(dp)"""

    kind: Literal["parallel"]
    elements: list["Element"]
    """the group's elements, 1 to 16, each an inline table with its kind [-]"""

Element = Union[OrificeElement, PackElement, DamperElement, ShimPackElement, ReliefElement, SealElement, ShutOffElement, SolenoidElement, ProportionalElement, SeriesElement, ParallelElement]

class Branch(TypedDict):
    """[[branch]]: a described circuit's branch, ending in [accumulator_i]"""

    name: str
    path: list[Element]

class StrutConfigDict(TypedDict, total=False):
    """A strut configuration, as default_config() returns it."""

    layout: Literal["single", "full", "4s4", "passive", "circuit"]
    """'single' (one accumulator and valve: the paper's test layout), 'full' (two: the 4S4CVD), '4s4' (its predecessor: damper packs, bypass and shut-off solenoids, floating pistons), 'passive' (coil spring and stock damper) or 'circuit' (the [[branch]] tables' own topology) [-]; default: paper, Fig. 2 and Fig. 1; the 4s4 and passive data are assumptions (see [circuit])"""
    strut: StrutSection
    oil: OilSection
    accumulator_1: Accumulator1Section
    valve_1: Valve1Section
    accumulator_2: Accumulator2Section
    valve_2: Valve2Section
    accumulator_3: Accumulator3Section
    accumulator_4: Accumulator4Section
    flow_split: FlowSplitSection
    friction: FrictionSection
    circuit: CircuitSection
    hydraulics: HydraulicsSection
    branch: list[Branch]

"""Type stubs of hydrostrut.vehicle."""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = Union[npt.ArrayLike, Sequence[float]]
Config = Union[None, Dict[str, Any], str, os.PathLike]

def default_vehicle() -> Dict[str, Dict[str, Any]]:
    """The default vehicle (corner, tyre, stroke, controller, run) as a dict."""

def history_table() -> List[Tuple[str, str, str]]:
    """Name, unit and meaning of each column of a run's history."""

def run(
    vehicle: Config = None,
    strut: Config = None,
    *,
    road: str = "iso:C",
    events: Sequence[str] = (),
    speed_kmh: float = 72.0,
    duration_s: float = 20.0,
    controller: Optional[str] = None,
    profile: Optional[Tuple[ArrayLike, ArrayLike]] = None,
    handling: Optional[Tuple[ArrayLike, ArrayLike]] = None,
) -> Tuple[Dict[str, npt.NDArray[np.float64]], Dict[str, Any]]:
    """Drives the levelled corner over a road: (history arrays, {"metrics", "energy",
    "energy_relative_gap", "static"})."""

def transmissibility(
    vehicle: Config = None,
    strut: Config = None,
    *,
    frequencies_hz: ArrayLike,
    amplitude_m: float = 0.005,
    controller: Optional[str] = None,
) -> Dict[str, npt.NDArray[np.float64]]:
    """Body and wheel gain and phase against frequency by a sine sweep."""

def default_full_vehicle() -> Dict[str, Dict[str, Any]]:
    """The default full vehicle (body, front_axle, rear_axle, tyre, stroke, controller, run)
    as a dict."""

def full_modes(
    vehicle: Config = None,
    strut: Config = None,
    *,
    reference_velocity: float = 0.1,
) -> Dict[str, Any]:
    """The levelled full vehicle's linearised modes: {"modes": [{"name", "frequency_hz",
    "damping_ratio", "energy_share"}], "linearised_struts": [(rate_n_m, damping_n_s_m)] * 4,
    "static": [corner level report] * 4}."""

def full_run(
    vehicle: Config = None,
    strut: Config = None,
    *,
    road: str = "iso:C",
    events: Sequence[str] = (),
    speed_kmh: float = 50.0,
    duration_s: float = 20.0,
    controller: Optional[str] = None,
    manoeuvre: str = "none",
    steer_deg: Optional[float] = None,
    steer_rate_deg_s: Optional[float] = None,
    steer: Optional[Tuple[npt.ArrayLike, npt.ArrayLike]] = None,
    tir: Optional[str] = None,
    driven: bool = False,
    speed: Optional[Tuple[npt.ArrayLike, npt.ArrayLike]] = None,
    radius_m: Optional[float] = None,
    speed_ramp_m_s2: Optional[float] = None,
) -> Tuple[Dict[str, npt.NDArray[np.float64]], Dict[str, Any]]:
    """Drives the levelled full vehicle over two tracks through a manoeuvre ("none", "dlc" the
    ISO 3888-1 double lane change, "step-steer" ISO 7401, "circle" ISO 4138 at constant speed,
    "circle-radius" ISO 4138 on a circle of `radius_m` (40) with the driven speed raised at
    `speed_ramp_m_s2` (0.05) from 3 s, "steer-file" with `steer=(time_s, steering_wheel_rad)`); `tir` a TNO .tir file for the
    tyres' Magic Formula; `driven=True` moves the vehicle by its tyres' longitudinal forces
    with the driver holding `speed_kmh`, `speed=(time_s, speed_m_s)` a target speed against
    time (the run starts at its first speed): (history arrays, {"metrics" (corners, driver, passenger, roll_rad,
    ..., handling, manoeuvre, energy), "energy_relative_gap", "static"})."""

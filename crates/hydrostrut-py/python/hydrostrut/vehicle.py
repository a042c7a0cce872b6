"""hydrostrut.vehicle: the strut in a quarter car (a Land Rover Defender 110 corner by default)
on ISO 8608 roads, events and recorded profiles, under semi-active control, with ISO 2631-1
ride comfort and road holding; and in the whole vehicle (`full_run`, `full_modes`: the body on
two beam axles, a strut at each corner, two coherent tracks).

    >>> import hydrostrut.vehicle as hv
    >>> history, m = hv.run(road="flat", events=["bump:5,0.04,0.5"], speed_kmh=36, duration_s=2)
    >>> m["metrics"]["weighted_rms_m_s2"] > 0.05
    True
    >>> len(history["time_s"]) == 2001
    True
"""

from ._hydrostrut import default_full_vehicle, default_vehicle, history_table
from ._hydrostrut import full_vehicle_modes as full_modes
from ._hydrostrut import full_vehicle_run as full_run
from ._hydrostrut import vehicle_run as run
from ._hydrostrut import vehicle_transmissibility as transmissibility

__all__ = [
    "default_full_vehicle",
    "default_vehicle",
    "full_modes",
    "full_run",
    "history_table",
    "run",
    "transmissibility",
]

"""hydrostrut: a fast simulation of the 4S4CVD hydropneumatic semi-active suspension strut.

SI units everywhere; compression (negative displacement and velocity) and the force resisting it
are negative. See the repository README for the model and the sign convention.

    >>> import hydrostrut
    >>> strut = hydrostrut.Strut(layout="full")
    >>> out = strut.start()
    >>> out["force_n"] < 0
    True
"""

from ._hydrostrut import (
    HydrostrutError,
    Strut,
    default_config,
    gas,
    output_table,
    parameter_table,
)
from .study import sweep

__all__ = [
    "HydrostrutError",
    "Strut",
    "default_config",
    "gas",
    "output_table",
    "parameter_table",
    "sweep",
]

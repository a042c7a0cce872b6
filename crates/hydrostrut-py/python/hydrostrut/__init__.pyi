"""Type stubs of hydrostrut's Python bindings."""

import os
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._config_types import StrutConfigDict

class HydrostrutError(Exception):
    """A bad configuration, a bad input, or a state the model does not cover."""

def default_config(layout_name: str = "single") -> StrutConfigDict:
    """The default configuration of a layout ("single" or "full") as a dict."""

def parameter_table() -> List[Dict[str, Any]]:
    """Every configuration parameter: section, key, unit, kind, default, min, max, meaning,
    source (the table the configuration, the FMU and these stubs are made from)."""

def gas(
    temperature_k: float,
    density_kg_m3: Optional[float] = None,
    specific_volume_m3_kg: Optional[float] = None,
) -> Dict[str, float]:
    """Nitrogen (BWR): pressure_pa, cv_j_kg_k, cv0_j_kg_k, dp_dt_pa_k, dp_dv_pa_kg_m3."""

def output_table(accumulators: int) -> List[Tuple[str, str, str]]:
    """Name, unit and meaning of each output column."""

class Strut:
    """A strut built from a configuration dict, a TOML file, or a layout's default."""

    def __init__(
        self,
        config: Union[None, StrutConfigDict, Dict[str, Any], str, os.PathLike] = None,
        *,
        layout: str = "single",
        base_dir: Union[None, str, os.PathLike] = None,
    ) -> None: ...
    @property
    def accumulators(self) -> int: ...
    @property
    def area_m2(self) -> float: ...
    @property
    def columns(self) -> List[str]: ...
    def start(
        self,
        displacement_m: float = 0.0,
        velocity_m_s: float = 0.0,
        current_1_a: float = 0.0,
        current_2_a: float = 0.0,
        time_s: float = 0.0,
    ) -> Dict[str, float]:
        """Start in equilibrium at the inputs; the outputs there."""
    def step(
        self,
        dt: float,
        displacement_m: float,
        velocity_m_s: float,
        current_1_a: float = 0.0,
        current_2_a: float = 0.0,
    ) -> Dict[str, float]:
        """Advance by dt with the currents held; the outputs at the end of the step."""
    def simulate(
        self,
        time_s: npt.ArrayLike,
        displacement_m: npt.ArrayLike,
        current_1_a: Union[float, npt.ArrayLike],
        velocity_m_s: Optional[npt.ArrayLike] = None,
        current_2_a: Union[None, float, npt.ArrayLike] = None,
    ) -> Dict[str, "np.ndarray"]:
        """A whole run (GIL released): one float64 array per output column.

        Arrays may be NumPy arrays of any real numeric dtype and strides, lists or tuples; the
        currents may also be numbers or length-1 arrays, held over the whole run. Lengths must
        match, values be finite, time_s increase strictly, currents lie in their valve's range;
        complex values, booleans and masked values are refused. Anything else raises
        HydrostrutError naming the argument (and the index of the first bad value).

        current_2_a is the physical command of valve 2 (full layout). Left out it is 0 A, and
        valve 2 is normally closed: 0 A blocks it, so the strut runs on accumulator 1 alone
        (the fail-safe stiff spring)."""

def sweep(
    spec: Union[str, os.PathLike],
    executor: Any = None,
    batch: Optional[int] = None,
    out: Union[None, str, os.PathLike] = None,
    indices: Optional[List[int]] = None,
    progress: Any = None,
) -> Any:
    """Runs a sweep spec's runs on an executor (default: a local process pool; a Dask client's
    `get_executor()` for a cluster) and returns a pandas DataFrame in run order."""

"""Type stubs of hydrostrut.study."""

import os
from typing import Any, List, Optional, Sequence, Union

class SweepPlan:
    runs: int
    steps_per_run: int
    id: str
    columns: List[str]
    def __init__(self, spec_path: Union[str, os.PathLike]) -> None: ...
    def run_batch(self, indices: Sequence[int]) -> List[List[Any]]: ...

def run_batch(spec: str, indices: Sequence[int]) -> List[List[Any]]: ...
def sweep(
    spec: Union[str, os.PathLike],
    executor: Any = None,
    batch: Optional[int] = None,
    out: Union[None, str, os.PathLike] = None,
    indices: Optional[Sequence[int]] = None,
    progress: Any = None,
) -> Any: ...

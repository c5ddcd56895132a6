# Type hints of the compiled module (python/src/module.cpp); use the `certimesh` package.
from typing import Any, Callable, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

class Error(ValueError): ...

class StuffOptions:
    shape: str
    surface: str
    image: str
    iso: Optional[float]
    label: Optional[int]
    invert: bool
    spacing: Optional[float]
    cells_across: Optional[float]
    alpha_row: int
    alpha_long: Optional[float]
    alpha_short: Optional[float]
    ordered_warping: bool
    cut: str
    tolerance: float
    search: str
    quadruple_zero: str
    qz_bounds: List[float]
    graded: bool
    extra_octants: str
    max_level: int
    grading_rate: int
    double_sided: bool
    box: List[float]
    origin: List[float]
    threads: int
    improve: bool
    improve_goal: float
    improve_max: Optional[float]
    improve_seconds: float
    def __init__(self) -> None: ...

MeshParts = Tuple[npt.NDArray[np.float64], npt.NDArray[np.int32], npt.NDArray[np.int32], npt.NDArray[np.int8], str]

def stuff(options: StuffOptions, sdf: Optional[Callable[[npt.NDArray[np.float64]], Any]], lo: Sequence[float], hi: Sequence[float],
          seeds: Sequence[Sequence[float]], name: str, batch: int) -> MeshParts: ...
def quality(points: npt.NDArray[np.float64], tets: npt.NDArray[np.int32], boundary: npt.NDArray[np.int32]) -> str: ...
def write(points: npt.NDArray[np.float64], tets: npt.NDArray[np.int32], boundary: npt.NDArray[np.int32],
          regions: npt.NDArray[np.int8], path: str) -> None: ...
def read(path: str) -> MeshParts: ...
def prove_table_3_2(rows: List[int], tolerance: float, arith: str, precision: int, threads: int) -> str: ...
def version() -> str: ...

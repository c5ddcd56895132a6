"""certimesh: tetrahedral meshes whose dihedral angles are proven good.

Isosurface stuffing (Labelle's thesis, ch. 3) of a built-in shape, a triangle surface, a 3-D
image or a Python signed-distance function, and the computer-assisted proof of its angle
bounds (Table 3.2). The same library as the ``certimesh`` command line: the same options,
statistics and error messages.

>>> import certimesh
>>> m = certimesh.stuff(shape="sphere", spacing=0.1, alpha_row=2)
>>> m.points.shape[1], m.tets.shape[1]
(3, 4)
>>> m.stats["dihedral_deg"]["min"] > 14
True
"""
from __future__ import annotations

import json
import os
from typing import Any, Callable, Dict, Iterable, Optional, Sequence, Tuple, Union

import numpy as np

from . import _certimesh
from ._certimesh import Error

__all__ = ["Error", "Mesh", "stuff", "quality", "read", "prove_table_3_2", "__version__"]
__version__: str = _certimesh.version()

ArrayLike = Any
Box = Tuple[Sequence[float], Sequence[float]]


class Mesh:
    """A tetrahedral mesh.

    Attributes:
        points:   (n, 3) float64 vertex coordinates.
        tets:     (m, 4) int32 vertex indices, positively oriented.
        boundary: (k, 3) int32 boundary triangles of region 1, counter-clockwise seen from
                  outside.
        regions:  (m,) int8 region per tetrahedron (1 inside, 2 outside for double-sided
                  meshes).
        stats:    the statistics ``certimesh stuff --json`` writes (a dict): quality
                  (``dihedral_deg``, ``plane_deg``, ...), the options used, timings, and for a
                  Table 3.1 row its published Table 3.2 bounds. Empty for a mesh read from
                  a file.
    """

    def __init__(self, points: ArrayLike, tets: ArrayLike, boundary: Optional[ArrayLike] = None,
                 regions: Optional[ArrayLike] = None, stats: Optional[Dict[str, Any]] = None) -> None:
        self.points = _points(points)
        self.tets = _check_range(_indices(tets, 4, "tets"), len(self.points), "tets")
        b = boundary if boundary is not None else np.zeros((0, 3), np.int32)
        self.boundary = _check_range(_indices(b, 3, "boundary"), len(self.points), "boundary")
        if regions is None:
            regions = np.ones(len(self.tets), np.int8)
        self.regions = np.ascontiguousarray(regions, dtype=np.int8)
        if self.regions.shape != (len(self.tets),):
            raise ValueError(f"regions must have one entry per tetrahedron ({len(self.tets)}), got shape {self.regions.shape}")
        self.stats: Dict[str, Any] = stats if stats is not None else {}

    def __repr__(self) -> str:
        return f"<certimesh.Mesh: {len(self.points)} points, {len(self.tets)} tetrahedra, {len(self.boundary)} boundary triangles>"

    def quality(self) -> Dict[str, Any]:
        """The quality statistics of ``certimesh quality --json`` (angles, volume, boundary)."""
        return json.loads(_certimesh.quality(self.points, self.tets, self.boundary))

    def write(self, path: Union[str, os.PathLike]) -> None:
        """Writes the mesh; the extension names the format: .vtu (ParaView, with per-tet
        ``min_dihedral_deg`` and ``region``), .mesh (Medit), .msh (Gmsh 4.1), .node/.ele
        (TetGen), or the boundary as .obj, .stl, .off. Raises certimesh.Error on an unknown
        extension or an unwritable path."""
        _certimesh.write(self.points, self.tets, self.boundary, self.regions, os.fspath(path))

    def to_meshio(self) -> Any:
        """A ``meshio.Mesh`` with the tetrahedra (cell data ``region``) and the boundary
        triangles as a second cell block (region 0). Needs meshio."""
        import meshio

        cells = [("tetra", self.tets.astype(np.int64))]
        region = [self.regions.astype(np.int32)]
        if len(self.boundary):
            cells.append(("triangle", self.boundary.astype(np.int64)))
            region.append(np.zeros(len(self.boundary), np.int32))
        return meshio.Mesh(self.points, cells, cell_data={"region": region})


def _points(points: ArrayLike) -> np.ndarray:
    p = np.ascontiguousarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must be an (n, 3) array, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError("points must be finite (no NaN or infinity)")
    return p


def _indices(a: ArrayLike, k: int, what: str) -> np.ndarray:
    arr = np.asarray(a)
    if arr.size == 0:
        arr = arr.reshape(0, k).astype(np.int64)
    if arr.dtype.kind not in "iu":
        raise TypeError(f"{what} must be an integer array, got dtype {arr.dtype}")
    if arr.ndim != 2 or arr.shape[1] != k:
        raise ValueError(f"{what} must be an (m, {k}) array, got shape {arr.shape}")
    return arr


def _check_range(idx: np.ndarray, n: int, what: str) -> np.ndarray:
    """idx as C-contiguous int32, after checking every index lies in [0, n)."""
    if idx.size and (idx.min() < 0 or idx.max() >= n):
        raise ValueError(f"{what}: vertex index out of range [0, {n})")
    if n > np.iinfo(np.int32).max:
        raise ValueError(f"{what}: more than 2**31 - 1 vertices")
    return np.ascontiguousarray(idx, dtype=np.int32)


def _as_mesh(parts: Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, str]) -> Mesh:
    points, tets, boundary, regions, stats = parts
    m = Mesh.__new__(Mesh)
    m.points, m.tets, m.boundary = points, tets, boundary
    m.regions = regions if len(regions) == len(tets) else np.ones(len(tets), np.int8)
    m.stats = json.loads(stats) if stats else {}
    return m


def stuff(shape: Optional[str] = None, *, sdf: Optional[Callable[[np.ndarray], ArrayLike]] = None,
          bounds: Optional[Box] = None, seeds: Optional[Iterable[Sequence[float]]] = None,
          surface: Optional[Union[str, os.PathLike]] = None, image: Optional[Union[str, os.PathLike]] = None,
          iso: Optional[float] = None, label: Optional[int] = None, invert: bool = False,
          spacing: Optional[float] = None, cells_across: Optional[float] = None,
          alpha_row: Optional[int] = None, alpha_long: Optional[float] = None, alpha_short: Optional[float] = None,
          ordered_warping: bool = False, cut: str = "bisection", tolerance: float = 1e-12,
          search: str = "continuation", quadruple_zero: str = "discard", qz_bounds: Optional[Sequence[float]] = None,
          graded: bool = False, extra_octants: str = "diagonal", max_level: Optional[int] = None, grading_rate: Optional[int] = None,
          double_sided: bool = False, box: Optional[Sequence[float]] = None, origin: Optional[Sequence[float]] = None,
          threads: int = 0, improve: bool = False, improve_goal: float = 30, improve_max: Optional[float] = None,
          improve_seconds: float = 0, name: str = "sdf", batch: int = 1 << 16) -> Mesh:
    """Isosurface stuffing (thesis §3.1; graded interior §3.5 with ``graded=True``).

    What to mesh (exactly one; ``shape="torus"`` when none is given):
        shape:   a shape expression of the CLI: ``"sphere"``, ``"torus(1,0.4)"``,
                 ``"box(1,1,1)"``, ``"union(sphere(1),translate(1,0,0,sphere(0.5)))"`` ...
        sdf:     a cut function, positive inside: called with an (n, 3) float64 array of
                 points, it returns n values. It is called in batches (lattice points, then
                 bisection steps of every cut edge at once), never once per point, and must
                 be a function of the point. Needs ``bounds``.
        surface: a triangle surface file (.off .obj .stl .ply).
        image:   a 3-D image (.nrrd .nhdr .mha .mhd) with ``iso`` or ``label``.

    With ``sdf``:
        bounds:  ((x0, y0, z0), (x1, y1, z1)), a box outside of which sdf < 0 (required).
        seeds:   points inside, at least one per connected component: the mesher grows the
                 domain from them; without seeds it scans the whole box.
        name:    the function's name in the statistics and messages.
        batch:   the batch size it prefers (only timing depends on it).

    The other options are those of ``certimesh stuff`` (README): ``spacing`` H (default 0.1)
    or ``cells_across`` N, ``alpha_row`` (Table 3.1 row 1-13 or certimesh's row 14, default 3) or ``alpha_long`` /
    ``alpha_short``, ``ordered_warping``, ``cut`` ('bisection' or 'linear'), ``tolerance``,
    ``search`` ('continuation' or 'scan'), ``quadruple_zero`` ('discard', 'heuristic',
    'keep', 'detect'), ``qz_bounds``, ``graded``, ``extra_octants``, ``max_level`` (graded:
    the coarsest octant level N >= 1, no tetrahedron wider than 2**N H; default no limit),
    ``grading_rate`` (graded: layers per octant size N in 1..64, so sizes double at most once
    per N layers; default as fast as Weak Balance allows),
    ``double_sided`` with ``box`` (x0, y0, z0, x1, y1, z1), ``origin`` (x, y, z), ``threads``
    (0: all cores; the mesh does not depend on it), ``improve`` (smoothing and flips after
    stuffing that keep the row's proven bounds; single-sided meshes) with ``improve_goal``
    (degrees: every dihedral angle in [goal, improve_max]), ``improve_max`` (default
    180 - (32/15) goal: 116 at goal 30) and ``improve_seconds`` (stop after the pass that exceeds it; 0: no limit).

    Returns a Mesh. Raises certimesh.Error (a ValueError) with the CLI's message on bad
    options or input (NaN from ``sdf`` included), the exception ``sdf`` raised if it raises,
    ValueError/TypeError if it returns the wrong shape or type; never a partial mesh.
    """
    o = _certimesh.StuffOptions()
    given = [k for k, v in (("shape", shape), ("sdf", sdf), ("surface", surface), ("image", image)) if v is not None]
    if len(given) > 1:
        raise ValueError(f"give one of shape, sdf, surface or image, not {' and '.join(given)}")
    if shape is not None:
        if not isinstance(shape, str):
            raise TypeError(f"shape must be a string (a shape expression), got {type(shape).__name__}")
        o.shape = shape
    if surface is not None:
        o.surface = os.fspath(surface)
    if image is not None:
        o.image = os.fspath(image)
    o.iso, o.label, o.invert = iso, label, bool(invert)
    o.spacing, o.cells_across = spacing, cells_across
    o.alpha_row = int(alpha_row) if alpha_row is not None else 0
    o.alpha_long, o.alpha_short = alpha_long, alpha_short
    o.ordered_warping, o.cut, o.tolerance, o.search = bool(ordered_warping), cut, float(tolerance), search
    o.quadruple_zero, o.qz_bounds = quadruple_zero, list(qz_bounds or [])
    o.graded, o.extra_octants, o.double_sided = bool(graded), extra_octants, bool(double_sided)
    o.max_level = int(max_level) if max_level is not None else -1
    o.grading_rate = int(grading_rate) if grading_rate is not None else -1
    o.box, o.origin, o.threads = list(box or []), list(origin or []), int(threads)
    o.improve, o.improve_goal, o.improve_seconds = bool(improve), float(improve_goal), float(improve_seconds)
    o.improve_max = float(improve_max) if improve_max is not None else None
    lo = hi = (0.0, 0.0, 0.0)
    seed_list: list = []
    if sdf is not None:
        if not callable(sdf):
            raise TypeError(f"sdf must be callable (an (n, 3) array -> n values), got {type(sdf).__name__}")
        if bounds is None:
            raise ValueError("sdf needs bounds=((x0, y0, z0), (x1, y1, z1)): a box outside of which it is negative")
        b = np.asarray(bounds, dtype=np.float64)
        if b.shape != (2, 3):
            raise ValueError(f"bounds must be ((x0, y0, z0), (x1, y1, z1)), got shape {b.shape}")
        lo, hi = tuple(b[0]), tuple(b[1])
        if seeds is not None:
            s = np.asarray(list(seeds), dtype=np.float64)
            if s.size and (s.ndim != 2 or s.shape[1] != 3):
                raise ValueError(f"seeds must be a list of (x, y, z) points, got shape {s.shape}")
            seed_list = [tuple(p) for p in s.reshape(-1, 3)]
        if int(batch) < 1:
            raise ValueError("batch must be at least 1")
    elif bounds is not None or seeds is not None:
        raise ValueError("bounds and seeds go with sdf")
    return _as_mesh(_certimesh.stuff(o, sdf, lo, hi, seed_list, name, int(batch)))


def quality(points: ArrayLike, tets: ArrayLike, boundary: Optional[ArrayLike] = None) -> Dict[str, Any]:
    """The quality statistics of ``certimesh quality --json`` for a tetrahedral mesh:
    ``dihedral_deg``, ``plane_deg``, ``exposed_plane_deg`` ({min, max}), ``volume``,
    ``inverted_tetrahedra``, boundary manifoldness, the 2° dihedral histogram. Without
    ``boundary`` the boundary the tetrahedra imply is used. Raises ValueError on a bad
    shape or an index out of range."""
    return Mesh(points, tets, boundary).quality()


def read(path: Union[str, os.PathLike]) -> Mesh:
    """Reads a tetrahedral mesh (.vtu .mesh .msh .node .ele) as certimesh writes them."""
    return _as_mesh(_certimesh.read(os.fspath(path)))


def prove_table_3_2(rows: Optional[Iterable[int]] = None, *, tolerance: float = 1e-4, arith: str = "double",
                    precision: int = 128, threads: int = 0) -> Dict[str, Any]:
    """The computer-assisted proof of Table 3.2 (thesis §3.3) for the given Table 3.1 rows
    (default: all 13), as ``certimesh prove table-3.2 --json`` reports it: per row the proven
    bounds of the six angle columns (``min_dihedral``, ... each with ``bound``, ``witness``,
    ``matches_published``), ``safe``, and the case and stencil fingerprints. ``arith`` is
    'double' or 'mpfr' (``precision`` bits). A row takes a second or two."""
    return json.loads(_certimesh.prove_table_3_2([int(r) for r in (rows or [])], float(tolerance), arith, int(precision), int(threads)))

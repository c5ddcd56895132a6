"""The Python API: arrays, statistics as the CLI writes them, batched Python cut functions,
quality, the Table 3.2 proof, and errors as Python exceptions."""
import json
import math
import re
import subprocess

import numpy as np
import pytest

import certimesh


def sphere_sdf(radius=1.0):
    def f(p):
        return radius - np.sqrt(np.einsum("ij,ij->i", p, p))
    return f


def test_issue_one_liner():
    m = certimesh.stuff(shape="sphere", spacing=0.1, alpha_row=2)
    d = m.stats["dihedral_deg"]
    assert d["min"] >= m.stats["table_3_2_published"]["min_dihedral"]
    assert d["max"] <= m.stats["table_3_2_published"]["max_dihedral"]


def test_arrays_have_the_documented_shapes_and_types():
    m = certimesh.stuff(shape="torus", spacing=0.15)
    assert m.points.dtype == np.float64 and m.points.ndim == 2 and m.points.shape[1] == 3
    assert m.tets.dtype.kind == "i" and m.tets.shape[1] == 4
    assert m.boundary.dtype.kind == "i" and m.boundary.shape[1] == 3
    assert len(m.tets) == m.stats["tetrahedra"] and len(m.points) == m.stats["vertices"]
    assert len(m.boundary) == m.stats["boundary_triangles"]
    assert m.tets.min() >= 0 and m.tets.max() < len(m.points)
    assert m.regions.shape == (len(m.tets),) and set(np.unique(m.regions)) == {1}


def test_stats_are_the_clis_json(cli, tmp_path):
    out = tmp_path / "s.json"
    subprocess.run([cli, "stuff", "--shape", "torus(1,0.4)", "--spacing", "0.12", "--alpha-row", "5", "--ordered-warping",
                    "--json", str(out), "-q"], check=True)
    ref = json.loads(out.read_text())
    m = certimesh.stuff(shape="torus(1,0.4)", spacing=0.12, alpha_row=5, ordered_warping=True)
    ref.pop("seconds")
    ref.pop("cpu_seconds")  # timings: the meshing phase's CPU time differs run to run
    got = dict(m.stats)
    got.pop("seconds")
    got.pop("cpu_seconds")
    assert got == ref


def test_python_sdf_is_called_in_batches():
    calls = []

    def f(p):
        calls.append(len(p))
        return 1.0 - np.sqrt(np.einsum("ij,ij->i", p, p))

    m = certimesh.stuff(sdf=f, bounds=((-1.1,) * 3, (1.1,) * 3), seeds=[(0, 0, 0)], spacing=0.1, threads=1)
    evaluations = m.stats["cut_function_evaluations"]
    assert sum(calls) == evaluations
    # The seed probe evaluates one point at a time (15 per seed); everything else in batches.
    assert sum(1 for n in calls if n > 1) < 100
    assert len(calls) < evaluations / 100
    assert m.stats["shape"] == "sdf"


def test_graded_python_sdf_is_called_in_batches():
    calls = []

    def f(p):
        calls.append(len(p))
        return 1.0 - np.sqrt(np.einsum("ij,ij->i", p, p))

    m = certimesh.stuff(sdf=f, bounds=((-1.1,) * 3, (1.1,) * 3), seeds=[(0, 0, 0)], spacing=0.1, graded=True, alpha_row=2, threads=1)
    assert m.stats["mesher"] == "graded"
    # The octree's probes and the bisection steps come in batches; single points are rare.
    assert sum(1 for n in calls if n == 1) < 100
    assert len(calls) < sum(calls) / 100


def test_graded_max_level_and_improve_stats_are_the_clis(cli, tmp_path):
    def without_seconds(j):
        j.pop("seconds")
        j.pop("cpu_seconds")
        if "improvement" in j:
            j["improvement"].pop("seconds")
        if "graded" in j:
            j["graded"].pop("seconds_octree")
        return j

    for args, kwargs in ((["--graded", "--max-level", "2"], dict(graded=True, max_level=2)),
                         (["--improve", "--improve-goal", "25"], dict(improve=True, improve_goal=25))):
        out = tmp_path / "s.json"
        subprocess.run([cli, "stuff", "--shape", "sphere", "--spacing", "0.15", "--alpha-row", "2", "--threads", "1",
                        "--json", str(out), "-q"] + args, check=True)
        m = certimesh.stuff(shape="sphere", spacing=0.15, alpha_row=2, threads=1, **kwargs)
        assert without_seconds(dict(m.stats)) == without_seconds(json.loads(out.read_text()))
    assert m.stats["improvement"]["after"]["mesh"]["dihedral_deg"]["min"] >= m.stats["improvement"]["before"]["mesh"]["dihedral_deg"]["min"]
    with pytest.raises(certimesh.Error, match="--max-level needs --graded"):
        certimesh.stuff(shape="sphere", max_level=2)


def test_python_sdf_mesh_does_not_depend_on_threads_or_batch_size():
    f = sphere_sdf(0.8)
    box = ((-1,) * 3, (1,) * 3)
    a = certimesh.stuff(sdf=f, bounds=box, seeds=[(0, 0, 0)], spacing=0.1, threads=1)
    b = certimesh.stuff(sdf=f, bounds=box, seeds=[(0, 0, 0)], spacing=0.1, threads=2, batch=300)
    assert np.array_equal(a.points, b.points) and np.array_equal(a.tets, b.tets) and np.array_equal(a.boundary, b.boundary)


def test_python_sdf_without_seeds_scans_the_box():
    m = certimesh.stuff(sdf=sphere_sdf(0.7), bounds=((-1,) * 3, (1,) * 3), spacing=0.1)
    assert m.stats["domain_search"].startswith("scan")
    assert abs(m.stats["volume"] - 4 / 3 * math.pi * 0.7 ** 3) < 0.02


def test_graded_and_linear_cuts_with_a_python_sdf():
    box = ((-1.1,) * 3, (1.1,) * 3)
    g = certimesh.stuff(sdf=sphere_sdf(), bounds=box, seeds=[(0, 0, 0)], spacing=0.1, graded=True, alpha_row=2)
    assert g.stats["mesher"] == "graded" and g.stats["table_3_2_published"]["mesh_within"]
    lin = certimesh.stuff(sdf=sphere_sdf(), bounds=box, seeds=[(0, 0, 0)], spacing=0.1, cut="linear")
    assert lin.stats["cut_points"] > 0


def test_quality_matches_the_mesh_statistics():
    m = certimesh.stuff(shape="sphere", spacing=0.15, alpha_row=2)
    q = certimesh.quality(m.points, m.tets)
    assert q["dihedral_deg"] == m.stats["dihedral_deg"]
    assert q["boundary_triangles"] == len(m.boundary)
    assert q["boundary_closed_manifold"]
    q2 = certimesh.quality(m.points.tolist(), m.tets.astype(np.int64))
    assert q2["volume"] == pytest.approx(m.stats["volume"])


def test_write_and_read_round_trip(tmp_path):
    m = certimesh.stuff(shape="torus", spacing=0.15)
    for ext in (".vtu", ".mesh", ".msh", ".node"):
        path = tmp_path / ("m" + ext)
        m.write(path)
        r = certimesh.read(path)
        assert np.array_equal(r.points, m.points) and np.array_equal(r.tets, m.tets), ext


def test_prove_row_2_matches_the_committed_report(source_dir):
    report = certimesh.prove_table_3_2(rows=[2])
    ref = json.loads((source_dir / "reports" / "table-3.2.json").read_text())
    row = report["rows"][0]
    ref_row = next(r for r in ref["rows"] if r["row"] == 2)
    assert row["row"] == 2 and row["safe"] == ref_row["safe"]
    for col in ("min_dihedral", "max_dihedral", "min_plane", "max_plane"):
        assert row[col]["bound"] == ref_row[col]["bound"], col
        assert row[col]["matches_published"]


def test_to_meshio_keeps_everything():
    meshio = pytest.importorskip("meshio", reason="meshio (python3-meshio) is not installed")
    m = certimesh.stuff(shape="sphere", spacing=0.2)
    mm = m.to_meshio()
    assert isinstance(mm, meshio.Mesh)
    assert np.array_equal(mm.points, m.points)
    assert np.array_equal(mm.cells_dict["tetra"], m.tets)
    assert np.array_equal(mm.cells_dict["triangle"], m.boundary)


# --- bad calls: a clear Python exception, never a crash or a partial mesh ---------------

BOX = ((-1.1,) * 3, (1.1,) * 3)


def test_unknown_shape():
    with pytest.raises(certimesh.Error, match="unknown shape"):
        certimesh.stuff(shape="dodecahedron")


def test_negative_spacing():
    with pytest.raises(certimesh.Error, match="spacing"):
        certimesh.stuff(shape="sphere", spacing=-0.1)


def test_errors_are_value_errors_with_the_clis_message():
    with pytest.raises(ValueError, match=re.escape("--cut must be bisection or linear, got 'exact'")):
        certimesh.stuff(shape="sphere", cut="exact")
    with pytest.raises(certimesh.Error, match="Table 3.1"):
        certimesh.stuff(shape="sphere", alpha_row=15)  # rows 1-13 and certimesh's row 14 exist


def test_sdf_returning_the_wrong_shape():
    with pytest.raises(ValueError, match=r"returned shape \(\d+, 2\)"):
        certimesh.stuff(sdf=lambda p: np.zeros((len(p), 2)), bounds=BOX, spacing=0.2)
    with pytest.raises(ValueError, match="must return n values"):
        certimesh.stuff(sdf=lambda p: np.zeros(len(p) + 1), bounds=BOX, spacing=0.2)


def test_sdf_returning_nan():
    def f(p):
        v = 1.0 - np.sqrt(np.einsum("ij,ij->i", p, p))
        v[p[:, 0] > 0.5] = np.nan
        return v

    with pytest.raises(certimesh.Error, match="returned NaN at"):
        certimesh.stuff(sdf=f, bounds=BOX, seeds=[(0, 0, 0)], spacing=0.1)


def test_sdf_that_raises_keeps_its_exception():
    class Boom(RuntimeError):
        pass

    def f(p):
        if len(p) > 50:
            raise Boom("no more points")
        return 1.0 - np.sqrt(np.einsum("ij,ij->i", p, p))

    for threads in (1, 2):
        with pytest.raises(Boom, match="no more points"):
            certimesh.stuff(sdf=f, bounds=BOX, seeds=[(0, 0, 0)], spacing=0.1, threads=threads)


def test_sdf_returning_non_numbers():
    with pytest.raises((TypeError, ValueError)):
        certimesh.stuff(sdf=lambda p: ["a"] * len(p), bounds=BOX, spacing=0.2)


def test_sdf_argument_checks():
    with pytest.raises(ValueError, match="needs bounds"):
        certimesh.stuff(sdf=sphere_sdf())
    with pytest.raises(ValueError, match="bounds must be"):
        certimesh.stuff(sdf=sphere_sdf(), bounds=(0, 1))
    with pytest.raises(TypeError, match="callable"):
        certimesh.stuff(sdf=3, bounds=BOX)
    with pytest.raises(ValueError, match="not shape and sdf"):
        certimesh.stuff("sphere", sdf=sphere_sdf(), bounds=BOX)
    with pytest.raises(certimesh.Error, match="lo < hi"):
        certimesh.stuff(sdf=sphere_sdf(), bounds=((1, 1, 1), (0, 0, 0)))


def test_sdf_positive_at_its_declared_bounds():
    with pytest.raises(certimesh.Error, match="border of the box"):
        certimesh.stuff(sdf=sphere_sdf(2.0), bounds=BOX, seeds=[(0, 0, 0)], spacing=0.2)


def test_quality_bad_arrays():
    with pytest.raises(ValueError, match=r"points must be an \(n, 3\) array"):
        certimesh.quality(np.zeros((4, 2)), [[0, 1, 2, 3]])
    with pytest.raises(ValueError, match=r"tets must be an \(m, 4\) array"):
        certimesh.quality(np.zeros((4, 3)), [[0, 1, 2]])
    with pytest.raises(ValueError, match="out of range"):
        certimesh.quality(np.zeros((4, 3)), [[0, 1, 2, 4]])
    with pytest.raises(TypeError, match="integer"):
        certimesh.quality(np.zeros((4, 3)), [[0.0, 1.0, 2.0, 3.0]])


def test_write_unknown_extension(tmp_path):
    m = certimesh.stuff(shape="sphere", spacing=0.3)
    with pytest.raises(certimesh.Error, match="unknown mesh format"):
        m.write(tmp_path / "m.xyz")


def test_prove_bad_row():
    with pytest.raises(certimesh.Error):
        certimesh.prove_table_3_2(rows=[99])

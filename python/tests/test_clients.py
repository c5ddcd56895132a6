"""Real clients open what certimesh writes: meshio reads every volume format with the same
counts and coordinates, Gmsh loads the .msh without warnings, ParaView opens the .vtu with
the same cell count and certimesh's per-tetrahedron quality field. Each test skips, saying
why, only when its client is missing (scripts/install-deps.sh installs all of them)."""
import json
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import certimesh

HERE = pathlib.Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def mesh():
    return certimesh.stuff(shape="torus", spacing=0.1, alpha_row=2)


@pytest.fixture(scope="module")
def two_regions():
    # Double-sided, so that the region field has two values.
    return certimesh.stuff(shape="sphere(0.8)", spacing=0.2, double_sided=True, box=(-1, -1, -1, 1, 1, 1))


def sorted_rows(a):
    return a[np.lexsort(a.T[::-1])]


@pytest.mark.parametrize("ext,fmt", [(".vtu", "vtu"), (".mesh", "medit"), (".msh", "gmsh"), (".node", "tetgen"), (".ele", "tetgen")])
def test_meshio_reads_every_volume_format(mesh, tmp_path, ext, fmt):
    meshio = pytest.importorskip("meshio", reason="meshio (python3-meshio) is not installed")
    path = tmp_path / ("torus" + ext)
    mesh.write(path)
    if ext == ".ele":  # TetGen's pair: the .ele needs its .node beside it
        mesh.write(tmp_path / "torus.node")
    m = meshio.read(path, file_format=fmt)
    assert len(m.points) == len(mesh.points)
    np.testing.assert_array_equal(m.points, mesh.points)  # written with full precision
    tets = m.cells_dict["tetra"]
    assert len(tets) == len(mesh.tets)
    np.testing.assert_array_equal(sorted_rows(np.sort(tets, axis=1)), sorted_rows(np.sort(mesh.tets, axis=1)))


def test_meshio_sees_the_quality_fields_in_the_vtu(two_regions, tmp_path):
    meshio = pytest.importorskip("meshio", reason="meshio (python3-meshio) is not installed")
    path = tmp_path / "two.vtu"
    two_regions.write(path)
    m = meshio.read(path)
    region = m.cell_data["region"][0]
    np.testing.assert_array_equal(region, two_regions.regions)
    q = m.cell_data["min_dihedral_deg"][0]
    assert q.min() == pytest.approx(two_regions.stats["dihedral_deg"]["min"], abs=1e-9)


def gmsh_messages(path):
    try:
        import gmsh
    except ImportError:
        gmsh = None
    if gmsh is not None:
        gmsh.initialize(readConfigFiles=False)
        try:
            gmsh.option.setNumber("General.Terminal", 0)
            gmsh.logger.start()
            gmsh.open(str(path))
            types, tags, _ = gmsh.model.mesh.getElements(3)
            tets = sum(len(t) for ty, t in zip(types, tags) if ty == 4)
            log = gmsh.logger.get()
            gmsh.logger.stop()
        finally:
            gmsh.finalize()
        return tets, log
    exe = shutil.which("gmsh")
    if exe is None:
        pytest.skip("Gmsh (gmsh / python3-gmsh) is not installed")
    r = subprocess.run([exe, "-check", str(path)], capture_output=True, text=True, timeout=600)
    return None, (r.stdout + r.stderr).splitlines()


def test_gmsh_loads_the_msh_without_warnings(mesh, tmp_path):
    path = tmp_path / "torus.msh"
    mesh.write(path)
    tets, log = gmsh_messages(path)
    bad = [line for line in log if "Warning" in line or "Error" in line]
    assert not bad, bad
    if tets is not None:
        assert tets == len(mesh.tets)


def run_pvpython(*args):
    exe = shutil.which("pvpython")
    if exe is None:
        pytest.skip("ParaView (paraview / python3-paraview: pvpython) is not installed")
    cmd = [exe, "--force-offscreen-rendering", str(HERE / "paraview_check.py"), *map(str, args)]
    # Debian's ParaView renders through X even offscreen: without a display, a virtual one.
    if not os.environ.get("DISPLAY"):
        xvfb = shutil.which("xvfb-run")
        if xvfb is None:
            pytest.skip("ParaView needs an X display to render and xvfb-run (xvfb) is not installed")
        cmd = [xvfb, "-a", "-s", "-screen 0 1280x1024x24", *cmd]
    for _ in range(3):  # a virtual display that was not ready yet is retried, nothing else
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        if "bad X server connection" not in r.stderr:
            break
    assert r.returncode == 0, r.stderr
    line = next(l for l in r.stdout.splitlines() if l.startswith("{"))
    return json.loads(line)


def test_paraview_opens_the_vtu_and_renders_it(two_regions, tmp_path):
    path = tmp_path / "two.vtu"
    shot = tmp_path / "two.png"
    two_regions.write(path)
    seen = run_pvpython(path, shot)
    assert seen["cells"] == len(two_regions.tets)
    assert seen["points"] == len(two_regions.points)
    assert seen["cell_arrays"]["region"] == [1, 2]
    lo, hi = seen["cell_arrays"]["min_dihedral_deg"]
    assert lo == pytest.approx(two_regions.stats["dihedral_deg"]["min"], abs=1e-9)
    assert hi <= 90
    assert shot.exists() and shot.stat().st_size > 10_000
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

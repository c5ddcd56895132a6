"""Batched Python cut function against the built-in one, whole-process time, same run.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_sdf.py build/app/certimesh [SPACING] [REPEATS]

Meshes the unit sphere (Table 3.1 row 2, about 1 M tetrahedra at the default H = 0.035)
three ways, each in a fresh process, alternating, REPEATS times (default 3):
  cli      certimesh stuff --shape sphere (the built-in sphere, with its exact crossings)
  builtin  python3: certimesh.stuff(shape="sphere")
  numpy    python3: certimesh.stuff(sdf=<NumPy sphere>): every cut by bisection, in batches
and prints the median wall time of each and the ratios numpy/cli and numpy/builtin.
"""
import statistics
import subprocess
import sys
import time

cli = sys.argv[1]
spacing = float(sys.argv[2]) if len(sys.argv) > 2 else 0.035
repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 3

NUMPY = f"""
import numpy as np, certimesh
def sphere(p):
    return 1.0 - np.sqrt(np.einsum("ij,ij->i", p, p))
m = certimesh.stuff(sdf=sphere, bounds=((-1.1,) * 3, (1.1,) * 3), seeds=[(0, 0, 0)], spacing={spacing}, alpha_row=2)
print(len(m.tets), m.stats["cut_function_evaluations"])
"""
BUILTIN = f"""
import certimesh
m = certimesh.stuff(shape="sphere", spacing={spacing}, alpha_row=2)
print(len(m.tets), m.stats["cut_function_evaluations"])
"""
runs = {
    "cli": [cli, "stuff", "--shape", "sphere", "--spacing", str(spacing), "--alpha-row", "2", "-q", "--json", "/dev/null"],
    "builtin": [sys.executable, "-c", BUILTIN],
    "numpy": [sys.executable, "-c", NUMPY],
}
times = {k: [] for k in runs}
out = {}
for _ in range(repeats):
    for name, cmd in runs.items():
        t0 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, text=True, check=True)
        times[name].append(time.perf_counter() - t0)
        out[name] = r.stdout.strip()
med = {k: statistics.median(v) for k, v in times.items()}
print(f"unit sphere, H = {spacing}, row 2, {repeats} alternating runs (median wall time, whole process)")
for k in runs:
    print(f"  {k:8s} {med[k]:7.3f} s   {out[k] if k != 'cli' else ''}")
print(f"  numpy / cli     = {med['numpy'] / med['cli']:.2f}")
print(f"  numpy / builtin = {med['numpy'] / med['builtin']:.2f}")

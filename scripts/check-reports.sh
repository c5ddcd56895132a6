#!/usr/bin/env bash
# Regenerates every committed proof report with the given certimesh binary and compares it
# with reports/: every bound, witness, case, count and fingerprint must be identical; only
# timings ("seconds") may differ. Exit 0 when identical, 1 on a difference (printed).
# Usage: scripts/check-reports.sh [BUILD/app/certimesh]     (about 3 minutes on 2 cores)
set -euo pipefail
cli=$(realpath "${1:-build/app/certimesh}")
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$cli" prove table-3.2 --tolerance 1e-5 --json "$out/table-3.2.json" --witnesses "$out/witnesses" >/dev/null
"$cli" prove table-3.2-graded --json "$out/table-3.2-graded.json" >/dev/null
"$cli" prove table-4.1 --json "$out/table-4.1.json" >/dev/null
"$cli" prove theorem-14 --json "$out/theorem-14.json" >/dev/null
"$cli" prove lemma-11 --markdown "$out/lemma-11.md" >/dev/null
"$cli" prove lemma-12 --markdown "$out/lemma-12.md" >/dev/null
python3 - "$out" <<'EOF'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
ref = pathlib.Path("reports")
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k != "seconds"}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
def diff(a, b, path, found):
    if type(a) != type(b):
        found.append(f"{path}: {a!r} != {b!r}")
    elif isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                found.append(f"{path}.{k}: present on one side only")
            else:
                diff(a[k], b[k], f"{path}.{k}", found)
    elif isinstance(a, list):
        if len(a) != len(b):
            found.append(f"{path}: length {len(a)} != {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            diff(x, y, f"{path}[{i}]", found)
    elif a != b:
        found.append(f"{path}: {a!r} (committed) != {b!r} (regenerated)")
files = ["table-3.2.json", "table-3.2-graded.json", "table-4.1.json", "theorem-14.json"]
files += sorted("witnesses/" + p.name for p in (ref / "witnesses").glob("*.json"))
regenerated = sorted("witnesses/" + p.name for p in (out / "witnesses").glob("*.json"))
bad = 0
if sorted(f for f in files if f.startswith("witnesses/")) != regenerated:
    print("witness file sets differ"); bad += 1
for f in files:
    if not (out / f).exists():
        print(f"{f}: not regenerated"); bad += 1; continue
    found = []
    diff(strip(json.loads((ref / f).read_text())), strip(json.loads((out / f).read_text())), f, found)
    for line in found[:20]:
        print(line)
    bad += bool(found)
# Lemmas 11 and 12 share one committed Markdown report.
lemmas = (out / "lemma-11.md").read_text() + (out / "lemma-12.md").read_text()
if lemmas != (ref / "lemmas-11-12.md").read_text():
    print("lemmas-11-12.md differs"); bad += 1
print("check-reports: " + ("identical (timings aside)" if not bad else f"{bad} report(s) differ"))
sys.exit(1 if bad else 0)
EOF

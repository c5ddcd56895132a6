#!/usr/bin/env bash
# Updates reports/alpha-search.{json,md}: for each given row of Table 3.1, `certimesh
# search-alpha` under that row's setting and objective (Table 3.1's "what is optimized"),
# beside the thesis's value. Every value is proven at 1e-5° (prove table-3.2's code path);
# "no α beats X" is the search's certificate over its region. Rows not given keep their
# committed entries: a run over the row's α ± DELTA is the row's `local` certificate, a run
# over all of (0, 1/2]^2 its `global` one (with its CPU time, the load, and the open boxes
# that keep it from closing); the best proven α of either is the row's best.
# Usage: scripts/alpha-search.sh [BUILD/app/certimesh] [BUDGET] [ROWS] [DELTA]
#   BUDGET  per row, as --budget takes it (default 600s); ROWS like "2 4 5" (default all)
#   DELTA   if set, the region is the row's α ± DELTA (clipped to [0, 1/2]) instead of all of it
set -euo pipefail
cli=$(realpath "${1:-build/app/certimesh}")
budget=${2:-600s}
rows=${3:-"1 2 3 4 5 6 7 8 9 10 11 12 13"}
delta=${4:-}
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# row: flags, objective, thesis column index (Table 3.2's order)
declare -A flags=([1]="" [2]="" [3]="--safe" [4]="--safe" [5]="--safe --ordered-warping" [6]="--safe --double-sided"
  [7]="--safe --double-sided" [8]="--safe --double-sided --ordered-warping" [9]="--safe" [10]="--safe --ordered-warping"
  [11]="" [12]="--safe" [13]="--safe --ordered-warping")
declare -A objective=([1]=max_dihedral [2]=min_dihedral [3]=max_dihedral [4]=min_dihedral [5]=min_dihedral [6]=max_dihedral
  [7]=min_dihedral [8]=min_dihedral [9]=max_exposed_plane [10]=max_exposed_plane [11]=min_exposed_plane [12]=min_exposed_plane
  [13]=min_exposed_plane)
box() {  # the row's α ± delta, clipped
  python3 -c "import json,sys; r=json.load(open('reports/table-3.2.json'))['rows'][$1-1]; d=float(sys.argv[1]); c=lambda v: min(0.5, max(0.0, v));
print(','.join(repr(round(c(v), 10)) for v in (r['alpha_long']-d, r['alpha_long']+d, r['alpha_short']-d, r['alpha_short']+d)))" "$delta"
}
for r in $rows; do
  region=()
  [ -n "$delta" ] && region=(--box "$(box "$r")")
  # shellcheck disable=SC2086
  /usr/bin/time -f "%U %S %e" -o "$out/row$r.time" "$cli" search-alpha --objective "${objective[$r]}" ${flags[$r]} "${region[@]}" --gap "${GAP:-0.002}" \
    --budget "$budget" --threads 2 --json "$out/row$r.json" >"$out/row$r.txt" || true
  echo "row $r: $(head -3 "$out/row$r.txt" | tail -2 | tr '\n' ' ') $(cat "$out/row$r.time")" >&2
done
python3 - "$out" "$budget" "$delta" "$(uptime | sed 's/.*load average: //')" "${GAP:-0.002}" $rows <<'EOF2'
import json, sys, pathlib
out, budget, delta, load, gap, rows = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], [int(r) for r in sys.argv[6:]]
published = json.load(open("reports/table-3.2.json"))  # the committed proof of the rows
thesis = {r["row"]: r for r in published["rows"]}
path = pathlib.Path("reports/alpha-search.json")
old = {e["row"]: e for e in json.loads(path.read_text())["rows"]} if path.exists() else {}
WHOLE = "[0, 0.5] x [0, 0.5]"
for e in old.values():  # earlier format: one certificate under "global", whatever its region
    if "global" in e and e["global"]["region"] != WHOLE:
        e.setdefault("local", dict(e.pop("global"), budget=e.pop("budget", None), screens=e.pop("screens", None)))
for r in rows:
    j = json.load(open(out / f"row{r}.json"))
    t = (out / f"row{r}.time").read_text().split()
    col = j["objective"]
    e = old.get(r, {})
    e.update({"row": r, "setting": j["setting"], "objective": col, "sense": j["sense"],
              "thesis_alpha": [thesis[r]["alpha_long"], thesis[r]["alpha_short"]],
              "thesis_value": thesis[r][col]["published"], "thesis_alpha_proven": thesis[r][col]["bound_full"]})
    cert = {"region": j["global"]["region"], "no_alpha_beats": j["global"]["no_alpha_beats"], "gap": j["global"]["gap"],
            "complete": j["global"]["complete"], "gap_target": float(gap), "budget": budget, "screens": j["screens"],
            "open_boxes": j["global"]["open_boxes"], "closed_boxes": j["global"]["closed_boxes"],
            "unsafe_boxes": j["global"]["unsafe_boxes"], "best_value": j.get("best_value"), "best_alpha": j.get("best_alpha"),
            "cpu_seconds": round(float(t[0]) + float(t[1]), 1), "wall_seconds": round(float(t[2]), 1), "load_average": load}
    if not delta:
        cert["worst_open"] = j["global"].get("worst_open", [])[:5]
    e["global" if not delta else "local"] = cert
    s = 1 if j["sense"] == "maximize" else -1
    for c in (e.get("local"), e.get("global")):  # the best proven α of either run
        if c and c.get("best_value") is not None and (e.get("best_value") is None or s * c["best_value"] > s * e["best_value"]):
            e["best_value"], e["best_alpha"] = c["best_value"], c["best_alpha"]
    if e.get("best_value") is not None:
        e["improvement_over_thesis"] = round(s * (e["best_value"] - e["thesis_value"]), 6)
    old[r] = e
order = [2, 4, 5, 1, 3, 6, 7, 8, 9, 10, 11, 12, 13]
entries = [old[r] for r in sorted(old, key=lambda r: order.index(r) if r in order else r)]
path.write_text(json.dumps({"rows": entries}, indent=1) + "\n")
md = ["# α search: the best proven α per row of Table 3.1, with a certificate", "",
      "Generated by `scripts/alpha-search.sh build/app/certimesh BUDGET ROWS [DELTA]` (`certimesh search-alpha` per row, under the "
      "row's setting and objective; every value proven at 1e-5° by prove table-3.2's code path). Two certificates per row where "
      "they ran: *local*, over the row's α ± 0.01 (`DELTA` = 0.01, gap target 0.002°), and *global*, over all of (0, 1/2]^2. "
      "\"no α beats X\" is the certificate: no α of the region gives a better bound of that column under that setting "
      "(complete = every α box closed; otherwise X also covers the boxes left open when the budget ran out). "
      "Improvement: how much the best proven α beats the thesis's printed value (positive = better).", "",
      "Method (`verifier/alpha/search.hpp` states it exactly). The case enumeration is one list for every α with "
      "α_short < 1/2 (and another on the line α_short = 1/2, the midpoint convention), so a *witness* — a subproblem of a case "
      "with its segment parameters fixed — is a configuration of the case space at every α of its regime, and its angle "
      "θ_w(α) bounds the column there (min column: F(α) ≤ θ_w(α); at an open segment end θ_w is a limit, still a bound of the "
      "infimum). Enclosing θ_w over an α box B (interval and mean-value forms, α as Dual variables) gives U(B) = min over the "
      "kept witnesses of sup over B, a bound of every α in B with no proof over B. Branch and bound over α boxes, best first "
      "by U: each box's centre is screened by a cheap proof (tolerance gap/4: a valid bracket), its limiting and near-limiting "
      "witnesses are kept, the box is split; it is closed when U(B) ≤ best + gap/2, discarded when a lone BCC "
      "tetrahedron's triple product is proven < 0 at every α of it (--safe) or a witness proves a constraint violated at "
      "every α of it. No α of the region beats X = max(best, max U over the closed and open boxes). The best few screened "
      "centres are proven again by prove_row at 1e-5°, the reported α is the best feasible one. "
      "Two refinements make the whole region converge: where a witness may be flat somewhere in a box (boxes touching "
      "α = 0, whose segment end parts shrink to points) its range is one-sided — where the configuration is not flat "
      "θ_w ≤ atan2(y_max, x_min), and where it is the verifier proves no dihedral bound — instead of no bound at all; and "
      "before a box is screened it is split by its witnesses alone when that tightens every child's excess over the "
      "incumbent by a quarter (no proof; at most 2^20 open boxes). With --safe a box reaching across α_long = 1/4 is "
      "screened on that line (every α_long > 1/4 is unsafe).", "",
      "Safe rows and α_long = 0.24999: at α_long = 1/4 exactly a lone BCC tetrahedron's triple product reaches 0 only in "
      "the limit at an open segment end (prove_row's safety: safe, approaches_degenerate), so 1/4 is still safe (row 4's "
      "α_short with α_long = 1/4 proves 9.3175° against 9.3171° at 0.24999); beyond 1/4 it inverts, and boxes with "
      "α_long > 1/4 are proven all-unsafe. Where the objective improves toward α_long = 1/4 (rows 4, 5) the safe optimum "
      "sits on that boundary, attained at 1/4 itself, not only approached; the thesis's 0.24999 keeps a margin of 1e-5. "
      "Those gains are below the 0.001° margin used for new rows.", "",
      "New row: row 7's setting (safe, double-sided, min dihedral) at α = (0.225705, 0.395125) proves a min dihedral 0.0198° "
      "above the thesis's (more than the 0.001° margin); it is `--alpha-row 14` (meshers/stuffing/alpha_table.cpp, proven in "
      "reports/table-3.2.json and gated like rows 1–13). No other row improves by ≥ 0.001°.", "",
      "| row | setting | objective | thesis α | thesis | best proven | best α | improvement | local: no α beats | gap | complete |"
      " global (0, 1/2]^2: no α beats | gap | complete | global cost |",
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
f = lambda v: "n/a" if v is None else f"{v:.4f}"
for e in entries:
    ba = "n/a" if e.get("best_alpha") is None else f"({e['best_alpha'][0]:.10g}, {e['best_alpha'][1]:.10g})"
    loc, glo = e.get("local"), e.get("global")
    cells = lambda c: "— | — | —" if not c else f"{f(c['no_alpha_beats'])} | {f(c['gap'])} | {'yes' if c['complete'] else 'no'}"
    cost = "—" if not glo else f"{glo['cpu_seconds']:.0f} s CPU, {glo['wall_seconds']:.0f} s wall, {glo['screens']} screens (load {glo['load_average'].split(',')[0]})"
    md.append(f"| {e['row']} | {e['setting']} | {e['objective']} ({e['sense']}) | ({e['thesis_alpha'][0]}, {e['thesis_alpha'][1]}) | "
              f"{f(e['thesis_value'])} | {f(e.get('best_value'))} | {ba} | {e.get('improvement_over_thesis', 'n/a')} | "
              f"{cells(loc)} | {cells(glo)} | {cost} |")
glob = [e for e in entries if e.get("global")]
if glob:
    md += ["", "## Global certificates: what stays open", "",
           "Per row with a whole-region run: the open α boxes with the largest bound U when the budget ran out (they set X)."]
    for e in glob:
        w = e["global"].get("worst_open", [])
        md.append(f"- row {e['row']}: " + ("none (complete)" if not w else "; ".join(f"{o['box']}: U = {f(o['bound'])}" for o in w)))
# Sections this script does not generate (the MPI benchmark's, written by hand from
# bench/mpi-speedup.sh) are kept as they are, after the generated ones.
mdpath = pathlib.Path("reports/alpha-search.md")
kept = []
if mdpath.exists():
    text = mdpath.read_text()
    at = text.find("\n## Benchmark")
    if at >= 0:
        kept = ["", text[at + 1:].rstrip("\n")]
mdpath.write_text("\n".join(md + kept) + "\n")
EOF2

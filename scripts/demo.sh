#!/usr/bin/env bash
# The main job of `make demo`: mesh a torus with isosurface stuffing, print the quality
# table, write demo/torus.vtu and a dihedral histogram, then prove the angle bounds of the
# alpha row used and print them beside the angles measured on the mesh.
set -euo pipefail
cli=${1:-build/app/certimesh}
cd "$(dirname "$0")/.."
mkdir -p demo
row=2
"$cli" stuff --shape torus --spacing 0.05 --alpha-row $row \
  -o demo/torus.vtu -o demo/torus-surface.obj --histogram demo/torus-dihedral.svg --json demo/torus.json --check-bounds
echo
echo "the same torus with a graded interior (§3.5; same surface triangulation, far fewer tetrahedra):"
"$cli" stuff --graded --shape torus --spacing 0.05 --alpha-row $row -o demo/torus-graded.vtu --json demo/torus-graded.json --check-bounds
echo
echo "wrote demo/torus.vtu (open in ParaView), demo/torus-graded.vtu, demo/torus-surface.obj, demo/torus-dihedral.svg, demo/torus.json"
if "$cli" prove --help 2>/dev/null | grep -q table-3.2; then
  echo
  echo "proving the angle bounds of Table 3.1 row $row (the guarantee behind the mesh above):"
  "$cli" prove table-3.2 --rows $row --json demo/table-3.2-row$row.json --markdown demo/table-3.2-row$row.md --compare-mesh demo/torus.json
fi

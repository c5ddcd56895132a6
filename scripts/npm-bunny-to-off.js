// Writes the npm package `bunny` ({positions, cells}) as an OFF file.
// Usage: node npm-bunny-to-off.js PACKAGE_DIR OUT.off
const fs = require("fs");
const path = require("path");
const [pkg, out] = process.argv.slice(2);
if (!pkg || !out) {
  console.error("usage: node npm-bunny-to-off.js PACKAGE_DIR OUT.off");
  process.exit(2);
}
const bunny = require(path.resolve(pkg));
const lines = ["OFF", `${bunny.positions.length} ${bunny.cells.length} 0`];
for (const p of bunny.positions) lines.push(p.join(" "));
for (const c of bunny.cells) lines.push(`${c.length} ${c.join(" ")}`);
fs.writeFileSync(out, lines.join("\n") + "\n");

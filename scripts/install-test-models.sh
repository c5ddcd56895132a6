#!/usr/bin/env bash
# The npm package `bunny` (the Stanford bunny as JavaScript arrays, a test model) into the
# git-ignored third_party/npm, converted once to third_party/npm/bunny.off. The CGAL
# models come from libcgal-demo's data.tar.gz; the tests extract them (install-deps.sh
# installs the package). Nothing here is committed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dest="$root/third_party/npm"
if [ -s "$dest/bunny.off" ]; then
  echo "install-test-models: $dest/bunny.off present"
  exit 0
fi
mkdir -p "$dest"
npm install --silent --no-audit --no-fund --no-save --prefix "$dest" bunny@1.0.1
node "$root/scripts/npm-bunny-to-off.js" "$dest/node_modules/bunny" "$dest/bunny.off.tmp"
mv "$dest/bunny.off.tmp" "$dest/bunny.off"
echo "install-test-models: wrote $dest/bunny.off"

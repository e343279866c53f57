#!/usr/bin/env bash
# tests/golden/make_nanovdb_golden.sh BENDRT [PBRT] — the golden of NanoVdb.PbrtV4ReadsTheSameGrid:
# bendrt writes plume.nvdb from scenes/nanovdb/plume-grid.pbrt (bendrt nanovdb convert), pbrt-v4
# (default ../shared/peers/pbrt-v4/pbrt beside the checkout) renders nanovdb_plume.pbrt with it at
# 4096 spp, and each pixel's Rec. 709 luminance goes to nanovdb_plume_pbrt.txt; the file it read
# is kept as nanovdb_plume.nvdb.gz. So the golden is pbrt-v4's NanoVDB reading that file. Run once;
# the test does not need pbrt.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bendrt="${1:?usage: make_nanovdb_golden.sh BENDRT [PBRT]}"
pbrt="${2:-$here/../../../shared/peers/pbrt-v4/pbrt}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$bendrt" nanovdb convert "$here/../../scenes/nanovdb/plume-grid.pbrt" --medium plume -o "$tmp/plume.nvdb" >/dev/null
cp "$here/nanovdb_plume.pbrt" "$tmp/"
(cd "$tmp" && "$pbrt" --quiet --nthreads 2 --spp 4096 --outfile p.exr nanovdb_plume.pbrt)
oiiotool --dumpdata "$tmp/p.exr" |
  awk -F'[ :()]+' '/Pixel/ { printf "%d %d %.6f\n", $3, $4, 0.2126 * $5 + 0.7152 * $6 + 0.0722 * $7 }' |
  { echo "# pbrt-v4 5f7a606, nanovdb_plume.pbrt at 4096 spp: x, y, luminance"; cat; } > "$here/nanovdb_plume_pbrt.txt"
gzip -9 -n -c "$tmp/plume.nvdb" > "$here/nanovdb_plume.nvdb.gz"
echo "wrote $here/nanovdb_plume_pbrt.txt and nanovdb_plume.nvdb.gz"

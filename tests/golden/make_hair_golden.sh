#!/usr/bin/env bash
# tests/golden/make_hair_golden.sh [PBRT] — the golden of Hair.ProfileAcrossTheFibreIsPbrtV4s:
# renders hair_profile.pbrt with pbrt-v4 (default ../shared/peers/pbrt-v4/pbrt beside the
# checkout) at 4096 spp and writes, per image row, the mean Rec. 709 luminance of columns 20-75
# to hair_profile_pbrt.txt. Run once; the test does not need pbrt.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
pbrt="${1:-$here/../../../shared/peers/pbrt-v4/pbrt}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$pbrt" --quiet --nthreads 2 --spp 4096 --outfile "$tmp/h.exr" "$here/hair_profile.pbrt"
oiiotool --dumpdata "$tmp/h.exr" |
  awk -F'[ :()]+' '/Pixel/ { x = $3; y = $4; if (x >= 20 && x <= 75) { s[y] += 0.2126 * $5 + 0.7152 * $6 + 0.0722 * $7; n[y]++ } }
       END { print "# pbrt-v4 5f7a606, hair_profile.pbrt at 4096 spp: row, mean luminance of columns 20-75";
             for (y = 0; y < 24; ++y) printf "%d %.6f\n", y, s[y] / n[y] }' > "$here/hair_profile_pbrt.txt"
echo "wrote $here/hair_profile_pbrt.txt"

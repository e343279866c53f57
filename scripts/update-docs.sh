#!/usr/bin/env bash
# Regenerates README.md's plugin reference (materials, textures, edit operators, masks, ...) from
# the plugins' documentation blocks (through the built bendrt), between the BEGIN/END markers.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${BENDRT:-$ROOT/build/bendrt}"
gen="$(mktemp)"
trap 'rm -f "$gen"' EXIT
"$BIN" help reference > "$gen"
python3 - "$ROOT/README.md" "$gen" <<'PY'
import sys
readme, gen = sys.argv[1], open(sys.argv[2]).read()
s = open(readme).read()
begin = s.index("<!-- BEGIN generated reference")
begin = s.index("\n", begin) + 1
end = s.index("<!-- END generated reference -->")
open(readme, "w").write(s[:begin] + gen + s[end:])
PY

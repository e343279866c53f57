#!/usr/bin/env bash
# scripts/readme-tables.sh — writes the README's measured tables (the stroke-mask evaluation,
# pattern sources and BTF masks; the cortex operators' figures) from what the code measures: it
# runs the tests that measure them (stroke_mask_eval_test.cpp, stroke_mask_btf_test.cpp,
# cortex_identity_test.cpp, cortex_operators_test.cpp), which then check that the README matches. Also writes
# docs/images/brick-truth.png (the photograph's constructed mask, to check by eye). Needs a
# built tree (scripts/build.sh); takes a few minutes.
#
# --bench: instead, the measured-BTF figures (timings, memory): runs the benchmarks that
# bench/btf_figures.py reads, three times each (a minute; on a quiet machine), and splices the
# medians' table.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
if [ "${1:-}" = "--bench" ]; then
  filter="^($(/usr/bin/python3 "$ROOT/bench/btf_figures.py" --benchmarks | sed 's|/.*||' | sort -u | paste -sd'|'))(/|$)"
  "$ROOT/build/bendrt_bench" --benchmark_filter="$filter" --benchmark_repetitions=3 \
    --benchmark_out="$tmp/bench.json" --benchmark_out_format=json
  /usr/bin/python3 "$ROOT/bench/btf_figures.py" "$tmp/bench.json" "$ROOT/README.md"
  exit 0
fi
# The cases fail their README check while the README is out of date: that is what this fixes.
BENDRT_README_TABLE_DIR="$tmp" "$ROOT/build/bendrt_tests" --gtest_filter='*StrokeMaskEvaluation.*:*PatternSourceEvaluation.*:*StrokeMaskBtf.*:CortexIdentity.*:CortexOperators.*:CortexSpotlight.*' \
  >"$tmp/log" 2>&1 || true
ls "$tmp"/mask-*.md >/dev/null 2>&1 || { cat "$tmp/log" >&2; echo "readme-tables: no rows measured" >&2; exit 1; }
/usr/bin/python3 - "$ROOT/README.md" "$tmp" <<'PY'
import glob, os, sys
readme, tmp = sys.argv[1], sys.argv[2]
text = open(readme).read()
def splice(text, name, prefix, head):
    rows = [open(f).read().strip() for f in sorted(glob.glob(os.path.join(tmp, prefix + "-*.md")))]
    i, j = text.index("<!-- " + name + ":begin"), text.index("<!-- " + name + ":end -->")
    i = text.index("\n", i) + 1
    print(f"readme-tables: {len(rows)} rows of {name}")
    return text[:i] + "\n".join(head + rows) + "\n" + text[j:]
text = splice(text, "mask-evaluation", "mask",
              ["| set | pattern | variant | pushpins IoU / MAE | pushpins' pattern plane | svm | appprop |",
               "|---|---|---|---|---|---|---|"])
text = splice(text, "pattern-sources", "pattern",
              ["| pattern source | lattices found | mean pushpins IoU |", "|---|---|---|"])
text = splice(text, "mask-btf", "btf",
              ["| material | pushpins IoU / MAE | svm | appprop |", "|---|---|---|---|"])
text = splice(text, "cortex-measured", "cortex-measured", ["| target | measured |", "|---|---|"])
open(readme + ".tmp", "w").write(text)
os.replace(readme + ".tmp", readme)
PY
[ -f "$tmp/brick-truth.png" ] && cp "$tmp/brick-truth.png" "$ROOT/docs/images/brick-truth.png"

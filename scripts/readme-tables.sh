#!/usr/bin/env bash
# scripts/readme-tables.sh — writes the README's stroke-mask evaluation table (between the
# mask-evaluation markers) from what the code measures: it runs the evaluation cases of
# tests/stroke_mask_eval_test.cpp, which then check that the README matches them. Also writes
# docs/images/brick-truth.png (the photograph's constructed mask, to check by eye). Needs a
# built tree (scripts/build.sh); takes a few minutes.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The cases fail their README check while the README is out of date: that is what this fixes.
BENDRT_README_TABLE_DIR="$tmp" "$ROOT/build/bendrt_tests" --gtest_filter='*StrokeMaskEvaluation.*' >"$tmp/log" 2>&1 || true
ls "$tmp"/mask-*.md >/dev/null 2>&1 || { cat "$tmp/log" >&2; echo "readme-tables: no rows measured" >&2; exit 1; }
/usr/bin/python3 - "$ROOT/README.md" "$tmp" <<'PY'
import glob, os, sys
readme, tmp = sys.argv[1], sys.argv[2]
rows = [open(f).read().strip() for f in sorted(glob.glob(os.path.join(tmp, "mask-*.md")))]
head = ["| set | pattern | variant | pushpins IoU / MAE | pushpins' pattern plane | svm | appprop |",
        "|---|---|---|---|---|---|---|"]
text = open(readme).read()
b, e = "<!-- mask-evaluation:begin", "<!-- mask-evaluation:end -->"
i, j = text.index(b), text.index(e)
i = text.index("\n", i) + 1
open(readme + ".tmp", "w").write(text[:i] + "\n".join(head + rows) + "\n" + text[j:])
os.replace(readme + ".tmp", readme)
print(f"readme-tables: {len(rows)} rows written to {readme}")
PY
[ -f "$tmp/brick-truth.png" ] && cp "$tmp/brick-truth.png" "$ROOT/docs/images/brick-truth.png"

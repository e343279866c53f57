#!/usr/bin/env bash
# The Slurm test's cluster side (tests/slurm_test.cpp runs it): starts a single-node cluster on
# loopback, submits a 4-frame turntable and a 2x2-tiled frame of DIR/scene.pbrt through
# `bendrt ... --slurm --submit`, waits for every job (bounded), renders the same locally for the
# bit-for-bit comparison, writes DIR/timings.txt and stops every daemon it started.
# Usage: submit_and_wait.sh BENDRT DIR        Exit 0 on success; on failure the daemons' logs.
set -euo pipefail
BENDRT="$1"
DIR="$2"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/cluster.sh"
cluster_install
fail() { echo "slurm test: $*"; cluster_logs; for f in "$DIR"/tt/logs/* "$DIR"/tiled/logs/*; do [ -f "$f" ] && { echo "==== $f"; tail -n 20 "$f"; }; done; exit 1; }
trap cluster_stop EXIT
cluster_start "$DIR/cluster" || fail "the cluster did not start"

t0=$(date +%s.%N)
"$BENDRT" turntable "$DIR/scene.pbrt" -o "$DIR/tt" --frames 4 --seed 5 --slurm --submit --cpus-per-task 1 \
  --video "$DIR/tt/tt.mp4" > "$DIR/tt.jobs" || fail "turntable submission failed: $(cat "$DIR/tt.jobs")"
"$BENDRT" render "$DIR/scene.pbrt" -o "$DIR/tiled/full.exr" --tiles 2x2 --seed 5 --slurm --submit --cpus-per-task 1 \
  > "$DIR/tiles.jobs" || fail "tiles submission failed: $(cat "$DIR/tiles.jobs")"
jobs=$(grep -ho 'job [0-9]*' "$DIR/tt.jobs" "$DIR/tiles.jobs" | awk '{print $2}' | paste -sd, -)
[ -n "$jobs" ] || fail "no job ids in: $(cat "$DIR/tt.jobs" "$DIR/tiles.jobs")"
ttJobs=$(grep -ho 'job [0-9]*' "$DIR/tt.jobs" | awk '{print $2}' | paste -sd, -)
for i in $(seq 1 240); do
  left=$(squeue -h -j "$jobs" 2>/dev/null | wc -l)
  [ "$left" -eq 0 ] && break
  # A dependency that can never be satisfied (a task failed) stays pending forever: fail now.
  if squeue -h -j "$jobs" -o '%r' 2>/dev/null | grep -q DependencyNeverSatisfied; then fail "a task failed (DependencyNeverSatisfied)"; fi
  [ "$i" -eq 240 ] && fail "jobs still queued after 240 s: $(squeue -j "$jobs")"
  if [ -z "${ttDone:-}" ] && [ "$(squeue -h -j "$ttJobs" 2>/dev/null | wc -l)" -eq 0 ]; then ttDone=$(date +%s.%N); fi
  sleep 0.5
done
t1=$(date +%s.%N)
[ -n "${ttDone:-}" ] || ttDone=$t1
[ -f "$DIR/tt/contact_sheet.png" ] || fail "the assemble job wrote no contact sheet"
[ -f "$DIR/tiled/full.exr" ] || fail "the assemble job wrote no tiled/full.exr"

# The same, locally, one after another.
l0=$(date +%s.%N)
"$BENDRT" turntable "$DIR/scene.pbrt" -o "$DIR/local" --frames 4 --seed 5 --threads 1 --quiet
l1=$(date +%s.%N)
"$BENDRT" render "$DIR/scene.pbrt" -o "$DIR/single/full.exr" --seed 5 --quiet
awk -v a="$t0" -v b="$ttDone" -v c="$l0" -v d="$l1" -v e="$t1" 'BEGIN {
  printf "slurm turntable (submit to assembled): %.2f s\n", b - a
  printf "local turntable (4 frames in sequence): %.2f s\n", d - c
  printf "slurm turntable + tiles, all jobs: %.2f s\n", e - a }' > "$DIR/timings.txt"
cat "$DIR/timings.txt"

#!/usr/bin/env bash
# Re-learns the cortex operators the project ships (run after changing the bank, then commit):
#   editops/cortex/identity_operator.json  G_I, embedded in bendrt (edit strengths need it)
#   scenes/cortex/*.json                    the operators the cortex scenes use
# Training data: photographs and textures of Debian's python3-skimage (scripts/setup.sh extracts
# them; the six in HELD_OUT are kept for the tests), and BTFs baked from bendrt matgen leathers.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BENDRT="${BENDRT:-$ROOT/build/bendrt}"
D="$ROOT/.cache/python3-skimage/usr/lib/python3/dist-packages/skimage/data"
TRAIN=(astronaut.png brick.png camera.png chelsea.png coffee.png grass.png gravel.png moon.png
       motorcycle_right.png retina.jpg clock_motion.png color.png horse.png logo.png phantom.png bw_text.png)
# HELD_OUT=(coins.png rocket.jpg hubble_deep_field.jpg motorcycle_left.png ihc.png cell.png)
IMAGES=()
for f in "${TRAIN[@]}"; do IMAGES+=("$D/$f"); done
mkdir -p "$ROOT/scenes/cortex"
"$BENDRT" cortex learn identity -o "$ROOT/editops/cortex/identity_operator.json" --train "${IMAGES[@]}" --quiet

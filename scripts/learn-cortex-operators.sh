#!/usr/bin/env bash
# Re-learns the cortex operators the project ships (run after changing the bank, then commit):
#   scenes/cortex/identity.json   G_I on photographs (tests/cortex_identity_test.cpp: held-out target)
#   scenes/cortex/*.json          the operators the cortex scenes use
# Training data: photographs and textures of Debian's python3-skimage (scripts/setup.sh extracts
# them; the six in HELD_OUT are kept for the tests), and BTFs baked from bendrt matgen leathers.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
BENDRT="${BENDRT:-$ROOT/build/bendrt}"
D="$BENDRT_DATA/python3-skimage/usr/lib/python3/dist-packages/skimage/data"
TRAIN=(astronaut.png brick.png camera.png chelsea.png coffee.png grass.png gravel.png moon.png
       motorcycle_right.png retina.jpg clock_motion.png color.png horse.png logo.png phantom.png bw_text.png)
# HELD_OUT=(coins.png rocket.jpg hubble_deep_field.jpg motorcycle_left.png ihc.png cell.png)
IMAGES=()
for f in "${TRAIN[@]}"; do IMAGES+=("$D/$f"); done
mkdir -p "$ROOT/scenes/cortex"
"$BENDRT" cortex learn identity -o "$ROOT/scenes/cortex/identity.json" --train "${IMAGES[@]}" --quiet \
  --kernel "$ROOT/scenes/cortex/identity-kernel.png"
"$BENDRT" cortex learn edge -o "$ROOT/scenes/cortex/edge.json" --train "${IMAGES[@]}" --quiet \
  --kernel "$ROOT/scenes/cortex/edge-kernel.png"
# Operators act at the texel size they are learned at: roughen for the leather SVBRDF (0.1 mm)
# and for its baked BTF (0.4 mm).
for mm in 0.1 0.4; do
  "$BENDRT" cortex learn bandpass -o "$ROOT/scenes/cortex/roughen-${mm}mm.json" --train "${IMAGES[@]}" --quiet \
    --mm-per-texel "$mm" --bend '"string band" "roughen" "float gain" 2'
done
# Spotlight: the build's leather BTF (matgen seed 1) and two more seeds, baked the same way.
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
BTFS=("$ROOT/build/scenes/assets/leather.btf")
for seed in 2 3; do
  "$BENDRT" matgen leather --quiet --size 256 --seed "$seed" -o "$TMP/leather$seed.exr"
  "$BENDRT" btf bake "$TMP/leather$seed.exr" -o "$TMP/leather$seed.btf" --size 64 --components 40,16,16 --quiet
  BTFS+=("$TMP/leather$seed.btf")
done
for deg in 15 -15; do
  "$BENDRT" cortex learn spotlight -o "$ROOT/scenes/cortex/spotlight$( [ "$deg" -gt 0 ] && echo +)$deg.json" \
    --btf "${BTFS[@]}" --degrees "$deg" --quiet
done

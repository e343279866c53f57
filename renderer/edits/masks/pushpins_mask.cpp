// Mask "pushpins": the thesis' pipeline from strokes (Ch. 3).
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"

namespace bendrt {

namespace {

const char kPushpinsMaskDoc[] = R"(### mask `pushpins`

Alpha from a few strokes on a near-regular SVBRDF or BTF (thesis Ch. 3): texel descriptors →
SVM → the plane that carries the repetition → pushpin → lattice → model tile → optical flow and thin-plate splines → average tile mask →
recombination, boundary texels at their foreground area share. Computed when an `Edit` first
uses it and kept in the mask cache (keyed by the strokes and the material's data), so the next
render reads it. When the material shows no lattice the SVM mask is used, with a warning at
this directive (`bendrt mask pushpins` refuses unless `--fallback svm`), and is not cached.
The same pipeline as `bendrt mask pushpins`, which also writes the intermediate images.

| parameter | default | meaning |
|---|---|---|
| `string texture` | — (required) | an `svbrdf` or `btf` texture defined before the Mask (its current, possibly edited, data) |
| `string strokes` | — (required) | strokes image of the texture's size, relative to the scene: red (R > 200, G < 60, B < 60) foreground, blue (R < 60, G < 60, B > 200) background |
| `integer seed` | 1 | seed of the SVM's folds and sample choice |
| `string pattern` | `auto` | the plane the repetition is found on: `auto` (the one with the strongest periods), `lightness`, `pca`, `svm` or a plane's name (`Rd.R`, `Rs.G`, `ln1p.nu`, `N.X`, `H`, a BTF's `Y.0`, …) |
| `string boundary` | `area-share` | boundary texels unmixed to their area share (Eq. 3.8), or `recombined`: the tile mask's alpha (for parameters that do not mix linearly with coverage) |

```
Mask "threads" "pushpins" "string texture" "mesh" "string strokes" "assets/mesh.strokes.png"
Edit "mesh" "bend" "string band" "roughen" "float gain" 2 "string mask" "threads"
```
)";

MaskImage Create(const MaskCreateContext &ctx) { return CreateStrokeMask(ctx, StrokeMaskMethod::Pushpins); }

}  // namespace

extern const MaskType kPushpinsMask = {"pushpins", kPushpinsMaskDoc, Create, StrokeMaskMethod::Pushpins};

}  // namespace bendrt

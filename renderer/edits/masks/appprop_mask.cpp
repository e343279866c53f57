// Mask "appprop": An & Pellacini's edit propagation on the same descriptors, a baseline.
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"

namespace bendrt {

namespace {

const char kAppPropMaskDoc[] = R"(### mask `appprop`

Alpha by AppProp (An & Pellacini 2008), the thesis' edit-propagation baseline: all-pairs
propagation of the strokes over descriptor affinity, solved through a Nyström approximation
(200 landmarks), rescaled so the foreground strokes get 1 and the background strokes 0.
Parameters as `pushpins` (the seed picks the landmarks); cached the same way.

```
Mask "threads-appprop" "appprop" "string texture" "mesh" "string strokes" "assets/mesh.strokes.png"
```
)";

MaskImage Create(const MaskCreateContext &ctx) { return CreateStrokeMask(ctx, StrokeMaskMethod::AppProp); }

}  // namespace

extern const MaskType kAppPropMask = {"appprop", kAppPropMaskDoc, Create, StrokeMaskMethod::AppProp};

}  // namespace bendrt

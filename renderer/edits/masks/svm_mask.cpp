// Mask "svm": the classification step of pushpins alone (thesis Fig. 3.4), a baseline.
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"

namespace bendrt {

namespace {

const char kSvmMaskDoc[] = R"(### mask `svm`

Alpha = the foreground probability of a libsvm RBF classifier trained on the strokes' texel
descriptors ((C, γ) by 5-fold cross-validated grid search): the first step of `pushpins`
without the lattice, a baseline (thesis Fig. 3.4). Parameters as `pushpins`; cached the same way.

```
Mask "threads-svm" "svm" "string texture" "mesh" "string strokes" "assets/mesh.strokes.png"
```
)";

MaskImage Create(const MaskCreateContext &ctx) { return CreateStrokeMask(ctx, StrokeMaskMethod::Svm); }

}  // namespace

extern const MaskType kSvmMask = {"svm", kSvmMaskDoc, Create, StrokeMaskMethod::Svm};

}  // namespace bendrt

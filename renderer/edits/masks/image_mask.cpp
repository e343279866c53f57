// Mask "image": alpha from an image file.
#include "materials/textures/image.h"
#include "core/file_path.h"
#include "renderer/edits/mask_registry.h"

namespace bendrt {

namespace {

const char kImageMaskDoc[] = R"(### mask `image`

Alpha from the first channel of an image (EXR, PNG or any format OpenImageIO reads; 8- and 16-bit files are
read as stored, 0–255 ↦ 0–1, no sRGB decoding), clamped to [0, 1]. Its size must equal the edited
texture's; row 0 of the file is the texture's row 0 (as the texture's own image file).

| parameter | default | meaning |
|---|---|---|
| `string filename` | — (required) | the image, relative to the scene file |

```
Mask "threads" "image" "string filename" "assets/mesh.mask.png"
Edit "mesh" "bend" "string band" "roughen" "float gain" 2 "string mask" "threads"
```
)";

MaskImage CreateImageMask(const MaskCreateContext &ctx) {
    std::string file = ctx.params.GetOneString("filename", "");
    if (file.empty()) throw UserError(ctx.loc, "image mask: \"filename\" must be given");
    try {
        return ReadMaskFile(ResolveFilePath(ctx.searchDirectory, file));
    } catch (const UserError &e) {
        throw e.At(ctx.params.Find("filename")->loc);
    }
}

}  // namespace

MaskImage ReadMaskFile(const std::string &path) {
    auto img = ReadImageCached(path, ColorEncoding::Linear);
    MaskImage m{img->Width(), img->Height(), std::vector<float>(size_t(img->Width()) * img->Height())};
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x)
            m.alpha[size_t(y) * m.width + x] = std::clamp(img->GetChannel(x, y, 0), 0.f, 1.f);
    return m;
}

extern const MaskType kImageMask = {"image", kImageMaskDoc, CreateImageMask};

}  // namespace bendrt

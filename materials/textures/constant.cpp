// Texture "constant": one value everywhere.
#include <sstream>

#include "materials/textures/texture_registry.h"

namespace bendrt {

const char kConstantTextureDoc[] = R"doc(### texture `constant`
The same value everywhere.

| parameter | type | default | meaning |
|---|---|---|---|
| `value` | float (float textures) or rgb/spectrum | 1 | the value |

    Texture "half" "float" "constant" "float value" 0.5
)doc";

std::string ConstantTexture::ToString() const {
    std::ostringstream s;
    s << "constant [" << value_.r << " " << value_.g << " " << value_.b << "]";
    return s.str();
}

std::shared_ptr<Texture> ConstantTexture::Create(const TextureCreateContext &ctx) {
    if (ctx.isFloat) return std::make_shared<ConstantTexture>(RGB(ctx.params.GetOneFloat("value", 1)));
    const RGB rgb = ctx.params.GetOneRGB("value", RGB(1.f));
    if (auto spectrum = ctx.params.GetOneSpectrum("value")) return std::make_shared<ConstantTexture>(SpectralValue{spectrum, rgb});
    return std::make_shared<ConstantTexture>(rgb, ctx.params.ColorSpace());
}

}  // namespace bendrt

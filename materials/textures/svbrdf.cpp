// Texture "svbrdf": Ashikhmin-Shirley parameter maps from a multi-channel EXR.
#include "materials/svbrdf_exr.h"
#include "materials/textures/svbrdf_texture.h"
#include "materials/textures/texture_registry.h"

namespace bendrt {

const char kSvbrdfTextureDoc[] = R"doc(### texture `svbrdf`
Ashikhmin-Shirley SVBRDF parameter maps (thesis Ch. 2.2.1) from one float EXR with channels
`Rd.R Rd.G Rd.B` (diffuse colour), `Rs.R Rs.G Rs.B` (specular colour), `nu`, `nv` (exponents
along the tangent and the bitangent), optionally `N.X N.Y N.Z` (tangent-space normal, +Z up) and
`H` (height in mm), and a float attribute `mmPerTexel`. Files are validated on load: missing
channels, non-finite values, negative exponents and Rd + Rs > 1 are errors naming the channel and
texel. Looked up bilinearly with wrap; as a colour texture it evaluates to Rd. Use it with the
`svbrdf` material. `bendrt matgen` writes such files.

| parameter | type | default | meaning |
|---|---|---|---|
| `filename` | string | (required) | the EXR, relative to the scene file |

Mapping parameters: `mapping` = `uv` (with `uscale`, `vscale`, `udelta`, `vdelta`), `spherical`,
`cylindrical` or `planar`. As for `imagemap`, t = 0 is the image's bottom row.

    Texture "mesh" "spectrum" "svbrdf" "string filename" "mesh.exr" "float uscale" 4 "float vscale" 4
)doc";

std::shared_ptr<Texture> CreateSvbrdfTexture(const TextureCreateContext &ctx) {
    return CreateMeasuredTexture<SvbrdfTexture>(ctx, [](const std::string &path) { return ReadSvbrdfExrCached(path); });
}

}  // namespace bendrt

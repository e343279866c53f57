// Texture "btf": a UBO2014 BTF file.

#include "materials/textures/btf_texture.h"

#include "core/file_cache.h"
#include "materials/textures/texture_registry.h"

namespace bendrt {

const char kBtfTextureDoc[] = R"doc(### texture `btf`
A bidirectional texture function from a University of Bonn BTF file: DFMF (`!DFMF08FCR`, the
UBO2014 format; colour models 0 and 11) or FMF (`!FMF12FCER`, `!FMF06FCR`, `!FMF06FC`). The value
for light direction l, view v and texel (x, y) is decoded from the file's factors and
interpolated over 3 light × 3 view directions (Delaunay triangulation in parabolic coordinates,
fading to zero between the lowest measured ring and the horizon) and bilinearly over texels with
wrap. Use it with the `btf` material; edits act on its eigen-textures (groups `Y`, `U`, `V`).

| parameter | type | default | meaning |
|---|---|---|---|
| `filename` | string | (required) | the .btf file, relative to the scene file |
| `interpolation` | string | `barycentric` | `barycentric` or `nearest` (the nearest measured directions) |

Mapping parameters as for `imagemap` (t = 0 is the image's bottom row).

    Texture "wool" "spectrum" "btf" "string filename" "wool.btf" "float uscale" 4 "float vscale" 4
)doc";

std::shared_ptr<const DfmfBtf> LoadDfmfBtfCached(const std::string &path, bool nearest) {
    static FileCache<DfmfBtf> cache;
    return cache.Get(path, nearest ? "nearest" : "barycentric", [&] { return DfmfBtf::Load(path, nearest); });
}

std::shared_ptr<Texture> CreateBtfTexture(const TextureCreateContext &ctx) {
    std::string interp = ctx.params.GetOneString("interpolation", "barycentric");
    if (interp != "barycentric" && interp != "nearest")
        throw UserError(ctx.params.Find("interpolation")->loc,
                        "\"interpolation\": \"" + interp + "\" unknown (barycentric, nearest)");
    return CreateMeasuredTexture<BtfTexture>(ctx, [&](const std::string &path) {
        return LoadDfmfBtfCached(path, interp == "nearest");
    });
}

}  // namespace bendrt

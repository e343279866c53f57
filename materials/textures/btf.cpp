// Texture "btf": a UBO2014 BTF file.
#include <map>
#include <mutex>

#include "materials/textures/btf_texture.h"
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

std::shared_ptr<Texture> CreateBtfTexture(const TextureCreateContext &ctx) {
    if (ctx.isFloat) throw UserError(ctx.loc, "btf: the texture must be declared \"spectrum\"");
    std::string filename = ctx.params.GetOneString("filename", "");
    if (filename.empty()) throw UserError(ctx.loc, "\"filename\" must be specified for btf texture");
    std::string interp = ctx.params.GetOneString("interpolation", "barycentric");
    if (interp != "barycentric" && interp != "nearest")
        throw UserError(ctx.params.Find("interpolation")->loc,
                        "\"interpolation\": \"" + interp + "\" unknown (barycentric, nearest)");
    auto mapping = TextureMapping2D::Create(ctx.params, ctx.renderFromTexture, ctx.loc);
    std::string path = ResolveFilePath(ctx.searchDirectory, filename);
    // Measured data is cached by file (and interpolation mode): a scene may name it many times.
    static std::mutex mutex;
    static std::map<std::pair<std::string, bool>, std::shared_ptr<const DfmfBtf>> cache;
    std::shared_ptr<const DfmfBtf> btf;
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find({path, interp == "nearest"});
        if (it != cache.end()) btf = it->second;
    }
    if (!btf) {
        try {
            btf = DfmfBtf::Load(path, interp == "nearest");
        } catch (const UserError &e) {
            throw UserError(ctx.loc, e.what());
        } catch (const std::invalid_argument &e) {
            throw UserError(ctx.loc, path + ": " + e.what());
        }
        std::lock_guard<std::mutex> lock(mutex);
        cache[{path, interp == "nearest"}] = btf;
    }
    return std::make_shared<BtfTexture>(mapping, btf, filename);
}

}  // namespace bendrt

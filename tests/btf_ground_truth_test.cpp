// Ground truth for the whole BTF path (bake, file format, interpolation, radiometry): a flat
// quad with the baked BTF against the displaced height-field mesh (exported by the baker) with
// the SVBRDF itself, under the same distant light, seen by the same orthographic camera, direct
// light only. The 8 x 8 pixels are the central 8 x 8 texels (a BTF texel holds the texel's
// average; so does a pixel). Relative RMSE <= 5% at measured light/view pairs, <= 10% between
// them after a 3 x 3 box blur.
#include <gtest/gtest.h>

#include <sstream>

#include "materials/btf/dome1_sampling.h"
#include "materials/svbrdf_exr.h"
#include "renderer/bake/btf_baker.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

constexpr int kTexels = 16;
constexpr float kMm = 0.5f;  // per texel of the maps (16 texels = 8 mm)

void WriteMaps(const std::string &path) {
    TextureStack s(kTexels, kTexels, kMm);
    auto plane = [&](auto f) {
        std::vector<float> p(kTexels * kTexels);
        for (int y = 0; y < kTexels; ++y)
            for (int x = 0; x < kTexels; ++x) p[y * kTexels + x] = f(x, y);
        return p;
    };
    s.AddPlane("Rd.R", plane([](int x, int) { return 0.3f + 0.02f * x; }));
    s.AddPlane("Rd.G", plane([](int, int y) { return 0.3f + 0.02f * y; }));
    s.AddPlane("Rd.B", plane([](int, int) { return 0.3f; }));
    for (const char *c : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(c, plane([](int, int) { return 0.05f; }));
    s.AddPlane("nu", plane([](int, int) { return 10.f; }));
    s.AddPlane("nv", plane([](int, int) { return 10.f; }));
    // Smooth bumps (no normal map: the mesh carries the relief).
    s.AddPlane("H", plane([](int x, int y) {
        return float(0.4 * (1 + std::cos(2 * M_PI * x / 8.0) * std::cos(2 * M_PI * y / 8.0)));
    }));
    WriteSvbrdfExr(path, SvbrdfMaps(std::move(s)));
}

std::string Camera(const Vector3f &v, const Vector3f &l) {
    const float c = kTexels * kMm / 2;  // the tile's centre
    Vector3f up = std::abs(v.y) > 0.9f ? Vector3f(1, 0, 0) : Vector3f(0, 1, 0);
    std::ostringstream s;
    s << "LookAt " << c + 20 * v.x << " " << c + 20 * v.y << " " << 20 * v.z << "  " << c << " " << c << " 0  "
      << up.x << " " << up.y << " " << up.z << "\n"
      << "Camera \"orthographic\" \"float screenwindow\" [-2 2 -2 2]\n"
      << "Sampler \"zsobol\" \"integer pixelsamples\" 64\nIntegrator \"path\" \"integer maxdepth\" 1\n"
      << "PixelFilter \"box\"\nFilm \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8\nWorldBegin\n"
      << "LightSource \"distant\" \"point3 from\" [" << l.x << " " << l.y << " " << l.z << "] \"point3 to\" [0 0 0] "
      << "\"rgb L\" [1 1 1]\n";
    return s.str();
}

std::vector<RGB> Blur(const test::RenderedImage &img) {
    std::vector<RGB> out(img.pixels.size());
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            RGB s(0.f);
            int n = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= img.width || yy >= img.height) continue;
                    s += img.pixels[size_t(yy) * img.width + xx];
                    ++n;
                }
            out[size_t(y) * img.width + x] = s / float(n);
        }
    return out;
}

double RelativeRmse(const std::vector<RGB> &a, const std::vector<RGB> &b) {
    double e = 0, r = 0;
    for (size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            e += Sqr(double(a[i][c]) - b[i][c]);
            r += Sqr(double(b[i][c]));
        }
    return std::sqrt(e / std::max(r, 1e-20));
}

TEST(BtfGroundTruth, BakedQuadMatchesTheDisplacedMesh) {
    std::string dir = test::TempDir("btf-truth");
    WriteMaps(dir + "/m.exr");
    auto maps = ReadSvbrdfExr(dir + "/m.exr");
    BakeOptions o;
    o.size = kTexels;
    o.spp = 16;  // texel averages as good as the 64-spp pixels they are compared with
    o.components[0] = o.components[1] = o.components[2] = kTexels * kTexels;  // no truncation
    o.exportMesh = dir + "/tile.ply";
    WriteDfmfFile(dir + "/b.btf", BakeBtf(*maps, o).btf);
    const float P = kTexels * kMm;
    std::ostringstream quad, mesh;
    quad << "Texture \"b\" \"spectrum\" \"btf\" \"string filename\" \"b.btf\"\nMaterial \"btf\" \"texture btf\" \"b\"\n"
         << "Shape \"trianglemesh\" \"integer indices\" [0 1 2 0 2 3] \"point3 P\" [" << -P << " " << -P << " 0  " << 2 * P
         << " " << -P << " 0  " << 2 * P << " " << 2 * P << " 0  " << -P << " " << 2 * P << " 0] "
         << "\"point2 uv\" [-1 2  2 2  2 -1  -1 -1]\n";
    // Textures put t = 0 at the image's bottom row: position y shows row y when t = 1 - y/P,
    // on the quad as on the baker's exported mesh.
    mesh << "Texture \"m\" \"spectrum\" \"svbrdf\" \"string filename\" \"m.exr\"\nMaterial \"svbrdf\" \"texture svbrdf\" \"m\"\n"
         << "ObjectBegin \"tile\"\nShape \"plymesh\" \"string filename\" \"tile.ply\"\nObjectEnd\n";
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            mesh << "AttributeBegin\nTranslate " << dx * P << " " << dy * P << " 0\nObjectInstance \"tile\"\nAttributeEnd\n";
    auto dirs = Dome1Directions();
    auto D = [&](int i) { return SphericalDirection(std::sin(dirs[i].theta), std::cos(dirs[i].theta), dirs[i].phi); };
    struct Case { Vector3f l, v; double tolerance; bool blur; };
    std::vector<Case> cases = {{D(0), D(0), 0.05, false}, {D(40), D(0), 0.05, false}, {D(22), D(8), 0.05, false},
                               {D(0), D(31), 0.05, false},
                               // between the measured directions
                               {SphericalDirection(std::sin(0.6f), std::cos(0.6f), 0.9f), SphericalDirection(std::sin(0.3f), std::cos(0.3f), 2.2f), 0.10, true}};
    for (const auto &c : cases) {
        test::CaptureDiagnostics quiet;
        auto a = test::RenderSceneText(Camera(c.v, c.l) + quad.str(), 2, 0, dir);
        auto b = test::RenderSceneText(Camera(c.v, c.l) + mesh.str(), 2, 0, dir);
        double e = c.blur ? RelativeRmse(Blur(a), Blur(b)) : RelativeRmse(a.pixels, b.pixels);
        EXPECT_LE(e, c.tolerance) << "light (" << c.l.x << "," << c.l.y << "," << c.l.z << ") view (" << c.v.x << ","
                                  << c.v.y << "," << c.v.z << ")";
    }
}

}  // namespace
}  // namespace bendrt

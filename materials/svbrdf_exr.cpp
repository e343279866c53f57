#include "materials/svbrdf_exr.h"


#include "core/file_cache.h"
#include "core/error.h"
#include "core/file_path.h"
#include "core/image_file.h"

namespace bendrt {

std::shared_ptr<SvbrdfMaps> ReadSvbrdfExr(const std::string &path) {
    ImageFile img = ReadImageFileAs(path, "SVBRDF EXR");
    if (img.stored != StoredPixels::Float && img.stored != StoredPixels::Half)
        throw UserError(path + ": SVBRDF channels must be float or half");
    const float mm = img.Float("mmPerTexel", 0.f);
    if (mm == 0) Warning(path + ": no \"mmPerTexel\" attribute: the physical texel size is unknown");
    else if (!(mm > 0)) throw UserError(path + ": attribute \"mmPerTexel\" must be positive");
    TextureStack stack(img.width, img.height, mm);
    const size_t n = size_t(img.width) * img.height;
    const std::vector<float> &pixels = img.pixels;
    for (int c = 0; c < img.channels; ++c) {
        std::vector<float> plane(n);
        for (size_t i = 0; i < n; ++i) plane[i] = pixels[i * img.channels + c];
        std::string name = c < int(img.channelNames.size()) ? img.channelNames[c] : "channel" + std::to_string(c);
        if (stack.FindPlane(name) >= 0) throw UserError(path + ": channel \"" + name + "\" appears twice");
        stack.AddPlane(name, std::move(plane));
    }
    try {
        return std::make_shared<SvbrdfMaps>(std::move(stack));
    } catch (const std::invalid_argument &e) {
        throw UserError(path + ": " + e.what());
    }
}

std::shared_ptr<const SvbrdfMaps> ReadSvbrdfExrCached(const std::string &path) {
    static FileCache<SvbrdfMaps> cache;
    return cache.Get(path, "", [&] { return ReadSvbrdfExr(path); });
}

void WriteSvbrdfExr(const std::string &path, const SvbrdfMaps &maps) {
    const TextureStack &s = maps.Stack();
    int nc = s.NumPlanes();
    size_t n = s.PlaneSize();
    std::vector<float> pixels(n * nc);
    for (int c = 0; c < nc; ++c) {
        auto plane = s.Plane(c);
        for (size_t i = 0; i < n; ++i) pixels[i * nc + c] = plane[i];
    }
    ImageFile img;
    img.width = s.Width();
    img.height = s.Height();
    img.channels = nc;
    for (int c = 0; c < nc; ++c) img.channelNames.push_back(s.PlaneName(c));
    img.pixels = std::move(pixels);
    img.floats["mmPerTexel"] = s.MmPerTexel();
    WriteImageFile(path, img);  // EXR, zip-compressed, no time stamp: the same maps give the same bytes
}

}  // namespace bendrt

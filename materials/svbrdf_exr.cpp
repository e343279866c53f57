#include "materials/svbrdf_exr.h"

#include <OpenImageIO/imageio.h>
#include <map>
#include <mutex>

#include "renderer/core/error.h"
#include "renderer/core/file_path.h"

namespace bendrt {

std::shared_ptr<SvbrdfMaps> ReadSvbrdfExr(const std::string &path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw UserError(path + ": cannot read SVBRDF EXR: " + OIIO::geterror());
    const OIIO::ImageSpec &spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0) throw UserError(path + ": SVBRDF has no texels");
    if (spec.format.basetype != OIIO::TypeDesc::FLOAT && spec.format.basetype != OIIO::TypeDesc::HALF)
        throw UserError(path + ": SVBRDF channels must be float or half, not " + std::string(spec.format.c_str()));
    std::vector<float> pixels(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw UserError(path + ": cannot read SVBRDF EXR: " + in->geterror());
    float mm = spec.get_float_attribute("mmPerTexel", 0.f);
    if (mm == 0) Warning(path + ": no \"mmPerTexel\" attribute: the physical texel size is unknown");
    else if (!(mm > 0)) throw UserError(path + ": attribute \"mmPerTexel\" must be positive");
    TextureStack stack(spec.width, spec.height, mm);
    size_t n = size_t(spec.width) * spec.height;
    for (int c = 0; c < spec.nchannels; ++c) {
        std::vector<float> plane(n);
        for (size_t i = 0; i < n; ++i) plane[i] = pixels[i * spec.nchannels + c];
        std::string name = c < int(spec.channelnames.size()) ? spec.channelnames[c] : "channel" + std::to_string(c);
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
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const SvbrdfMaps>> cache;
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (auto it = cache.find(path); it != cache.end()) return it->second;
    }
    auto maps = ReadSvbrdfExr(path);
    std::lock_guard<std::mutex> lock(mutex);
    cache[path] = maps;
    return maps;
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
    WriteAtomically(path, [&](const std::string &tmp) {
        auto out = OIIO::ImageOutput::create(path);
        if (!out) throw UserError(path + ": cannot write EXR: " + OIIO::geterror());
        OIIO::ImageSpec spec(s.Width(), s.Height(), nc, OIIO::TypeDesc::FLOAT);
        spec.channelnames.clear();
        for (int c = 0; c < nc; ++c) spec.channelnames.push_back(s.PlaneName(c));
        spec.attribute("mmPerTexel", s.MmPerTexel());
        spec.attribute("compression", "zip");
        // OpenImageIO stamps the current time unless DateTime is given: data files carry none,
        // so that the same maps always give the same bytes.
        spec.attribute("DateTime", "");
        if (!out->open(tmp, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close())
            throw UserError(path + ": cannot write EXR: " + out->geterror());
    });
}

}  // namespace bendrt

// EXR through OpenEXR: scanline or tiled (first level), any data window; written as float,
// zip-compressed, with string and float attributes.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <exception>
#include <map>

#include "core/error.h"
#include "core/image_file.h"

namespace bendrt {

namespace {

bool EqualsIgnoringCase(const std::string &a, const char *b) {
    return a.size() == std::strlen(b) &&
           std::equal(a.begin(), a.end(), b, [](char x, char y) { return std::tolower(x) == std::tolower(y); });
}

// Within a layer: colour, then vector and luminance components, alpha, depth, the rest.
// `vectorZ`: the layer also has X and Y, and Z is their third component (before alpha), as
// OpenImageIO orders them; alone, Z is depth (after alpha).
int SpecialRank(const std::string &channel, bool vectorZ) {
    static const std::pair<const char *, int> kRanks[] = {
        {"R", 0},    {"Red", 0},  {"G", 1},  {"Green", 1}, {"B", 2},  {"Blue", 2}, {"X", 3},      {"Y", 4},
        {"real", 6}, {"imag", 7}, {"A", 8},  {"Alpha", 8}, {"AR", 9}, {"RA", 9},   {"AG", 10},    {"GA", 10},
        {"AB", 11},  {"BA", 11},  {"Z", 12}, {"Depth", 13}, {"Zback", 14}};
    if (vectorZ && EqualsIgnoringCase(channel, "Z")) return 5;
    for (const auto &[name, rank] : kRanks)
        if (EqualsIgnoringCase(channel, name)) return rank;
    return 1000;
}

// Attributes every EXR header has; not carried as user attributes.
bool IsStructural(const std::string &name) {
    static const char *kNames[] = {"channels", "compression", "dataWindow", "displayWindow", "lineOrder",
                                   "pixelAspectRatio", "screenWindowCenter", "screenWindowWidth", "tiles", "type",
                                   "name", "version", "chunkCount"};
    return std::any_of(std::begin(kNames), std::end(kNames), [&](const char *n) { return name == n; });
}

}  // namespace

std::vector<int> ExrChannelOrder(const std::vector<std::string> &names) {
    std::vector<int> order(names.size());
    for (size_t i = 0; i < names.size(); ++i) order[i] = int(i);
    auto split = [](const std::string &n) {
        const size_t dot = n.rfind('.');
        return dot == std::string::npos ? std::make_pair(std::string(), n) : std::make_pair(n.substr(0, dot), n.substr(dot + 1));
    };
    std::map<std::string, int> xy;  // per layer: has X (1) and Y (2)
    for (const auto &n : names) {
        auto [layer, c] = split(n);
        if (EqualsIgnoringCase(c, "X")) xy[layer] |= 1;
        if (EqualsIgnoringCase(c, "Y")) xy[layer] |= 2;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        auto [la, ca] = split(names[size_t(a)]);
        auto [lb, cb] = split(names[size_t(b)]);
        if (la != lb) return la < lb;
        const bool vectorZ = xy[la] == 3;
        const int ra = SpecialRank(ca, vectorZ), rb = SpecialRank(cb, vectorZ);
        if (ra != rb) return ra < rb;
        return ca < cb;
    });
    return order;
}

ImageFile ReadExrFile(const std::string &path) {
    try {
        Imf::InputFile in(path.c_str());
        const Imf::Header &h = in.header();
        const Imath::Box2i dw = h.dataWindow(), disp = h.displayWindow();
        ImageFile img;
        img.width = dw.max.x - dw.min.x + 1;
        img.height = dw.max.y - dw.min.y + 1;
        if (img.width <= 0 || img.height <= 0) throw UserError(path + ": cannot read image: empty data window");
        img.x = dw.min.x - disp.min.x;
        img.y = dw.min.y - disp.min.y;
        img.fullWidth = disp.max.x - disp.min.x + 1;
        img.fullHeight = disp.max.y - disp.min.y + 1;
        std::vector<std::string> names;
        bool anyFloat = false, allHalf = true;
        for (auto c = h.channels().begin(); c != h.channels().end(); ++c) {
            names.push_back(c.name());
            anyFloat |= c.channel().type == Imf::FLOAT;
            allHalf &= c.channel().type == Imf::HALF;
            if (c.channel().xSampling != 1 || c.channel().ySampling != 1)
                throw UserError(path + ": cannot read image: channel \"" + c.name() + "\" is subsampled");
        }
        if (names.empty()) throw UserError(path + ": cannot read image: no channels");
        img.stored = anyFloat ? StoredPixels::Float : allHalf ? StoredPixels::Half : StoredPixels::Other;
        for (int i : ExrChannelOrder(names)) img.channelNames.push_back(names[size_t(i)]);
        img.channels = int(names.size());
        img.pixels.assign(size_t(img.width) * img.height * img.channels, 0.f);
        const size_t xs = sizeof(float) * img.channels, ys = xs * img.width;
        char *base = reinterpret_cast<char *>(img.pixels.data()) - ptrdiff_t(dw.min.x) * ptrdiff_t(xs) -
                     ptrdiff_t(dw.min.y) * ptrdiff_t(ys);
        Imf::FrameBuffer fb;
        for (int c = 0; c < img.channels; ++c)
            fb.insert(img.channelNames[size_t(c)], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
        in.setFrameBuffer(fb);
        in.readPixels(dw.min.y, dw.max.y);
        for (auto a = h.begin(); a != h.end(); ++a) {
            const std::string name = a.name();
            if (IsStructural(name)) continue;
            if (auto *s = dynamic_cast<const Imf::StringAttribute *>(&a.attribute())) img.strings[name] = s->value();
            else if (auto *f = dynamic_cast<const Imf::FloatAttribute *>(&a.attribute())) img.floats[name] = f->value();
            else if (auto *d = dynamic_cast<const Imf::DoubleAttribute *>(&a.attribute())) img.floats[name] = float(d->value());
            else if (auto *i = dynamic_cast<const Imf::IntAttribute *>(&a.attribute())) img.floats[name] = float(i->value());
        }
        if (Imf::hasChromaticities(h)) {
            const Imf::Chromaticities &c = Imf::chromaticities(h);
            img.chromaticities = std::array<float, 8>{c.red.x, c.red.y, c.green.x, c.green.y,
                                                      c.blue.x, c.blue.y, c.white.x, c.white.y};
        }
        return img;
    } catch (const UserError &) {
        throw;
    } catch (const std::exception &e) {
        throw UserError(path + ": cannot read image: " + e.what());
    }
}

void WriteExrFile(const std::string &path, const ImageFile &img) {
    const int fw = img.fullWidth > 0 ? img.fullWidth : img.width, fh = img.fullHeight > 0 ? img.fullHeight : img.height;
    std::vector<std::string> names = img.channelNames;
    if (names.empty()) {
        static const char *kDefault[4][4] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
        for (int c = 0; c < img.channels; ++c)
            names.push_back(img.channels <= 4 ? kDefault[img.channels - 1][c] : "channel" + std::to_string(c));
    }
    try {
        Imf::Header h(Imath::Box2i({0, 0}, {fw - 1, fh - 1}),
                      Imath::Box2i({img.x, img.y}, {img.x + img.width - 1, img.y + img.height - 1}));
        h.compression() = Imf::ZIP_COMPRESSION;
        for (const auto &n : names) h.channels().insert(n, Imf::Channel(Imf::FLOAT));
        for (const auto &[k, v] : img.strings) h.insert(k, Imf::StringAttribute(v));
        for (const auto &[k, v] : img.floats) h.insert(k, Imf::FloatAttribute(v));
        if (const auto &c = img.chromaticities)
            Imf::addChromaticities(h, Imf::Chromaticities({(*c)[0], (*c)[1]}, {(*c)[2], (*c)[3]}, {(*c)[4], (*c)[5]},
                                                          {(*c)[6], (*c)[7]}));
        const size_t xs = sizeof(float) * img.channels, ys = xs * img.width;
        const char *base = reinterpret_cast<const char *>(img.pixels.data()) - ptrdiff_t(img.x) * ptrdiff_t(xs) -
                           ptrdiff_t(img.y) * ptrdiff_t(ys);
        Imf::FrameBuffer fb;
        for (int c = 0; c < img.channels; ++c)
            fb.insert(names[size_t(c)], Imf::Slice(Imf::FLOAT, const_cast<char *>(base) + c * sizeof(float), xs, ys));
        Imf::OutputFile out(path.c_str(), h);
        out.setFrameBuffer(fb);
        out.writePixels(img.height);
    } catch (const std::exception &e) {
        throw UserError(path + ": cannot write image: " + e.what());
    }
}

}  // namespace bendrt

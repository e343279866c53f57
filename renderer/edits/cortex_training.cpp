#include "renderer/edits/cortex_training.h"


#include <cmath>
#include <numbers>

#include "core/luma.h"
#include "materials/btf/dfmf_btf.h"
#include "core/error.h"
#include "core/image_file.h"
#include "renderer/edits/scene_edit_params.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/scene/parser.h"

namespace bendrt {

std::vector<float> ReadTrainingTexture(const std::string &path, int size) {
    ImageFile img = ReadImageFileAs(path, "the training image");
    const int w = img.width, h = img.height, nc = img.channels;
    const std::vector<float> &px = img.pixels;
    const int f = std::max(1, std::min(w, h) / size);
    const int sw = w / f, sh = h / f;
    if (sw < size || sh < size)
        throw UserError(path + ": " + std::to_string(w) + "x" + std::to_string(h) + " is smaller than the " +
                        std::to_string(size) + "x" + std::to_string(size) + " training textures");
    std::vector<double> y(size_t(sw) * sh, 0.0);
    for (int j = 0; j < sh * f; ++j)
        for (int i = 0; i < sw * f; ++i) {
            const float *p = &px[(size_t(j) * w + i) * nc];
            double lum = nc >= 3 ? Bt601Luma<double>(p[0], p[1], p[2]) : p[0];
            y[size_t(j / f) * sw + i / f] += lum / (f * f);
        }
    std::vector<float> out(size_t(size) * size);
    const int x0 = (sw - size) / 2, y0 = (sh - size) / 2;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) out[size_t(j) * size + i] = float(y[size_t(j + y0) * sw + i + x0]);
    for (float v : out)
        if (!std::isfinite(v)) throw UserError(path + ": the image holds values that are not finite");
    return out;
}

double RetinaMmPerTexel() { return MmPerTexel(GaborBank::kRetinaTexelsPerDegree); }

CortexTrainingSet ImageTrainingSet(const std::vector<std::string> &images, int size, const TextureEdit &edit,
                                   double mmPerTexel) {
    CortexTrainingSet set;
    set.rows = set.cols = size;
    set.texelsPerDegree = TexelsPerDegree(mmPerTexel > 0 ? mmPerTexel : RetinaMmPerTexel());
    for (size_t i = 0; i < images.size(); ++i) {
        CortexPair p;
        p.label = images[i];
        p.source = ReadTrainingTexture(images[i], size);
        p.target = p.source;
        edit(p.target, size, int(i));
        set.pairs.push_back(std::move(p));
    }
    return set;
}

TextureEdit OperatorEdit(const std::string &opName, const std::string &text, double mmPerTexel) {
    const std::string where = "<" + opName + " parameters>";
    FileLoc loc{InternFilename(where), 1, 1};
    const EditOperator *op = &EditOperatorRegistry().Get(opName, loc);
    auto params = std::make_shared<ParameterDictionary>(ParseParameterList(text, where));
    SceneEditParams p(*params, loc);
    std::shared_ptr<const EditOpSettings> settings = op->parse(p);
    params->ReportUnused();
    const float mm = float(mmPerTexel > 0 ? mmPerTexel : RetinaMmPerTexel());
    return [op, settings, params, loc, mm](std::vector<float> &plane, int size, int) {
        EditPlanes planes;
        planes.planes = {std::span<float>(plane)};
        planes.rows = planes.cols = size;
        planes.mmPerTexel = mm;
        try {
            op->apply(planes, *settings);
        } catch (const EditParamError &e) {
            throw UserError(SceneEditParams(*params, loc).LocOf(e.Param()), e.what());
        }
    };
}

CortexTrainingSet SpotlightTrainingSet(const std::vector<std::string> &btfs, double degrees) {
    CortexTrainingSet set;
    auto dir = [](double theta, double phi) {
        double t = theta * std::numbers::pi / 180, p = phi * std::numbers::pi / 180;
        return Vector3f(float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)), float(std::cos(t)));
    };
    const Vector3f zenith(0, 0, 1);
    for (const std::string &path : btfs) {
        const std::shared_ptr<DfmfBtf> loaded = DfmfBtf::Load(path);
        const DfmfBtf &btf = *loaded;
        if (set.pairs.empty()) {
            set.rows = btf.Height(), set.cols = btf.Width();
            set.texelsPerDegree = TexelsPerDegree(btf.MmPerTexel());
        } else if (btf.Width() != set.cols || btf.Height() != set.rows) {
            throw UserError(path + ": " + std::to_string(btf.Width()) + "x" + std::to_string(btf.Height()) +
                            " texels, the first BTF has " + std::to_string(set.cols) + "x" + std::to_string(set.rows) +
                            " (all training BTFs must have one size)");
        }
        auto lnY = [](const std::vector<RGB> &s) {
            std::vector<float> y(s.size());
            for (size_t i = 0; i < s.size(); ++i)
                y[i] = std::log(float(Bt601Luma<double>(s[i].r, s[i].g, s[i].b)) + 1e-5f);
            return y;
        };
        CortexPair p;
        p.label = path;
        p.source = lnY(btf.Slice(dir(30, 0), zenith));
        p.target = lnY(btf.Slice(dir(30, degrees), zenith));
        set.pairs.push_back(std::move(p));
    }
    return set;
}

}  // namespace bendrt

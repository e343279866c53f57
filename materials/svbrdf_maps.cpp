#include "materials/svbrdf_maps.h"

#include <cmath>
#include <stdexcept>

namespace bendrt {

SvbrdfMaps::SvbrdfMaps(TextureStack stack) : stack_(std::move(stack)) {
    for (int i = 0; i < 8; ++i) {
        required_[i] = stack_.FindPlane(kRequired[i]);
        if (required_[i] < 0) throw std::invalid_argument(std::string("missing channel \"") + kRequired[i] + "\"");
    }
    int nFound = 0;
    for (int i = 0; i < 3; ++i) nFound += (normal_[i] = stack_.FindPlane(kNormal[i])) >= 0;
    if (nFound != 0 && nFound != 3)
        throw std::invalid_argument("normal map needs all of \"N.X\", \"N.Y\", \"N.Z\"");
    height_ = stack_.FindPlane(kHeight);
    ParametersChanged();
}

static std::string At(int x, int y) { return " at texel (" + std::to_string(x) + ", " + std::to_string(y) + ")"; }

void SvbrdfMaps::ParametersChanged() {
    const int w = Width();
    for (int p = 0; p < stack_.NumPlanes(); ++p) {
        auto plane = stack_.Plane(p);
        for (size_t i = 0; i < plane.size(); ++i)
            if (!std::isfinite(plane[i]))
                throw std::invalid_argument("channel \"" + stack_.PlaneName(p) + "\": non-finite value" +
                                            At(int(i % w), int(i / w)));
    }
    for (int k : {6, 7}) {
        auto plane = stack_.Plane(required_[k]);
        for (size_t i = 0; i < plane.size(); ++i)
            if (plane[i] < 0)
                throw std::invalid_argument(std::string("channel \"") + kRequired[k] + "\": negative exponent " +
                                            std::to_string(plane[i]) + At(int(i % w), int(i / w)));
    }
    for (int c = 0; c < 3; ++c) {
        auto rd = stack_.Plane(required_[c]), rs = stack_.Plane(required_[3 + c]);
        for (size_t i = 0; i < rd.size(); ++i) {
            if (rd[i] < 0 || rs[i] < 0)
                throw std::invalid_argument(std::string("channel \"") + (rd[i] < 0 ? kRequired[c] : kRequired[3 + c]) +
                                            "\": negative reflectance" + At(int(i % w), int(i / w)));
            if (rd[i] + rs[i] > 1 + 1e-6f)
                throw std::invalid_argument(std::string("channels \"") + kRequired[c] + "\" + \"" + kRequired[3 + c] +
                                            "\" exceed 1 (" + std::to_string(rd[i] + rs[i]) + ")" +
                                            At(int(i % w), int(i / w)));
        }
    }
    if (HasNormalMap()) {
        auto nz = stack_.Plane(normal_[2]);
        for (size_t i = 0; i < nz.size(); ++i)
            if (!(nz[i] > 0))
                throw std::invalid_argument("channel \"N.Z\": the normal must point above the surface (N.Z > 0)" +
                                            At(int(i % w), int(i / w)));
    }
    // Lobe selection for sampling: the specular lobe in proportion to its share of the
    // reflectance, kept within [0.1, 0.9] so neither lobe is starved.
    packed_.resize(stack_.PlaneSize());
    for (size_t i = 0; i < packed_.size(); ++i) {
        AsParameters &a = packed_[i];
        float rs = 0, rd = 0;
        for (int c = 0; c < 3; ++c) {
            a.Rd[c] = stack_.Plane(required_[c])[i];
            a.Rs[c] = stack_.Plane(required_[3 + c])[i];
            rs += a.Rs[c];
            rd += a.Rd[c] * (1 - a.Rs[c]);
        }
        a.nu = stack_.Plane(required_[6])[i];
        a.nv = stack_.Plane(required_[7])[i];
        a.N = HasNormalMap() ? Normalize(Vector3f(stack_.Plane(normal_[0])[i], stack_.Plane(normal_[1])[i],
                                                  stack_.Plane(normal_[2])[i]))
                             : Vector3f(0, 0, 1);
        a.specularWeight = std::clamp(rs + rd > 0 ? rs / (rs + rd) : 0.5f, 0.1f, 0.9f);
    }
}

AsParameters SvbrdfMaps::Texel(int x, int y) const { return packed_[size_t(y) * Width() + x]; }

AsParameters SvbrdfMaps::Lookup(Point2f st) const {
    const int w = Width(), h = Height();
    float x = st.x * w - 0.5f, y = st.y * h - 0.5f;
    float fx0 = std::floor(x), fy0 = std::floor(y);
    float fx = x - fx0, fy = y - fy0;
    auto wrap = [](long v, int n) { return int(((v % n) + n) % n); };
    int x0 = wrap(long(fx0), w), x1 = wrap(long(fx0) + 1, w), y0 = wrap(long(fy0), h), y1 = wrap(long(fy0) + 1, h);
    const AsParameters *t[4] = {&packed_[size_t(y0) * w + x0], &packed_[size_t(y0) * w + x1],
                                &packed_[size_t(y1) * w + x0], &packed_[size_t(y1) * w + x1]};
    float wt[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    AsParameters a;
    a.Rd = a.Rs = RGB(0.f);
    a.nu = a.nv = a.specularWeight = 0;
    Vector3f n(0, 0, 0);
    for (int k = 0; k < 4; ++k) {
        a.Rd += t[k]->Rd * wt[k];
        a.Rs += t[k]->Rs * wt[k];
        a.nu += t[k]->nu * wt[k];
        a.nv += t[k]->nv * wt[k];
        a.specularWeight += t[k]->specularWeight * wt[k];
        n += t[k]->N * wt[k];
    }
    a.N = LengthSquared(n) > 0 ? Normalize(n) : Vector3f(0, 0, 1);
    return a;
}

}  // namespace bendrt

#include "materials/measured/measured_brdf.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "materials/measured/tensor_file.h"
#include "core/file_cache.h"
#include "core/error.h"
#include "core/spectrum.h"

namespace bendrt {

namespace {
std::string Shape(const TensorFile::Field &f) {
    std::string s = "[";
    for (size_t i = 0; i < f.shape.size(); ++i) s += (i ? ", " : "") + std::to_string(f.shape[i]);
    return s + "]";
}

// Float32 field with `ndim` dimensions, every value finite.
std::vector<float> FiniteFloats(const TensorFile &tf, const std::string &name, size_t ndim) {
    std::vector<float> v = tf.Floats(name, ndim);
    for (size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) tf.Fail(name, "has a non-finite value at element " + std::to_string(i));
    return v;
}

void ExpectShape(const TensorFile &tf, const std::string &name, std::initializer_list<uint64_t> expected) {
    const TensorFile::Field &f = tf.Get(name);
    std::vector<uint64_t> want(expected);
    if (f.shape != want) {
        std::string w = "[";
        for (size_t i = 0; i < want.size(); ++i) w += (i ? ", " : "") + std::to_string(want[i]);
        tf.Fail(name, "has shape " + Shape(f) + ", " + w + "] expected");
    }
}

// Builds a warp, reporting its inconsistencies (sizes, unsorted parameter grids) on the field.
PiecewiseLinear2D Warp(const TensorFile &tf, const std::string &name, std::span<const float> data, uint64_t nx,
                       uint64_t ny, std::vector<std::vector<float>> params, bool normalize) {
    try {
        return PiecewiseLinear2D(data, int(nx), int(ny), std::move(params), normalize, normalize);
    } catch (const std::invalid_argument &e) {
        tf.Fail(name, e.what());
    }
}

// The RGB of each wavelength sample's hat function: projecting a sampled spectrum to RGB is
// linear in its values, so these weights turn any sampled spectrum into RGB with a dot product.
std::vector<RGB> SpectralWeights(const TensorFile &tf, const std::vector<float> &lambda) {
    for (size_t i = 1; i < lambda.size(); ++i)
        if (!(lambda[i] > lambda[i - 1])) tf.Fail("wavelengths", "must increase");
    std::vector<RGB> w(lambda.size());
    std::vector<float> pairs(2 * lambda.size());
    for (size_t k = 0; k < lambda.size(); ++k) {
        for (size_t i = 0; i < lambda.size(); ++i) {
            pairs[2 * i] = lambda[i];
            pairs[2 * i + 1] = i == k ? 1.f : 0.f;
        }
        w[k] = SampledSpectrumToRGB(pairs);
    }
    return w;
}
}  // namespace

std::shared_ptr<const MeasuredBrdf> ReadMeasuredBrdf(const std::string &path) {
    TensorFile tf(path);
    auto brdf = std::make_shared<MeasuredBrdf>();
    if (tf.Has("description")) {
        const TensorFile::Field &d = tf.Get("description");
        if (d.type == TensorFile::Type::UInt8 && d.shape.size() == 1)
            brdf->description.assign(reinterpret_cast<const char *>(d.data), d.Count());
    }
    std::vector<float> thetaI = FiniteFloats(tf, "theta_i", 1), phiI = FiniteFloats(tf, "phi_i", 1);
    if (thetaI.empty()) tf.Fail("theta_i", "is empty");
    if (phiI.empty()) tf.Fail("phi_i", "is empty");
    const uint64_t nTheta = thetaI.size(), nPhi = phiI.size();
    brdf->isotropic = nPhi <= 2;
    if (!brdf->isotropic) {
        // Files may store a symmetric fraction of the azimuths; pbrt-v4 reads only full circles.
        // (The ratio stays a double: a fuzzed file's sliver of a span made its int conversion UB.)
        double span = double(phiI.back()) - phiI.front(), reduction = 2 * Pi / span;
        if (!(span > 0) || std::rint(reduction) != 1)
            tf.Fail("phi_i", "spans " + std::to_string(span) + " rad; only full-circle (2 pi) files are supported");
    }

    std::vector<float> ndf = FiniteFloats(tf, "ndf", 2), sigma = FiniteFloats(tf, "sigma", 2);
    const auto &ndfShape = tf.Get("ndf").shape, &sigmaShape = tf.Get("sigma").shape;
    brdf->ndf = Warp(tf, "ndf", ndf, ndfShape[1], ndfShape[0], {}, false);
    brdf->sigma = Warp(tf, "sigma", sigma, sigmaShape[1], sigmaShape[0], {}, false);

    std::vector<float> vndf = FiniteFloats(tf, "vndf", 4), luminance = FiniteFloats(tf, "luminance", 4);
    const auto vs = tf.Get("vndf").shape, ls = tf.Get("luminance").shape;
    ExpectShape(tf, "vndf", {nPhi, nTheta, vs[2], vs[3]});
    ExpectShape(tf, "luminance", {nPhi, nTheta, ls[2], ls[2]});
    const uint64_t n = ls[2];
    if (n < 2) tf.Fail("luminance", "needs a sample grid of at least 2 x 2");
    brdf->vndf = Warp(tf, "vndf", vndf, vs[3], vs[2], {phiI, thetaI}, true);
    brdf->luminance = Warp(tf, "luminance", luminance, n, n, {phiI, thetaI}, true);

    // R, per channel: [phi_i][theta_i][n][n] each.
    const uint64_t slices = nPhi * nTheta, texels = n * n;
    std::array<std::vector<float>, 3> rgb;
    for (auto &c : rgb) c.assign(slices * texels, 0.f);
    const bool spectral = tf.Has("spectra") || !tf.Has("rgb");
    if (spectral) {
        std::vector<float> lambda = FiniteFloats(tf, "wavelengths", 1), spectra = FiniteFloats(tf, "spectra", 5);
        ExpectShape(tf, "spectra", {nPhi, nTheta, lambda.size(), n, n});
        std::vector<RGB> w = SpectralWeights(tf, lambda);
        for (uint64_t s = 0; s < slices; ++s)
            for (size_t k = 0; k < lambda.size(); ++k) {
                const float *src = spectra.data() + (s * lambda.size() + k) * texels;
                for (uint64_t i = 0; i < texels; ++i)
                    for (int c = 0; c < 3; ++c) rgb[c][s * texels + i] += w[k][c] * src[i];
            }
    } else {
        std::vector<float> values = FiniteFloats(tf, "rgb", 5);
        ExpectShape(tf, "rgb", {nPhi, nTheta, 3, n, n});
        for (uint64_t s = 0; s < slices; ++s)
            for (int c = 0; c < 3; ++c)
                std::memcpy(rgb[c].data() + s * texels, values.data() + (s * 3 + c) * texels, texels * sizeof(float));
    }
    for (int c = 0; c < 3; ++c)
        brdf->rgb[c] = Warp(tf, spectral ? "spectra" : "rgb", rgb[c], n, n, {phiI, thetaI}, false);
    return brdf;
}

std::shared_ptr<const MeasuredBrdf> ReadMeasuredBrdfCached(const std::string &path) {
    static FileCache<MeasuredBrdf> cache;
    return cache.Get(path, "", [&] { return ReadMeasuredBrdf(path); });
}

}  // namespace bendrt

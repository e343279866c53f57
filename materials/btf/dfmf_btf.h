// DfmfBtf: a factorised BTF (DFMF, or FMF) ready to evaluate. Per stored channel c the value
// for light l, view v and texel (x, y) is d_c = sum_k U_c[v nL + l][k] SxV_c[y W + x][k]; colour
// model 11 decodes (d0, d1, d2) = (ln(Y+eps), U/(Y+eps), V/(Y+eps)) with eps = 1e-5 to linear
// RGB through BT.601 YUV (btflib's formula; negatives clamped, never the top), model 0 is RGB.
// FMF files share one spatial basis across channels and may store ln(x + eps).
// Eval() interpolates the stored values d_c over 3 light x 3 view directions
// (DirectionInterpolator) and bilinearly over texels with wrap, then decodes once: because d_c
// is bilinear in (angular row, texel), that is one dot product of an interpolated U row and an
// interpolated SxV row per channel. The texel and view part (the SxV rows, the view weights) is
// prepared once per shading point (BtfShadingPoint); each light direction then costs one pass
// over 9 U rows per channel. Exact at the samples. The factors stay in the file's precision
// (FactorMatrix: half rows read with F16C). For DFMF the three channels' rows are interleaved
// (InterleaveRows: a U row of Y, U and V for one light x view pair, an SxV row of Y, U and V for
// one texel), so that an evaluation reads 9 runs of memory instead of 27; Load() copies them so
// from the mapped file, which it then releases (resident memory stays about the file size).
// The eigen-textures are exposed as a TextureStack for edit operators: groups Y, U, V (Y
// log-encoded) holding SxV's components.
#pragma once
#include <memory>

#include "editops/texture_stack.h"
#include "materials/editable_data.h"
#include "materials/btf/direction_interpolator.h"
#include "materials/btf/factor_matrix.h"
#include "materials/btf/ubo2014_file.h"
#include "core/color.h"

namespace bendrt {

class DfmfBtf;

// What an evaluation needs from the texel and the view direction, for one BTF (see Prepare).
struct BtfShadingPoint {
    const DfmfBtf *btf = nullptr;
    uint64_t btfId = 0;  // the BTF's identity, so that a cached point is never used for another
    Point2f st;
    Vector3f wo;
    std::vector<float> texel;  // per stored channel the interpolated SxV row, channels concatenated
    size_t viewRows[3];        // view index x number of lights
    float viewWeights[3];      // normalised
    float viewSum = 0;         // the view weights' sum before normalising (< 1 near the horizon)
    int nViews = 0;
    // The triangles of the last view and light lookups, tried first by the next ones (see
    // DirectionInterpolator::Barycentric; results do not depend on them). The light's is
    // updated by Eval, which takes the point as const: hence mutable (a point is per thread).
    int viewTriangle = -1;
    mutable int lightTriangle = -1;
};

class DfmfBtf final : public EditableData {
  public:
    // Keeps the file's factor values as floats. Throws std::invalid_argument for files it cannot
    // evaluate (e.g. not three channels).
    explicit DfmfBtf(BtfFile file, bool nearest = false);
    // Reads a DFMF/FMF file: headers parsed and checked (ReadBtfFile), the file mapped, its
    // factors checked to be finite and, for DFMF, copied with the channels' rows interleaved in
    // the file's precision (in parallel; nothing converted), the mapping then released. FMF
    // factors are evaluated in place in the mapping. Throws UserError.
    static std::shared_ptr<DfmfBtf> Load(const std::string &path, bool nearest = false);

    int Width() const override { return int(file_.width); }
    int Height() const override { return int(file_.height); }
    int NumLights() const { return int(file_.lights.size()); }
    int NumViews() const { return int(file_.views.size()); }
    bool CosineIncluded() const { return file_.meta.cosineFlag != 0; }
    float MmPerTexel() const override { return file_.meta.ppmm > 0 ? 1 / file_.meta.ppmm : 0.f; }
    // The file's headers and sampling; its factors' values are empty (see U, SxV and ToFile).
    const BtfFile &File() const { return file_; }
    // The whole file, factors as floats.
    BtfFile ToFile() const;
    // Writes the BTF as a DFMF file (WriteDfmfFile), factors streamed from their storage.
    // Throws UserError for FMF (DFMF only is written).
    void WriteDfmf(const std::string &path) const;
    const FactorMatrix &U(int c) const { return factors_[size_t(c)].U; }
    const FactorMatrix &SxV(int c) const { return factors_[size_t(c)].SxV; }

    // The stored channels d_0..d_2 (DFMF) or RGB (FMF, before the log decode) at a sample.
    void Stored(int light, int view, int x, int y, float d[3]) const;
    // Linear RGB at a sample: decoded, negatives clamped to 0.
    RGB Sample(int light, int view, int x, int y) const;
    // Interpolated value at texture position st (texels wrap; st in [0,1)^2, row 0 at t = 0) for
    // local directions wi (towards the light) and wo (towards the viewer), +z up. Zero below
    // the horizon.
    RGB Eval(Point2f st, const Vector3f &wi, const Vector3f &wo) const;
    // The same in two steps: Prepare once per texel position and view, then Eval per light.
    void Prepare(Point2f st, const Vector3f &wo, BtfShadingPoint *sp) const;
    RGB Eval(const BtfShadingPoint &sp, const Vector3f &wi) const;
    uint64_t Id() const { return id_; }
    // Eval at every texel centre (row-major, row 0 = file row 0): the texture for one pair of
    // directions, interpolated between the measured ones as rendering does.
    std::vector<RGB> Slice(const Vector3f &wi, const Vector3f &wo) const;

    // The eigen-textures as a stack (planes "Y.0".."Y.k", "U.*", "V.*"; one plane per component),
    // copied out; SetEigenTextures writes an edited stack back: the channels whose planes it holds
    // (all of a channel's or none).
    TextureStack EigenTextures() const;
    void SetEigenTextures(const TextureStack &stack);
    // Component k of stored channel c (DFMF: 0 Y, 1 U, 2 V; FMF: 0, the shared basis) as a plane,
    // and how many components channel c has; for readers that need a few, not all.
    std::vector<float> EigenTexture(int c, uint32_t k) const;
    uint32_t NumComponents(int c) const { return factors_[size_t(c)].SxV.K(); }

    // EditableData (dfmf_btf_edit.cpp): groups Y, U, V (FMF: RGB) of eigen-textures, edited as
    // components in their stored domain (Y of colour model 11 in log). The edited copy must have
    // finite factors; the warning counts decoded values that the edit pushed below zero (the
    // decode clamps them), on every measured light/view pair and texel or, for large files, on
    // every pair at an even subset of texels (said in the warning).
    std::string Kind() const override { return "BTF"; }
    TextureStack EditStack() const override { return EigenTextures(); }
    std::pair<TextureStack, std::vector<int>> EditStackFor(const EditGroup &group) const override;
    std::vector<EditGroup> EditGroups() const override;
    EditedData WithEditedStack(const TextureStack &edited) const override;
    // Decoded values below zero (before the clamp) over about `samples` (light, view, texel)
    // triples: every pair at an even subset of texels; returns the count and sets *examined.
    size_t CountNegativeDecoded(size_t samples, size_t *examined) const;

  private:
    // DFMF channel c (or, for FMF, the shared basis) stores ln(x + eps) rather than x.
    bool ChannelIsLog(int c) const {
        return file_.format == BtfFormat::FMF ? file_.dynamicRangeReduction : c == 0 && file_.colorModel == 11;
    }
    struct ChannelFactors {
        FactorMatrix U, SxV;
    };
    // Interleaves the channels' factors (DFMF of one scalar type; those already interleaved,
    // such as the U an edit's copy shares, are kept).
    DfmfBtf(BtfFile header, std::vector<ChannelFactors> factors, bool nearest);
    void Check() const;
    // Returns whether the channels' rows of `factor` are interleaved now.
    bool InterleaveChannels(FactorMatrix ChannelFactors::*factor);
    bool Interleaved(FactorMatrix ChannelFactors::*factor) const;
    // Prefetches every channel's SxV rows texels[0..n) (one run per texel when interleaved).
    void PrefetchTexels(const size_t *texels, int n) const;
    // What an edit's two counts (before and after) share: U as floats (an edit changes SxV only)
    // and each channel's decoded sample, reused after the edit for the channels it left alone.
    struct NegativeCountScratch;
    size_t CountNegativeDecoded(size_t samples, size_t *examined, NegativeCountScratch &scratch,
                                const std::vector<bool> &recompute) const;
    static constexpr const char *kChannelGroups[3] = {"Y", "U", "V"};  // DFMF; FMF: one group "RGB"
    RGB Decode(const float d[3]) const;  // clamped at 0
    RGB DecodeUnclamped(const float d[3]) const;
    BtfFile file_;                          // headers; the factors' value vectors are empty
    std::vector<ChannelFactors> factors_;  // DFMF: one per channel; FMF: one (rows channel-interleaved)
    DirectionInterpolator lights_, views_;
    bool nearest_;
    bool texelsInterleaved_ = false;  // SxV: one run of memory per texel (PrefetchTexels)
    uint64_t id_;
};

}  // namespace bendrt

// Material "mix": one of two named materials per shading point, chosen with probability
// `amount` for the second (pbrt-v4's MixMaterial). The choice is a hash of the point and the
// outgoing direction, so a path that returns to the same point from the same direction sees
// the same material, and the image is the same on every run; over a pixel it averages to
// (1 - amount) f_0 + amount f_1 without a stochastic BSDF.
#include "materials/material_registry.h"
#include "core/error.h"
#include "core/rng.h"

namespace bendrt {

const char kMixDoc[] = R"doc(### `mix`
One of two named materials at each shading point: the second with probability `amount`
(pbrt-v4 semantics: amount ≤ 0 always the first, ≥ 1 always the second), chosen by a hash of
the point and the viewing direction, so renders are deterministic and converge to
(1 − amount)·f₀ + amount·f₁.

| parameter | type | default | meaning |
|---|---|---|---|
| `materials` | string[2] | — (required) | two `MakeNamedMaterial` names (defined anywhere in the file; mixes may nest, not loop) |
| `amount` | float texture or float | 0.5 | probability of the second material |

    MakeNamedMaterial "red" "string type" "diffuse" "rgb reflectance" [0.8 0.1 0.1]
    MakeNamedMaterial "gold" "string type" "conductor" "spectrum eta" "metal-Au-eta" "spectrum k" "metal-Au-k"
    Material "mix" "string materials" ["red" "gold"] "float amount" 0.3
)doc";

namespace {

class MixMaterial final : public Material {
  public:
    MixMaterial(std::shared_ptr<const Material> a, std::shared_ptr<const Material> b, std::shared_ptr<const Texture> amount,
                uint64_t seed)
        : m_{std::move(a), std::move(b)}, amount_(std::move(amount)), seed_(seed) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        return Choose(ctx).GetBxDF(ctx, scratch);
    }
    std::string ToString() const override {
        return "mix [" + m_[0]->ToString() + "] [" + m_[1]->ToString() + "] amount=" + amount_->ToString();
    }
    // The G-buffer and compare ask for one texture: the first material's, else the second's.
    const Texture *MeasuredTexture() const override {
        return m_[0]->MeasuredTexture() ? m_[0]->MeasuredTexture() : m_[1]->MeasuredTexture();
    }

  private:
    const Material &Choose(const MaterialEvalContext &ctx) const {
        float amount = amount_->EvaluateFloat(ctx.tex);
        if (amount <= 0) return *m_[0];
        if (amount >= 1) return *m_[1];
        // The seed (from the mixed materials' names) decorrelates nested mixes, as pbrt-v4's
        // hash of the material pointers does, but the same on every run.
        uint64_t h = Hash(ctx.tex.p, ctx.wo, seed_);
        float u = float(h >> 40) * 0x1p-24f;  // [0, 1)
        return amount < u ? *m_[0] : *m_[1];
    }
    std::shared_ptr<const Material> m_[2];
    std::shared_ptr<const Texture> amount_;
    uint64_t seed_;
};

}  // namespace

std::shared_ptr<Material> CreateMixMaterial(const MaterialCreateContext &ctx) {
    const ParsedParameter *p = ctx.params.Find("materials");
    std::vector<std::string> names = ctx.params.GetStringArray("materials");
    const FileLoc &at = p ? p->loc : ctx.loc;
    if (names.size() != 2) throw UserError(at, "mix: \"materials\" must name exactly two named materials");
    std::shared_ptr<const Material> m[2];
    for (int i = 0; i < 2; ++i) {
        if (ctx.namedMaterial) m[i] = ctx.namedMaterial(names[size_t(i)]);
        if (!m[i]) throw UserError(at, "mix: \"" + names[size_t(i)] + "\": no named material of that name");
    }
    const std::string both = names[0] + '\0' + names[1];
    const uint64_t seed = MurmurHash64A(reinterpret_cast<const unsigned char *>(both.data()), both.size(), 0);
    return std::make_shared<MixMaterial>(m[0], m[1], GetFloatTexture(ctx.params, "amount", 0.5f, ctx.textures), seed);
}

}  // namespace bendrt

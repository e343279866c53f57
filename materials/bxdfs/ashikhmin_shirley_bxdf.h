// The anisotropic Ashikhmin-Shirley BRDF (Ashikhmin & Shirley 2000; thesis Eq. 2.6):
//   f = sqrt((nu+1)(nv+1)) / (8 pi) * (n.h)^(nu cos^2 phi_h + nv sin^2 phi_h)
//         / ((wi.h) max(n.wi, n.wo)) * (Rs + (1 - Rs)(1 - wi.h)^5)
//     + Rd (1 - Rs) 28/(23 pi) (1 - (1 - n.wi/2)^5)(1 - (1 - n.wo/2)^5)
// in the shading frame (+x = tangent, the direction of nu). Sampling as in the paper: the
// half vector from the anisotropic lobe, or cosine-weighted for the diffuse part, chosen by
// `specularWeight`; the pdf is the mixture. Two-sided: directions below the surface are
// mirrored.
#pragma once
#include "materials/bxdf.h"

namespace bendrt {

class AshikhminShirleyBxDF final : public BxDF {
  public:
    AshikhminShirleyBxDF(const SampledSpectrum &Rd, const SampledSpectrum &Rs, float nu, float nv, float specularWeight)
        : Rd_(Rd), Rs_(Rs), nu_(nu), nv_(nv), ws_(specularWeight) {}
    std::string ToString() const override;

    // The half-vector density of the specular lobe per unit solid angle of h.
    float HalfVectorPDF(const Vector3f &h) const;
    Vector3f SampleHalfVector(const Point2f &u) const;

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const override;
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override;
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const override;
    SampledSpectrum Rd_, Rs_;
    float nu_, nv_, ws_;
};

}  // namespace bendrt

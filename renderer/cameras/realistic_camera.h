// RealisticCamera: pbrt-v4's `realistic` camera — rays traced from the film through a system of
// spherical lens interfaces and an aperture stop (Kolb, Mitchell & Hanrahan 1995). The lens is
// focused by moving the film (a thick-lens approximation of the system, as pbrt-v4), rays are
// sampled over a bound of the exit pupil for each film radius, and each carries the weight
// cos^4(theta) / (pdf z_rear^2): the image is the film's irradiance, with the lens's vignetting.
//
// Camera space as everywhere (scene toward +z), the film at z = 0, the rear interface at
// z = FilmDistance(); lens interfaces listed front (scene side) to back (film side).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "renderer/cameras/camera.h"

namespace bendrt {

struct LensInterface {
    float curvatureRadius;  // m, positive when the centre lies toward the film; 0 = the aperture stop
    float thickness;        // m, along the axis to the next interface toward the film
    float eta;              // index of refraction behind the interface (toward the film); 0 = air
    float apertureRadius;   // m
};

// pbrt-v4's lens description files: four numbers per interface (radius, thickness, eta,
// aperture diameter, lengths in mm), '#' comments. Throws UserError naming the file (and the
// line of a token that is not a number).
std::vector<LensInterface> ReadLensFile(const std::string &path);

// An aperture stop's transmission over [-1, 1]^2 (x right, y up in lens space), normalised to a
// mean of pi/4 so that a shape passes as much light as the circle it replaces (pbrt-v4).
struct ApertureMask {
    int width = 0, height = 0;
    std::vector<float> values;  // row 0 at y = -1
    float Lookup(float x, float y) const;
};
// pbrt-v4's built-in diaphragms "gaussian", "square", "pentagon", "star"; nullopt for other names.
std::optional<ApertureMask> BuiltinAperture(const std::string &name);
// An image file's mean of R, G, B (or its one channel) as the mask, the image's top row at y = 1.
ApertureMask ApertureFromImage(const std::string &path);

class RealisticCamera final : public Camera {
  public:
    // focusDistance: metres from the film plane to the plane in focus. apertureDiameterMm
    // replaces the stop's diameter when smaller (a larger one is clamped, with a warning).
    // Throws UserError when the system cannot focus there or no light passes it.
    RealisticCamera(const Transform &worldFromCamera, Point2i resolution, std::vector<LensInterface> lens,
                    float filmDiagonalMm, float focusDistance, float apertureDiameterMm,
                    std::optional<ApertureMask> aperture = std::nullopt);
    std::optional<CameraRay> GenerateRay(const CameraSample &s) const override;
    std::string ToString() const override;

    // Camera-space ray from the film side through every interface; returns its transmission
    // (0: blocked by an aperture or totally reflected) and the ray leaving the front.
    float TraceFromFilm(const Ray &r, Ray *out) const;
    // The other way, from the scene to the film; false when blocked.
    bool TraceFromScene(const Ray &r, Ray *out) const;
    float FilmDistance() const { return lens_.back().thickness; }
    float EffectiveFocalLength() const { return focalLength_; }
    float FrontZ() const;  // the front interface's z

  private:
    struct PupilBounds {
        Point2f lo{1e30f, 1e30f}, hi{-1e30f, -1e30f};
        bool Empty() const { return lo.x > hi.x; }
        float Area() const { return (hi.x - lo.x) * (hi.y - lo.y); }
    };
    // The thick-lens approximation's principal plane and focal point z on each side
    // (index 0: the film side, from rays entering at the front).
    void CardinalPoints(float pz[2], float fz[2]) const;
    PupilBounds BoundExitPupil(float r0, float r1) const;
    bool CrossInterface(const LensInterface &l, float z, float etaFrom, float etaTo, Ray *r, float *weight) const;

    std::vector<LensInterface> lens_;
    std::optional<ApertureMask> aperture_;
    float diagonal_;  // m
    Point2f extentLo_, extentHi_;
    float focalLength_ = 0;
    std::vector<PupilBounds> pupil_;
};

}  // namespace bendrt

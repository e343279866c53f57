// Cameras: perspective (thin lens optional) and orthographic, pbrt-v4 conventions:
// left-handed camera space looking down +z, "fov" spans the shorter image axis, the
// default screen window is [-aspect, aspect] x [-1, 1] (or its transpose).
#pragma once
#include <array>
#include <memory>
#include <optional>

#include "core/paramdict.h"
#include "core/transform.h"
#include "renderer/shapes/interaction.h"

namespace bendrt {

struct CameraSample {
    Point2f pFilm;  // raster coordinates, (0,0) = top-left corner of the image
    Point2f pLens;  // [0,1)^2
};

// A camera ray and its weight: 1 for the ideal cameras; the realistic camera's carries the
// radiometry of its lens system (cos^4 falloff over the exit pupil's solid angle, the aperture
// image's transmission).
struct CameraRay {
    Ray ray;
    float weight = 1;
};

// The camera rays through the film point one pixel over in x and in y (same lens point), moved
// towards the main ray as pbrt-v4 scales ray differentials for the spp (max(1/8, 1/sqrt(spp))):
// the first hit's footprint.
struct RayDifferentials {
    Point3f ox, oy;
    Vector3f dx, dy;
};

class Camera {
  public:
    Camera(const Transform &worldFromCamera, Point2i resolution, std::array<float, 4> screenWindow,
           float lensRadius, float focalDistance);
    virtual ~Camera() = default;
    // Returns a render-space ray with unit direction, or nullopt if none leaves the lens (the
    // sample then counts as black: vignetting darkens the image).
    virtual std::optional<CameraRay> GenerateRay(const CameraSample &s) const = 0;
    virtual std::string ToString() const = 0;
    Point2i Resolution() const { return resolution_; }
    const Transform &WorldFromCamera() const { return worldFromCamera_; }

    // pbrt-v4's ray footprint without ray differentials: how far a surface point p (normal n)
    // moves per pixel step in x and y, from the smallest position and direction changes per
    // pixel anywhere on the film, scaled as pbrt-v4 scales differentials for spp samples per
    // pixel (max(1/8, 1/sqrt(spp))). Zero until FindMinimumDifferentials has run.
    void Approximate_dp_dxy(const Point3f &p, const Normal3f &n, int samplesPerPixel, Vector3f *dpdx,
                            Vector3f *dpdy) const;
    // Those smallest changes, over 512 film points along the diagonal with the lens centre
    // (pbrt-v4's FindMinimumDifferentials); CreateCamera calls it.
    void FindMinimumDifferentials();
    // The differentials of `main`, the ray GenerateRay made for `s`; nullopt where a neighbour
    // ray does not leave the lens.
    virtual std::optional<RayDifferentials> GenerateDifferentials(const CameraSample &s, const Ray &main,
                                                                  int samplesPerPixel) const;

  protected:
    // Raster point -> screen-space (x, y).
    Point2f RasterToScreen(const Point2f &p) const;
    Transform worldFromCamera_;
    Point2i resolution_;
    std::array<float, 4> screen_;
    float lensRadius_, focalDistance_;
    Transform cameraFromWorld_;
    Vector3f minPosDifferentialX_{}, minPosDifferentialY_{}, minDirDifferentialX_{}, minDirDifferentialY_{};
};

class PerspectiveCamera final : public Camera {
  public:
    PerspectiveCamera(const Transform &worldFromCamera, Point2i res, std::array<float, 4> screen, float fovDeg,
                      float lensRadius, float focalDistance);
    std::optional<CameraRay> GenerateRay(const CameraSample &s) const override;
    // A pinhole's neighbour rays in closed form (the directions to the film points one pixel
    // over); with a lens, the generic two extra rays.
    std::optional<RayDifferentials> GenerateDifferentials(const CameraSample &s, const Ray &main,
                                                          int samplesPerPixel) const override;
    std::string ToString() const override;

  private:
    float tanHalfFov_;
};

class OrthographicCamera final : public Camera {
  public:
    using Camera::Camera;
    std::optional<CameraRay> GenerateRay(const CameraSample &s) const override;
    std::string ToString() const override;
};

// Creates the camera of a scene's `Camera` directive (type, parameters, camera-from-world).
// filmDiagonalMm is the film's "diagonal" (the realistic camera's sensor size); searchDirectory
// resolves its lens and aperture files.
std::unique_ptr<Camera> CreateCamera(const std::string &type, const ParameterDictionary &params, const FileLoc &loc,
                                     const Transform &cameraFromWorld, Point2i resolution, float filmDiagonalMm = 35,
                                     const std::string &searchDirectory = ".");

}  // namespace bendrt

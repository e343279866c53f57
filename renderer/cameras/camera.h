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

  protected:
    // Raster point -> screen-space (x, y).
    Point2f RasterToScreen(const Point2f &p) const;
    Transform worldFromCamera_;
    Point2i resolution_;
    std::array<float, 4> screen_;
    float lensRadius_, focalDistance_;
};

class PerspectiveCamera final : public Camera {
  public:
    PerspectiveCamera(const Transform &worldFromCamera, Point2i res, std::array<float, 4> screen, float fovDeg,
                      float lensRadius, float focalDistance);
    std::optional<CameraRay> GenerateRay(const CameraSample &s) const override;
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
